// A team too big for this machine's memory is refused before anything is spawned, with the
// figures and the largest team of that task that fits (sim/capacity.hpp); one that fits runs.

#include "teamtree/sim/capacity.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "../cli_runner.hpp"
#include "../test_support.hpp"

using teamtree::sim::memory_estimate;
using teamtree::sim::too_big_for_memory;
using teamtree::testing::cli_result;
using teamtree::testing::run_cli;

TEST_CASE("the memory estimate grows with robots × nodes, and a robot's view of its teammates",
          "[cli][capacity]") {
  double one = memory_estimate::kib(1000, 100);
  CHECK(memory_estimate::kib(2000, 100) > 2 * one - memory_estimate::base_kib - 1);
  CHECK(memory_estimate::kib(1000, 200) > one);
  // 10,000 robots × 100 nodes (the target) is estimated within 4 GiB + the margin.
  CHECK(memory_estimate::kib(10000, 100) < 6.0 * 1024 * 1024);
}

TEST_CASE("too_big_for_memory names the team, the need, what is available and what fits", "[cli][capacity]") {
  double avail = 1024.0 * 1024;  // 1 GiB
  CHECK_FALSE(too_big_for_memory(100, 100, avail));
  auto why = too_big_for_memory(100000, 109, avail);
  REQUIRE(why);
  CHECK_THAT(*why, Catch::Contains("100000 robots of a 109-node task"));
  CHECK_THAT(*why, Catch::Contains("1.0 GiB available"));
  CHECK_THAT(*why, Catch::Contains("at most "));
  // The team it names fits, one more does not.
  auto at = why->find("at most ") + 8;
  std::size_t fits = std::stoul(why->substr(at));
  CHECK(fits > 0);
  CHECK_FALSE(too_big_for_memory(fits, 109, avail));
  CHECK(too_big_for_memory(fits + 1, 109, avail));
}

TEST_CASE("cli/run --robots beyond the machine's memory is refused at once with exit 2", "[cli][capacity]") {
  // 1,000,000 robots × 3 nodes: more than any CI machine holds with the teammates' view (R²).
  cli_result r = run_cli({"run", TEAMTREE_SOURCE_DIR "/configs/race_ten_robots.yaml", "--robots", "1000000"});
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("1000000 robots of a 3-node task"));
  CHECK_THAT(r.err, Catch::Contains("available: at most"));
  CHECK(r.out.size() < 2000);
}

TEST_CASE("cli/run --robots 10000 on the race runs to the end", "[cli][capacity]") {
  cli_result r =
      run_cli({"run", TEAMTREE_SOURCE_DIR "/configs/race_ten_robots.yaml", "--robots", "10000", "-q"});
  INFO(r.err);
  CHECK(r.code == 0);
}
