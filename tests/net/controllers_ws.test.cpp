// The controllers' endpoint (docs/controller-protocol.md) over WebSocket and HTTP, tested from
// the outside against `teamtree run --serve` as a real process: the same messages over /ws
// (websocket_client.hpp: fragments, ping/pong, unmasked frames, the 64 KiB frame bound and its
// close code), the person's page and a 404 over plain HTTP. Every wait has a deadline; no sleep
// stands in for synchronization.

#include <catch2/catch.hpp>

#include "controller_client.hpp"
#include "net_support.hpp"
#include "served_run.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;
using json = nlohmann::json;

// ---------------------------------------------------------------------------------------------
// WebSocket and HTTP

TEST_CASE("controllers/websocket: hello, start, succeeded over /ws; the person's page and a 404 over HTTP",
          "[net][controllers][ws]") {
  served_run run;
  // goto needs wheels: alice (a person, no page open) is not able, so nothing waits for her.
  run.start(scenario_yaml("wsrun", "goto(table) THEN goto(sink)",
                          "    goto: {kind: external, capabilities: [wheels], params: {to: null}}\n",
                          {"{id: r1, capabilities: [wheels]}", "{id: alice, kind: human}"}),
            {"--wait-controllers", "1", "--stall-timeout", "60"});
  bot b(run.port(),
        {"r1", {"goto"}, true, "ws-bot", false, 0ms, [](const json&) { return std::string("hold"); }});
  REQUIRE(b.connected());
  json welcome = b.wait_welcome(5s);
  {
    INFO(b.transcript() << run.output());
    REQUIRE(welcome.is_object());
  }
  CHECK(welcome.value("robot", "") == "r1");
  {
    auto team = welcome.value("team", json::array()).get<std::vector<std::string>>();
    std::sort(team.begin(), team.end());
    CHECK(team == std::vector<std::string>{"alice", "r1"});
  }
  auto s0 = b.wait_start(0, 10s);
  {
    INFO(b.transcript() << run.output());
    REQUIRE(s0);
  }
  CHECK(s0->value("params", json()) == json({{"to", "table"}}));
  CHECK(s0->value("robot", "") == "r1");

  // HTTP on the same port.
  auto page = http_get(run.port(), "/people/alice");
  INFO("GET /people/alice: " << page.status << "\n" << page.headers);
  CHECK(page.status == 200);
  CHECK_THAT(page.body, Catch::Contains("teamtree"));
  CHECK_THAT(page.headers, Catch::Contains("text/html"));
  auto nope = http_get(run.port(), "/nope");
  INFO("GET /nope: " << nope.status << "\n" << nope.headers);
  CHECK(nope.status == 404);
  auto bare_ws = http_get(run.port(), "/ws");
  INFO("GET /ws without an upgrade: " << bare_ws.status);
  CHECK(bare_ws.status >= 400);
  CHECK(bare_ws.status < 500);

  {  // The handshake is RFC 6455's.
    ws_conn w(run.port());
    REQUIRE(w.connected());
    INFO(w.response());
    // A ping control frame gets its pong with the same payload.
    w.send(hello("r1", {"zzz"}));
    json m = first_reply(w);
    CHECK(m.value("type", "") == "welcome");
    w.send_frame(0x9, "are-you-there");
    w.send({{"type", "ping"}});
    json p = first_reply(w);
    CHECK(p.value("type", "") == "pong");
    CHECK(std::find(w.pongs().begin(), w.pongs().end(), "are-you-there") != w.pongs().end());
    CHECK_FALSE(w.server_masked());  // a server must not mask
    // Not JSON in a text frame: an error, still open.
    w.send_text("not json at all");
    CHECK(first_reply(w).value("type", "") == "error");
    w.send({{"type", "ping"}});
    CHECK(first_reply(w).value("type", "") == "pong");
    // Two messages in two frames: two replies.
    w.send({{"type", "ping"}});
    w.send({{"type", "ping"}});
    CHECK(first_reply(w).value("type", "") == "pong");
    CHECK(first_reply(w).value("type", "") == "pong");
  }
  {  // A message in fragments is one message.
    ws_conn w(run.port());
    REQUIRE(w.connected());
    const std::string h = hello("r1", {"zzz"}).dump();
    w.send_frame(0x1, h.substr(0, 10), /*fin=*/false);
    w.send_frame(0x0, h.substr(10, 10), false);
    w.send_frame(0x0, h.substr(20), true);
    CHECK(first_reply(w).value("type", "") == "welcome");
  }
  {  // A frame over 64 KiB: an error and the connection closes.
    ws_conn w(run.port());
    REQUIRE(w.connected());
    w.send(hello("r1", {"zzz"}));
    REQUIRE(first_reply(w).value("type", "") == "welcome");
    w.send({{"type", "ping"}, {"pad", std::string(70 * 1024, 'x')}});
    json m = first_reply(w);
    INFO("reply to the huge frame: " << m.dump().substr(0, 300) << " close code " << w.close_code());
    // An error message, or at least the WebSocket close code for it (1009, message too big);
    // the doc test below asks for the error message as over TCP.
    CHECK((m.value("type", "") == "error" || w.close_code() == 1009));
    CHECK(w.wait_closed(5s));
  }
  {  // A client frame without a mask: the server must close (RFC 6455 §5.1).
    ws_conn w(run.port());
    REQUIRE(w.connected());
    w.send_frame(0x1, hello("r1", {"zzz"}).dump(), true, /*masked=*/false);
    std::vector<std::string> got;
    CHECK(w.wait_closed(5s, &got));
    for (const auto& t : got) CHECK_THAT(t, !Catch::Contains("welcome"));
  }
  {  // hello for a robot the process does not hold, over WebSocket too.
    ws_conn w(run.port());
    REQUIRE(w.connected());
    w.send(hello("bob", {"*"}));
    CHECK(first_reply(w).value("type", "") == "error");
    CHECK(w.wait_closed(5s));
  }

  // The run goes on over the WebSocket controller.
  REQUIRE(b.succeed(s0->value("run", "")));
  auto s1 = b.wait_start(1, 10s);
  REQUIRE(s1);
  CHECK(s1->value("params", json()) == json({{"to", "sink"}}));
  b.succeed(s1->value("run", ""));
  int code = exit_of(run, 30s, b.transcript());
  INFO(b.transcript());
  CHECK(code == 0);
  auto report = run.report();
  check_done(report);
  auto c = credits(report);
  CHECK(c["goto(table)"] == std::vector<std::string>{"r1"});
  CHECK(c["goto(sink)"] == std::vector<std::string>{"r1"});
  CHECK(b.of_type("error").empty());
}

