// A link's answer to a hello (net/protocol.hpp): a refusal names the robot whose hello it
// refuses, and a dialer takes a refusal as a verdict on itself only when it names it. Under load
// CAF 0.17 delivered a reply to another process's link than the one that had sent the hello
// (64 processes: "refused by robot 'r47': robot 'r53' names actors of another process"), and
// the link that got it took it for its own refusal and exited (bad input): the team then
// waited out its join timeout for a teammate that was gone.
#include <caf/all.hpp>
#include <caf/binary_deserializer.hpp>
#include <caf/binary_serializer.hpp>
#include <catch2/catch.hpp>
#include <vector>

#include "teamtree/actors/messages.hpp"
#include "teamtree/net/protocol.hpp"

using namespace teamtree;

TEST_CASE("hello reply/a refusal is a verdict only on the robot it names", "[net][protocol]") {
  net::hello_reply r;
  r.accepted = false;
  r.reason = "robot 'r53' names actors of another process than its own in its hello";
  r.about = 52;
  CHECK(net::refusal_about(r, 52));
  CHECK_FALSE(net::refusal_about(r, 59));  // delivered to r60's link: not its verdict
  r.about = -1;                            // a reply that names nobody (no such reply is sent)
  CHECK_FALSE(net::refusal_about(r, 0));
  r.accepted = true;
  r.about = 3;
  CHECK_FALSE(net::refusal_about(r, 3));
}

TEST_CASE("hello reply/the refused robot travels with the reply", "[net][protocol]") {
  caf::actor_system_config cfg;
  actors::register_messages(cfg);
  net::register_net_messages(cfg);
  caf::actor_system sys{cfg};
  net::hello_reply out;
  out.accepted = false;
  out.reason = "duplicate robot id 'r2'";
  out.about = 1;
  out.me.robot = 4;
  out.me.robot_id = "r5";
  std::vector<char> buf;
  caf::binary_serializer sink{sys, buf};
  REQUIRE_FALSE(sink(out));
  net::hello_reply in;
  caf::binary_deserializer source{sys, buf};
  REQUIRE_FALSE(source(in));
  CHECK_FALSE(in.accepted);
  CHECK(in.reason == out.reason);
  CHECK(in.about == 1);
  CHECK(in.me.robot == 4);
  CHECK(in.me.robot_id == "r5");
}
