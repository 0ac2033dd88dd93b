#pragma once
// What the `world` and `robot` processes of a team share: the team file, the CAF
// configuration for crossing processes (TLS with the team's certificates, or plain TCP with
// --insecure), and an end that does not wait on a busy network thread.

#include <caf/all.hpp>
#include <caf/io/all.hpp>
#include <optional>
#include <string>
#include <vector>

#include "teamtree/net/certs.hpp"
#include "teamtree/task/scenario_spec.hpp"

namespace CLI {
class App;
}

namespace teamtree::cli {

struct team_options {
  std::string team_file;
  int robots = 0;             // > 0: that many identical robots (r01…) instead of the file's
  double speed = 0;           // > 0: overrides the file's clock speed
  double loss_timeout = 1.0;  // seconds without heartbeats before a robot counts as lost
  int threads = 2;
  std::string scheduler = "sharing";  // CAF scheduler policy for team processes (see README)
  std::string certs;                  // the team's certificate directory ("": beside the team file)
  bool insecure = false;              // plain TCP: no certificates, anyone who reaches a port joins
};

/// --certs DIR and --insecure on a subcommand.
void add_transport_options(CLI::App* sub, team_options& o);

/// The team file, loaded and validated; throws task::task_error.
task::scenario_spec load_team(const team_options& o);
/// The same, its errors printed (FILE:LINE:COL each) instead: nothing when it has any.
std::optional<task::scenario_spec> load_team_or_say(const team_options& o);

/// The certificate directory of `o`: --certs, else beside the team file.
std::string certs_dir(const team_options& o);

/// CAF for a team across processes: the middleman, every message type, heartbeats on both
/// sides (a hung peer with its connection open is dropped after loss_timeout), and TLS with the
/// certificates of `me` unless --insecure. False, with the reason printed for `who`, when the
/// certificates are missing or unusable (exit 2).
bool configure_for_team(caf::actor_system_config& cfg, const team_options& o, const net::cert_identity& me,
                        size_t team_size, const std::string& who);

/// Makes what is missing of the team's certificates in `dir` (all anew with `force`) and says
/// what it made (unless quiet) or why it cannot (stderr, false).
bool make_certs(const std::string& dir, const task::scenario_spec& team,
                const std::vector<task::robot_spec>& robots, bool force, bool quiet);

/// The message for certificates that are missing: how to make them, and what --insecure costs.
std::string missing_certs_message(const std::string& who, const std::string& dir, const std::string& why,
                                  const std::string& team_file);

/// From now on, the process ends within `seconds` with `code` even if CAF does not let it:
/// CAF's network thread may be stuck in a huge allocation (a plain-TCP port that got a BASP
/// header announcing gigabytes), and closing the port or the actor system waits for it.
void exit_within(double seconds, int code, const std::string& who);

}  // namespace teamtree::cli
