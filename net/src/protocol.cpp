#include "teamtree/net/protocol.hpp"

#include <fstream>

#include "teamtree/actors/messages.hpp"

namespace teamtree::net {

void register_net_messages(caf::actor_system_config& cfg) {
  actors::register_messages(cfg);
  cfg.add_message_type<hello_msg>("teamtree.hello_msg");
  cfg.add_message_type<hello_reply>("teamtree.hello_reply");
  cfg.add_message_type<hello_done_msg>("teamtree.hello_done_msg");
  cfg.add_message_type<bye_msg>("teamtree.bye_msg");
  cfg.add_message_type<resync_msg>("teamtree.resync_msg");
  cfg.add_message_type<team_ready_msg>("teamtree.team_ready_msg");
  cfg.add_message_type<linked_msg>("teamtree.linked_msg");
  cfg.add_message_type<lost_msg>("teamtree.lost_msg");
  cfg.add_message_type<refused_msg>("teamtree.refused_msg");
}

std::string check_hello(const hello_msg& h, const std::string& team, const std::string& fingerprint,
                        const std::vector<task::robot_spec>& robots, std::int32_t me) {
  const std::string who = "robot '" + h.robot_id + "'";
  if (h.protocol != protocol_version)
    return who + " speaks protocol " + std::to_string(h.protocol) + ", this robot " +
           std::to_string(protocol_version);
  if (h.team != team) return who + " belongs to team '" + h.team + "', not '" + team + "'";
  if (h.fingerprint != fingerprint)
    return who + " has task fingerprint " + h.fingerprint + ", this robot " + fingerprint +
           ": robots with different tasks refuse to team up";
  if (h.robot < 0 || static_cast<size_t>(h.robot) >= robots.size() ||
      robots[static_cast<size_t>(h.robot)].id != h.robot_id)
    return who + " is not robot #" + std::to_string(h.robot) +
           " of the team file here: different team files?";
  if (h.robot == me) return "duplicate robot id '" + h.robot_id + "': this robot is '" + h.robot_id + "' too";
  return {};
}

int port_of(const task::scenario_spec& team, const std::vector<task::robot_spec>& robots, size_t rank) {
  int p = robots[rank].port;
  return p > 0 ? p : team.world_port + 1 + static_cast<int>(rank);
}

std::optional<std::pair<int, int>> ephemeral_ports() {
  std::ifstream f("/proc/sys/net/ipv4/ip_local_port_range");
  int lo = 0, hi = 0;
  if (!(f >> lo >> hi) || lo <= 0 || hi < lo) return std::nullopt;
  return std::make_pair(lo, hi);
}

std::string ports_in_ephemeral_range(const task::scenario_spec& team,
                                     const std::vector<task::robot_spec>& robots, std::pair<int, int> range) {
  std::vector<int> ports{team.world_port};
  for (size_t i = 0; i < robots.size(); ++i) ports.push_back(port_of(team, robots, i));
  int inside = 0, first = 0, last = 0;
  for (int p : ports)
    if (p >= range.first && p <= range.second) {
      if (!inside++) first = p;
      last = p;
    }
  if (!inside) return {};
  return std::to_string(inside) + " of the team's " + std::to_string(ports.size()) + " ports (" +
         std::to_string(first) + (first != last ? "…" + std::to_string(last) : "") +
         ") lie in this machine's ephemeral range " + std::to_string(range.first) + "–" +
         std::to_string(range.second) +
         ": an outgoing connection may take one before its process listens (that robot then "
         "cannot start); give the world a port below " +
         std::to_string(range.first - static_cast<int>(ports.size())) + " or above " +
         std::to_string(range.second);
}

}  // namespace teamtree::net
