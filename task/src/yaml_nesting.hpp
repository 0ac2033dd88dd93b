#pragma once
// Internal: how deep YAML text nests, told from the text alone before yaml-cpp parses it.

#include <optional>
#include <string_view>

#include "teamtree/task/expr.hpp"

namespace teamtree::task::detail {

/// The place (1-based line and column) where the nesting of collections in `text` first
/// passes `max` levels — a scalar counts as one more level, as yaml-cpp counts — or nothing.
/// A cheap, line-by-line estimate: block indentation, "- " items (several on one line too),
/// keys, flow brackets; quoted, block and plain scalars and comments are skipped. It may
/// count a level too many, never one too few for the layouts of task and scenario files.
std::optional<source_pos> yaml_nesting_beyond(std::string_view text, int max);

}  // namespace teamtree::task::detail
