#pragma once
// The subcommands of the teamtree CLI: each registers its options and runs when chosen.

#include <CLI/CLI.hpp>
#include <functional>

namespace teamtree::cli {

/// Exit codes shared by every command.
enum exit_code : int { ok = 0, run_failed = 1, bad_input = 2 };

/// Registers a subcommand; the returned function runs it after parsing.
using command = std::function<int()>;

command add_check_command(CLI::App& app);
command add_dot_command(CLI::App& app);
command add_run_command(CLI::App& app);
command add_world_command(CLI::App& app);
command add_robot_command(CLI::App& app);
command add_launch_command(CLI::App& app);
command add_certs_command(CLI::App& app);

}  // namespace teamtree::cli
