#pragma once
// The subcommands of the teamtree CLI: each registers its options and runs when chosen.

#include <CLI/CLI.hpp>
#include <functional>

namespace teamtree::cli {

/// Exit codes shared by every command: done; failed or stalled; bad input; done but with
/// duplicate completions of exclusive behaviors (a bug, said on the last line).
enum exit_code : int { ok = 0, run_failed = 1, bad_input = 2, duplicate_work = 3 };

/// The exit code of a run from its outcome and its count of duplicate completions; prints the
/// last line that names the bug when there are duplicates.
int run_exit_code(bool done, int duplicates);

/// Registers a subcommand; the returned function runs it after parsing.
using command = std::function<int()>;

command add_check_command(CLI::App& app);
command add_dot_command(CLI::App& app);
command add_run_command(CLI::App& app);
command add_world_command(CLI::App& app);
command add_robot_command(CLI::App& app);
command add_launch_command(CLI::App& app);
command add_certs_command(CLI::App& app);
command add_chaos_command(CLI::App& app);
command add_gantt_command(CLI::App& app);
command add_replay_command(CLI::App& app);

}  // namespace teamtree::cli
