#pragma once
// Every limit on task input, in one place (README "Limits": every input has a documented limit,
// reported as an error, never a crash or a hang). Each is generous for real tasks — the
// configs nest 5 levels and hold 30 nodes — and small enough that reading, checking,
// printing and running the largest legal input stays linear and quick. README "Limits" and
// docs/user-guide.md list them for users; keep the three in step.

#include <cstddef>

namespace teamtree::task::limits {

/// Levels of a task tree (a lone behavior is 1 level), and of parentheses in an expression.
/// The nested YAML form takes two YAML levels a tree level, and yaml-cpp refuses YAML deeper
/// than 499, so 200 leaves room for a nested tree inside a scenario.
inline constexpr int max_depth = 200;

/// YAML nesting (collections within collections), told by a pre-scan of the text before
/// yaml-cpp sees it: yaml-cpp's own guard stops at 499 with a message ("bad file") that names
/// no limit and often the wrong place.
inline constexpr int max_yaml_depth = 450;
static_assert(max_yaml_depth >= 2 * max_depth + 8, "a nested tree of max_depth must fit");
static_assert(max_yaml_depth < 499, "yaml-cpp's own guard must never be what stops a file");

/// Nodes (goals and behaviors) of a task, over all its roots.
inline constexpr std::size_t max_nodes = 100000;

/// Bytes of a task or scenario file (or text). Only regular files are read: not a directory,
/// a device such as /dev/zero, a FIFO or a socket.
inline constexpr std::size_t max_file_bytes = std::size_t{1} << 20;

/// YAML aliases (*name) may repeat a node, but the document they spell out may hold at most
/// this many nodes, and as many bytes of scalars, for each byte of its text (a node takes
/// a byte at least)...
inline constexpr std::size_t max_expansion_per_byte = 16;
/// ...and at most this many in all, however long the text.
inline constexpr std::size_t max_expanded_yaml = 2 * max_file_bytes;

/// Characters of a name: a behavior, goal, task, robot, predicate, capability, resource,
/// object or kind, and any other string field.
inline constexpr std::size_t max_name_length = 256;

/// Characters of a leaf written as a call, `goto(to=table, speed=0.5)`, from its name to its
/// closing ')'; and bytes of a behavior's `params:` or a world value as JSON text.
inline constexpr std::size_t max_call_length = 1024;
inline constexpr std::size_t max_value_bytes = 64 * 1024;

/// Names the runtime keeps for itself: across processes the world remembers the team's DONE
/// as predicates "teamtree.done/NODE/ROBOT" (docs/semantics.md §8), so no name may start so.
inline constexpr const char* reserved_name_prefix = "teamtree.done/";

/// Robots in a scenario's team.
inline constexpr std::size_t max_robots = 10000;

/// Entries of any other YAML list or map: names (preconditions, effects, capabilities,
/// resources), events, world predicates and objects, suitabilities. 'behaviors', 'goals' and
/// the tree's lists are bounded by max_nodes instead, 'robots' by max_robots.
inline constexpr std::size_t max_list_length = 10000;

/// Errors (and, apart, warnings) reported for one input; the rest are counted in one last
/// line "… and N more errors".
inline constexpr std::size_t max_errors = 100;

/// Characters of input that a message quotes; longer text is shortened, cut between
/// characters (never inside a UTF-8 sequence), and ends in "…".
inline constexpr std::size_t max_quoted_chars = 64;

}  // namespace teamtree::task::limits
