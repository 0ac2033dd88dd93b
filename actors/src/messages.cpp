#include "teamtree/actors/messages.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "teamtree/task/limits.hpp"

namespace teamtree::actors {

std::string to_string(task_outcome o) {
  switch (o) {
    case task_outcome::done:
      return "done";
    case task_outcome::failed:
      return "failed";
    case task_outcome::stalled:
      return "stalled";
  }
  return "?";
}

std::string to_string(leaf_phase p) {
  switch (p) {
    case leaf_phase::idle:
      return "idle";
    case leaf_phase::working:
      return "working";
    case leaf_phase::holding:
      return "holding";
    case leaf_phase::paused:
      return "paused";
  }
  return "?";
}

std::string to_string(robot_activity a) {
  switch (a) {
    case robot_activity::idle:
      return "idle";
    case robot_activity::working:
      return "working";
    case robot_activity::holding:
      return "holding";
    case robot_activity::starting:
      return "starting";
  }
  return "?";
}

bool well_formed(const peer_msg& m, std::int32_t me, std::int32_t team_size) {
  return m.node == me && m.robot >= 0 && m.robot < team_size && m.status <= task::node_status::failed &&
         std::isfinite(m.level) && std::isfinite(m.score) && std::isfinite(m.since) && m.level >= 0 &&
         m.reason.size() <= max_peer_reason;
}

bool well_formed(const robot_state_msg& m, std::int32_t team_size) {
  return m.robot >= 0 && m.robot < team_size && m.activity <= robot_activity::starting;
}

std::string done_mark(std::int32_t node, std::int32_t robot) {
  return std::string(task::limits::reserved_name_prefix) + std::to_string(node) + "/" + std::to_string(robot);
}

bool parse_done_mark(const std::string& p, std::int32_t& node, std::int32_t& robot) {
  const std::string prefix = task::limits::reserved_name_prefix;
  if (p.compare(0, prefix.size(), prefix) != 0) return false;
  const char* s = p.c_str() + prefix.size();
  char* end = nullptr;
  errno = 0;
  long n = std::strtol(s, &end, 10);
  if (end == s || *end != '/' || errno) return false;
  s = end + 1;
  long r = std::strtol(s, &end, 10);
  if (end == s || *end != '\0' || errno || n < 0 || r < 0 || n > INT32_MAX || r > INT32_MAX) return false;
  node = static_cast<std::int32_t>(n);
  robot = static_cast<std::int32_t>(r);
  return true;
}

void register_messages(caf::actor_system_config& cfg) {
  cfg.add_message_type<activation_msg>("teamtree.activation_msg");
  cfg.add_message_type<status_msg>("teamtree.status_msg");
  cfg.add_message_type<let_go_msg>("teamtree.let_go_msg");
  cfg.add_message_type<leaf_msg>("teamtree.leaf_msg");
  cfg.add_message_type<start_msg>("teamtree.start_msg");
  cfg.add_message_type<peer_msg>("teamtree.peer_msg");
  cfg.add_message_type<peer_ack_msg>("teamtree.peer_ack_msg");
  cfg.add_message_type<quarantine_msg>("teamtree.quarantine_msg");
  cfg.add_message_type<quarantine_over_msg>("teamtree.quarantine_over_msg");
  cfg.add_message_type<await_state_msg>("teamtree.await_state_msg");
  cfg.add_message_type<robot_state_msg>("teamtree.robot_state_msg");
  cfg.add_message_type<team_ready_robots_msg>("teamtree.team_ready_robots_msg");
  cfg.add_message_type<peer_link_msg>("teamtree.peer_link_msg");
  cfg.add_message_type<peer_lost_msg>("teamtree.peer_lost_msg");
  cfg.add_message_type<done_before_msg>("teamtree.done_before_msg");
  cfg.add_message_type<team_link_msg>("teamtree.team_link_msg");
  cfg.add_message_type<std::vector<caf::actor>>("teamtree.actor_list");
  cfg.add_message_type<abort_msg>("teamtree.abort_msg");
  cfg.add_message_type<timer_msg>("teamtree.timer_msg");
  cfg.add_message_type<schedule_msg>("teamtree.schedule_msg");
  cfg.add_message_type<unschedule_msg>("teamtree.unschedule_msg");
  cfg.add_message_type<world_set_msg>("teamtree.world_set_msg");
  cfg.add_message_type<world_value_msg>("teamtree.world_value_msg");
  cfg.add_message_type<world_update_msg>("teamtree.world_update_msg");
  cfg.add_message_type<world_subscribe_msg>("teamtree.world_subscribe_msg");
  cfg.add_message_type<decide_msg>("teamtree.decide_msg");
  cfg.add_message_type<act_msg>("teamtree.act_msg");
  cfg.add_message_type<decided_msg>("teamtree.decided_msg");
  cfg.add_message_type<explain_msg>("teamtree.explain_msg");
  cfg.add_message_type<explanation_msg>("teamtree.explanation_msg");
  cfg.add_message_type<std::vector<task::leaf_block>>("teamtree.leaf_blocks");
  cfg.add_message_type<task_end_msg>("teamtree.task_end_msg");
  cfg.add_message_type<job_done_msg>("teamtree.job_done_msg");
}

}  // namespace teamtree::actors
