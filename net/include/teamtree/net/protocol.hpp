#pragma once
// What robots in different processes say to each other before their node actors talk directly:
// the handshake (team, robot id, task fingerprint, protocol version) and the node directory.

#include <caf/all.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::net {

// 2: hello_done_msg; 3: courier, wants_state; 4: peer_ack_msg, hello_reply::about;
// 5: hello_msg::working
constexpr std::int32_t protocol_version = 5;

/// Link → link: who I am, and the handles of my robot and of its courier (where my teammates'
/// nodes send their peer messages to mine).
struct hello_msg {
  std::int32_t protocol = protocol_version;
  std::string team;
  std::string robot_id;
  std::int32_t robot = 0;  // rank in the team file
  std::string fingerprint;
  caf::actor link;
  caf::actor robot_actor;
  caf::actor courier;
  /// This process was frozen: it waits for the whole state of every teammate, also of the
  /// nodes that have nothing to tell (else those tell only what is done, claimed or held).
  bool wants_state = false;
  /// This process has met its team (it works, or is about to). One that has not may be a
  /// restart or a late joiner: a working teammate tells it its whole state, and it starts
  /// nothing before that state is in (docs/semantics.md §8).
  bool working = false;
};

/// The answer to hello: accepted (with the answerer's own hello) or refused with why.
struct hello_reply {
  bool accepted = false;
  std::string reason;
  hello_msg me;
  /// A refusal: the robot index the refused hello claimed. Under load CAF 0.17 can deliver a
  /// reply to another process's link than the one that sent the hello (seen with 64 processes:
  /// "refused by robot 'r47': robot 'r53' names actors of another process"); a refusal about
  /// another robot is no verdict on us.
  std::int32_t about = -1;
};

/// Whether a refusal in `r` is about the hello of robot `me` (and so a verdict on us).
inline bool refusal_about(const hello_reply& r, std::int32_t me) {
  return !r.accepted && r.about == me;
}

/// Link → link: the dialer accepted the answer to its hello (so its robot is telling our nodes
/// its state): only now does the answering robot count it as linked.
struct hello_done_msg {
  std::int32_t robot = 0;
};

/// Link → link: this robot's task is done and its process is about to end (left, not lost).
struct bye_msg {
  std::int32_t robot = 0;
};
/// Process → its link: say bye to every teammate.
using leave_atom = caf::atom_constant<caf::atom("tt_leave")>;
/// Process → its link after a freeze: exchange the whole state with every teammate again, also
/// with those whose connection survived (link → link: resync_msg).
using resync_atom = caf::atom_constant<caf::atom("tt_resync")>;
struct resync_msg {
  std::int32_t robot = 0;
};

/// Link → link, passed on to the process: this robot has linked with every teammate. A robot
/// process starts working once every teammate has said so (or at its join timeout): the team
/// starts together, after the linking, which on a machine of many robot processes is a storm of
/// handshakes that slows every message (a robot that started as soon as its own links were made
/// raced teammates whose claims came late).
struct team_ready_msg {
  std::int32_t robot = 0;
};
/// Process → its link: linked with every teammate; tell them (and any that links later).
using linked_all_atom = caf::atom_constant<caf::atom("tt_allnk")>;

/// Link → its process: a teammate joined, was lost, or this robot was refused (fatal).
struct linked_msg {
  std::int32_t robot = 0;
  bool working = false;  // it had met its team: it is telling our nodes its whole state
};
struct lost_msg {
  std::int32_t robot = 0;
  std::string why;
};
/// What a refusal at the handshake means for this robot:
///   us        it was refused (a live process has its id, its certificate, …): it stops;
///   mismatch  it and a teammate run different tasks, teams or protocols (whichever of the two
///             found it): fatal while it meets its team; once it works, the other one is the
///             newcomer that cannot join, and it keeps its team;
///   stranger  it refused a process that is not its teammate: logged only.
enum class refusal_kind : std::uint8_t { us, mismatch, stranger };
struct refused_msg {
  std::string reason;
  refusal_kind kind = refusal_kind::us;
};

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, hello_msg& x) {
  return f(caf::meta::type_name("hello_msg"), x.protocol, x.team, x.robot_id, x.robot, x.fingerprint, x.link,
           x.robot_actor, x.courier, x.wants_state, x.working);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, hello_reply& x) {
  return f(caf::meta::type_name("hello_reply"), x.accepted, x.reason, x.me, x.about);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, hello_done_msg& x) {
  return f(caf::meta::type_name("hello_done_msg"), x.robot);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, bye_msg& x) {
  return f(caf::meta::type_name("bye_msg"), x.robot);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, resync_msg& x) {
  return f(caf::meta::type_name("resync_msg"), x.robot);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, team_ready_msg& x) {
  return f(caf::meta::type_name("team_ready_msg"), x.robot);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, linked_msg& x) {
  return f(caf::meta::type_name("linked_msg"), x.robot, x.working);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, lost_msg& x) {
  return f(caf::meta::type_name("lost_msg"), x.robot, x.why);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, refused_msg& x) {
  return f(caf::meta::type_name("refused_msg"), x.reason, x.kind);
}

/// Every type that crosses processes: the actors' messages and these (one place, all processes).
void register_net_messages(caf::actor_system_config& cfg);

/// Whether `h` may join the team of `me` (empty) or why not, naming the robot and the values.
std::string check_hello(const hello_msg& h, const std::string& team, const std::string& fingerprint,
                        const std::vector<task::robot_spec>& robots, std::int32_t me);

/// A robot's port: its own, or the world's port + 1 + its rank in `robots` (the team that runs,
/// which --robots N may make other than the file's).
int port_of(const task::scenario_spec& team, const std::vector<task::robot_spec>& robots, size_t rank);

/// This machine's range of ephemeral ports (/proc/sys/net/ipv4/ip_local_port_range), from which
/// outgoing connections take their source port; nullopt when it cannot be read.
std::optional<std::pair<int, int>> ephemeral_ports();

/// Why the team's listening ports (the world's and every robot's) may be taken before their
/// process listens — those inside [lo, hi], the ephemeral range: any outgoing connection on the
/// machine (a teammate dialing another) may take one as its source port — or "" when none is.
std::string ports_in_ephemeral_range(const task::scenario_spec& team,
                                     const std::vector<task::robot_spec>& robots, std::pair<int, int> range);

}  // namespace teamtree::net