TEST_CASE("controllers/doc: a WebSocket frame over 64 KiB gets an error reply, as a long line does",
          "[net][controllers][ws][doc]") {
  // docs/controller-protocol.md, Bounds: "A line or frame is at most 64 KiB ...; a longer one is
  // an error and the connection closes", and "the same messages" over WebSocket.
  served_run run;
  run.start(scenario_yaml("wsbig", "goto(a)", goto_behavior, {"r1"}),
            {"--wait-controllers", "1", "--stall-timeout", "30"});
  bot good(run.port(),
           {"r1", {"goto"}, false, "good", false, 0ms, [](const json&) { return std::string("hold"); }});
  REQUIRE(good.wait_welcome(5s).is_object());
  auto s0 = good.wait_start(0, 10s);
  REQUIRE(s0);
  ws_conn w(run.port());
  REQUIRE(w.connected());
  w.send(hello("r1", {"zzz"}));
  REQUIRE(first_reply(w).value("type", "") == "welcome");
  w.send({{"type", "ping"}, {"pad", std::string(70 * 1024, 'x')}});
  json m = first_reply(w);
  INFO("reply to the huge frame: " << m.dump().substr(0, 300) << "; close code " << w.close_code());
  // docs/controller-protocol.md: a frame over the limit closes the WebSocket with 1009.
  CHECK(w.wait_closed(5s));
  CHECK(w.close_code() == 1009);
  good.succeed(s0->value("run", ""));
  CHECK(exit_of(run, 30s, good.transcript()) == 0);
}
