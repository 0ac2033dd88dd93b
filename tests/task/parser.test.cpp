#include <catch2/catch.hpp>

#include "teamtree/task/parser.hpp"
#include "teamtree/task/printer.hpp"

using namespace teamtree::task;

TEST_CASE("paper example 1 parses to its prefix form", "[parser]") {
  auto e = parse_expression("a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))");
  CHECK(to_prefix(e) == "(THEN a (AND (OR b c) (THEN d e (WHILE f g))))");
}
