#pragma once
// What every fuzz target checks of what it loaded: the rest of the task layer runs on it
// without trouble, printing round-trips, and every error is one line of valid UTF-8 with a
// place. A broken property aborts, which libFuzzer reports as a crash with its input.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "teamtree/task/bounds.hpp"
#include "teamtree/task/dot.hpp"
#include "teamtree/task/fingerprint.hpp"
#include "teamtree/task/limits.hpp"
#include "teamtree/task/parser.hpp"
#include "teamtree/task/printer.hpp"
#include "teamtree/task/task_tree.hpp"
#include "teamtree/task/validate.hpp"

namespace teamtree::fuzz {

inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property broken: %s\n", what);
  std::abort();
}

inline bool valid_utf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return false;
    i += n;
  }
  return true;
}

inline void check_diagnostics(const std::vector<task::diagnostic>& diags) {
  require(diags.size() <= 2 * (task::limits::max_errors + 1), "at most the limit of errors and warnings");
  for (const auto& d : diags) {
    require(!d.message.empty(), "a diagnostic says something");
    require(d.message.find('\n') == std::string::npos, "a diagnostic is one line");
    require(valid_utf8(d.message), "a diagnostic is valid UTF-8");
    require(d.message.size() < 4096, "a diagnostic is short");
    require(d.line >= 0 && d.col >= 0, "a place is not negative");
  }
}

inline void check_error(const task::task_error& e) {
  require(!e.diagnostics().empty(), "an error has a diagnostic");
  check_diagnostics(e.diagnostics());
}

/// The rest of the task layer on a valid task: flattening, measures, printers, DOT.
inline void exercise(const task::task_spec& spec, int robots) {
  using namespace teamtree::task;
  check_diagnostics(spec.warnings);
  task_tree tree = task_tree::build(spec);
  auto measures = measure_all(tree);
  for (size_t i = 0; i < tree.size(); ++i) {
    const auto& n = tree.nodes()[i];
    require(tree.find(n.id) == static_cast<node_index>(i), "find() gives back every id");
    if (n.is_leaf()) (void)urgency(tree, static_cast<node_index>(i), measures);
  }
  (void)lower_bound(tree, robots);
  (void)fingerprint(spec);
  (void)to_dot(tree);
  for (const auto& root : spec.roots) {
    const std::string prefix = to_prefix(root);
    const std::string infix = to_infix(root);
    require(same_tree(parse_expression(prefix), root), "the prefix form parses to the same tree");
    expr back = parse_expression(infix);
    require(same_tree(back, root), "the infix form parses to the same tree");
    require(to_prefix(back) == prefix, "printing is a fixed point");
  }
}

}  // namespace teamtree::fuzz
