#pragma once
// Printing an expression back as text; parsing the output gives the same tree.

#include <string>

#include "teamtree/task/expr.hpp"

namespace teamtree::task {

/// `(THEN a (AND (OR b c) d))`: the canonical form.
std::string to_prefix(const expr& e);

/// `a THEN ((b OR c) AND d)`: goal children in parentheses, the top level bare.
std::string to_infix(const expr& e);

}  // namespace teamtree::task
