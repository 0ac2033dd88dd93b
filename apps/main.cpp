// teamtree: the command-line entry point. Each subcommand lives in its own file.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace teamtree::cli;
  // Redirected or piped, a run keeps every line it printed even if it is killed.
  if (!isatty(STDOUT_FILENO)) setvbuf(stdout, nullptr, _IOLBF, 0);
  CLI::App app{"teamtree: a team of robots executes one task tree together, without a central planner"};
  app.set_version_flag("--version", std::string("teamtree ") + TEAMTREE_VERSION);
  app.require_subcommand(1);
  command check = add_check_command(app);
  command dot = add_dot_command(app);
  command run = add_run_command(app);
  command world = add_world_command(app);
  command robot = add_robot_command(app);
  command launch = add_launch_command(app);
  command certs = add_certs_command(app);
  command chaos = add_chaos_command(app);
  command gantt = add_gantt_command(app);
  command replay = add_replay_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return bad_input;
  }
  if (app.got_subcommand("check")) return check();
  if (app.got_subcommand("dot")) return dot();
  if (app.got_subcommand("run")) return run();
  if (app.got_subcommand("world")) return world();
  if (app.got_subcommand("robot")) return robot();
  if (app.got_subcommand("launch")) return launch();
  if (app.got_subcommand("certs")) return certs();
  if (app.got_subcommand("chaos")) return chaos();
  if (app.got_subcommand("gantt")) return gantt();
  if (app.got_subcommand("replay")) return replay();
  return bad_input;
}
