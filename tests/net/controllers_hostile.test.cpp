// The controllers' endpoint (docs/controller-protocol.md) under hostile input, tested from the
// outside against `teamtree run --serve` as a real process: malformed and out-of-place messages
// get an error each, and the bounds hold (64 KiB a line, hello within 10 s, 64 connections, a
// controller that never reads dropped at 1,000 queued messages) while the test's own good
// controller's run goes on undisturbed. Every wait has a deadline; no sleep stands in for
// synchronization.

#include <catch2/catch.hpp>

#include "controller_client.hpp"
#include "net_support.hpp"
#include "served_run.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;
using json = nlohmann::json;

// ---------------------------------------------------------------------------------------------
// Hostile input

TEST_CASE("controllers/hostile input gets an error each, the bounds hold, and the run is not disturbed",
          "[net][controllers][hostile]") {
  served_run run;
  run.start(scenario_yaml("hostile", "goto(table) THEN goto(sink)", goto_behavior, {"r1"}),
            {"--wait-controllers", "1", "--stall-timeout", "60"});
  // The connection that never says hello: the clock starts now.
  line_conn mute(run.port());
  const auto mute_at = clock_type::now();
  REQUIRE(mute.connected());
  std::atomic<double> mute_closed_after{-1};
  std::thread mute_watch([&] {
    if (mute.wait_closed(20s)) mute_closed_after = seconds_d(clock_type::now() - mute_at).count();
  });
  struct joiner {
    std::thread& t;
    ~joiner() {
      if (t.joinable()) t.join();
    }
  } join_mute{mute_watch};

  bot good(run.port(),
           {"r1", {"goto"}, false, "good", false, 0ms, [](const json&) { return std::string("hold"); }});
  REQUIRE(good.wait_welcome(5s).is_object());
  auto s0 = good.wait_start(0, 10s);
  INFO(good.transcript() << run.output());
  REQUIRE(s0);
  const std::string r1_run = s0->value("run", "");
  REQUIRE(!r1_run.empty());

  auto expect_error = [&](conn& c, const std::string& what) {
    json m = first_reply(c);
    INFO("sent: " << what << "\nreply: " << m.dump());
    CHECK(m.value("type", "") == "error");
    if (m.value("type", "") == "error") {
      CHECK(m["message"].is_string());
      CHECK(m.contains("line"));
    }
    return m;
  };

  {  // Before hello.
    // A message before hello.
    line_conn b(run.port());
    b.send({{"type", "succeeded"}, {"run", r1_run}});
    expect_error(b, "succeeded before hello");
    line_conn g(run.port());
    g.write_raw("hello?\n");
    expect_error(g, "non-JSON before hello");
    // hello with protocol 2: an error naming the versions spoken, then the connection closes.
    line_conn c(run.port());
    c.send(hello("r1", {"goto"}, 2));
    json m = expect_error(c, "hello protocol 2");
    CHECK_THAT(m.value("message", ""), Catch::Contains("1"));
    CHECK(c.wait_closed(5s));
    // hello for a robot this process does not hold.
    line_conn d(run.port());
    d.send(hello("r9", {"goto"}));
    m = expect_error(d, "hello for r9");
    CHECK_THAT(m.value("message", ""), Catch::Contains("r9"));
    CHECK(d.wait_closed(5s));
    // hello with a wrong field type, or without a field (whether these close: the doc test below).
    line_conn e(run.port());
    e.send({{"type", "hello"}, {"protocol", 1}, {"robot", "r1"}, {"kinds", "goto"}});
    expect_error(e, "hello with kinds a string");
    line_conn f(run.port());
    f.send({{"type", "hello"}, {"protocol", "1"}, {"robot", "r1"}, {"kinds", {"goto"}}});
    expect_error(f, "hello with protocol a string");
    line_conn h(run.port());
    h.send({{"type", "hello"}, {"protocol", 1}, {"kinds", {"goto"}}});
    expect_error(h, "hello without robot");
  }

  {  // After a hello: one bad message at a time, each answered by an error.
    line_conn h(run.port());
    h.send(hello("r1", {"zzz"}));
    {
      json w = first_reply(h);
      INFO(w.dump());
      REQUIRE(w.value("type", "") == "welcome");
    }
    const std::vector<std::string> bad{
        "this is not json",
        "{\"type\": ",
        "[1,2,3]",
        "\"just a string\"",
        "42",
        "null",
        "{}",
        "{\"kind\":\"ping\"}",
        "{\"type\":5}",
        "{\"type\":null}",
        "{\"type\":[\"ping\"]}",
        "{\"type\":\"frobnicate\"}",
        "{\"type\":\"succeeded\"}",
        "{\"type\":\"succeeded\",\"run\":5}",
        "{\"type\":\"succeeded\",\"run\":\"" + r1_run + "\"}",
        "{\"type\":\"failed\",\"run\":\"" + r1_run + "\",\"reason\":\"sabotage\"}",
        "{\"type\":\"achieved\",\"run\":\"" + r1_run + "\"}",
        "{\"type\":\"lost\",\"run\":\"" + r1_run + "\"}",
        "{\"type\":\"progress\",\"run\":\"" + r1_run + "\",\"fraction\":0.5,\"note\":\"sabotage\"}",
        "{\"type\":\"succeeded\",\"run\":\"r1/9.9/99\"}",
        "{\"type\":\"failed\",\"run\":\"whatever\",\"reason\":3}",
        "{\"type\":\"value\",\"name\":5,\"value\":1}",
        "{\"type\":\"value\",\"value\":1}",
        "{\"type\":\"set\",\"predicate\":\"p\",\"value\":\"yes\"}",
        "{\"type\":\"set\",\"predicate\":7,\"value\":true}",
        "{\"type\":\"claim\"}",
        "\xff\xfe{\"type\":\"ping\"}",
    };
    for (const auto& line : bad) {
      h.write_raw(line + "\n");
      json m = expect_error(h, line);
      if (m.value("type", "") == "error") CHECK(m["line"].is_string());
      // The connection stays: a ping still gets its pong.
      h.send({{"type", "ping"}});
      json p = first_reply(h);
      INFO("after " << line << ": " << p.dump());
      CHECK(p.value("type", "") == "pong");
    }
    // The good controller's own wrong field type.
    const size_t before = good.received_count();
    good.send({{"type", "progress"}, {"run", r1_run}, {"fraction", "half"}});
    auto err = good.wait_message("error", before, 5s);
    CHECK(err.has_value());
    // The run was not completed by anyone else: no second start within a second.
    CHECK_FALSE(good.wait_start(1, 1s).has_value());
  }

  {  // The 64 KiB bound.
    // A line over 64 KiB: an error, and the connection closes.
    line_conn big(run.port());
    big.send(hello("r1", {"zzz"}));
    REQUIRE(first_reply(big).value("type", "") == "welcome");
    const std::string huge = "{\"type\":\"ping\",\"pad\":\"" + std::string(70 * 1024, 'x') + "\"}\n";
    big.write_raw(huge);
    json m = first_reply(big);
    INFO("reply to the huge line: " << m.dump().substr(0, 300));
    CHECK(m.value("type", "") == "error");
    if (m.contains("line") && m["line"].is_string()) CHECK(m["line"].get<std::string>().size() < 4096);
    CHECK(big.wait_closed(5s));
    // Bytes without a newline, on and on (before hello): the connection closes.
    line_conn stream(run.port());
    stream.write_raw(std::string(100 * 1024, 'y'));
    std::vector<std::string> got;
    CHECK(stream.wait_closed(5s, &got));
    // Just under the bound is fine.
    line_conn near(run.port());
    near.send(hello("r1", {"zzz"}));
    REQUIRE(first_reply(near).value("type", "") == "welcome");
    std::string pad(60 * 1024, 'z');
    near.send({{"type", "ping"}, {"pad", pad}});
    CHECK(first_reply(near).value("type", "") == "pong");
  }

  // The connection that never said hello is dropped within 10 s (not much later, not early).
  mute_watch.join();
  const double after = mute_closed_after;
  INFO("the connection without hello closed after " << after << " s (-1: not within 20 s)");
  CHECK(after > 0);
  CHECK(after <= 12.5);
  CHECK(after >= 9.0);

  // Now the good controller finishes; the run is as if nothing had happened.
  REQUIRE(good.succeed(r1_run));
  auto s1 = good.wait_start(1, 10s);
  REQUIRE(s1);
  CHECK(s1->value("params", json()) == json({{"to", "sink"}}));
  CHECK(s1->value("attempt", 0) == 1);
  good.succeed(s1->value("run", ""));
  int code = exit_of(run, 30s, good.transcript());
  CHECK(code == 0);
  auto report = run.report();
  check_done(report);
  auto nodes = node_credits(report);
  CHECK(nodes["0.0"] == std::vector<std::string>{"r1"});
  CHECK(nodes["0.1"] == std::vector<std::string>{"r1"});
  auto trace = run.trace();
  CHECK(trace_events(trace, "fail").empty());
  CHECK(trace_events(trace, "end").size() == 2);
  CHECK(trace_events(trace, "start").size() == 2);
  CHECK(slurp(run.trace_path()).find("sabotage") == std::string::npos);
  // Only the good controller's own refused progress is an error it got.
  CHECK(good.of_type("error").size() == 1);
}

TEST_CASE("controllers/more than 64 connections at once: the extra ones are refused, the run still works",
          "[net][controllers][hostile]") {
  served_run run;
  run.start(scenario_yaml("many", "goto(table) THEN goto(sink)", goto_behavior, {"r1"}),
            {"--wait-controllers", "1", "--stall-timeout", "60"});
  bot good(run.port(),
           {"r1", {"goto"}, false, "good", false, 0ms, [](const json&) { return std::string("hold"); }});
  REQUIRE(good.wait_welcome(5s).is_object());
  auto s0 = good.wait_start(0, 10s);
  REQUIRE(s0);

  std::vector<std::unique_ptr<line_conn>> extra;
  for (int i = 0; i < 70; ++i) {
    extra.push_back(std::make_unique<line_conn>(run.port()));
    if (extra.back()->connected()) extra.back()->send(hello("r1", {"zzz"}));
  }
  int welcomed = 0, refused_closed = 0, no_answer = 0, not_connected = 0;
  for (auto& c : extra) {
    if (!c->connected()) {
      ++not_connected;
      continue;
    }
    json m = first_reply(*c, 5s);
    const std::string t = m.value("type", "");
    if (t == "welcome")
      ++welcomed;
    else if (t == "<nothing>")
      ++no_answer;
    else if (c->wait_closed(5s))
      ++refused_closed;
    else
      ++no_answer;
  }
  INFO("welcomed " << welcomed << ", refused (closed) " << refused_closed << ", no answer " << no_answer
                   << ", connect failed " << not_connected << "\n"
                   << run.output());
  // 64 at once, the good controller among them.
  CHECK(welcomed <= 63);
  CHECK(welcomed >= 60);
  CHECK(refused_closed + not_connected >= 70 - 63);
  CHECK(no_answer == 0);
  // The good one was not disturbed and the extra ones' slots come back when they go.
  extra.clear();
  bool again = wait_until(
      [&] {
        line_conn c(run.port());
        c.send(hello("r1", {"zzz"}));
        return first_reply(c, 2s).value("type", "") == "welcome";
      },
      10s);
  CHECK(again);
  REQUIRE(good.succeed(s0->value("run", "")));
  auto s1 = good.wait_start(1, 10s);
  REQUIRE(s1);
  good.succeed(s1->value("run", ""));
  int code = exit_of(run, 30s, good.transcript());
  CHECK(code == 0);
  check_done(run.report());
  CHECK(good.of_type("error").empty());
}

TEST_CASE("controllers/a controller that never reads is dropped and does not slow the others",
          "[net][controllers][hostile]") {
  served_run run;
  // A chain of 20 steps that only r1 serves; r2's controller floods and never reads.
  std::string tree;
  for (int i = 0; i < 20; ++i) tree += (i ? " THEN " : "") + std::string("step(") + std::to_string(i) + ")";
  const std::string behaviors = "    step: {kind: external, params: {n: null}}\n";
  run.start(scenario_yaml("silent", tree, behaviors, {"r1", "r2"}),
            {"--wait-controllers", "2", "--stall-timeout", "60"});

  bot worker(run.port(), {"r1", {"step"}, false, "worker", false, 50ms, {}});
  REQUIRE(worker.wait_welcome(5s).is_object());
  line_conn silent(run.port(), /*rcvbuf=*/4096);
  REQUIRE(silent.connected());
  silent.send({{"type", "hello"}, {"protocol", 1}, {"robot", "r2"}, {"kinds", {"zzz"}}, {"state", true}});
  REQUIRE(first_reply(silent).value("type", "") == "welcome");  // the last thing it reads until the end
  // Pings (each answered by a pong it never reads), from a thread of its own.
  std::atomic<bool> stop{false};
  std::atomic<long> sent{0};
  std::atomic<bool> send_failed{false};
  std::thread flood([&] {
    const std::string ping = "{\"type\":\"ping\"}\n";
    std::string chunk;
    for (int i = 0; i < 4096; ++i) chunk += ping;
    auto deadline = clock_type::now() + 20s;
    while (!stop && clock_type::now() < deadline && sent < 2'000'000) {
      if (!silent.write_raw(chunk)) {
        send_failed = silent.write_failed();
        break;
      }
      sent += 4096;
    }
  });

  auto code = run.proc().wait(40s);
  stop = true;
  flood.join();
  INFO(worker.transcript().substr(0, 4000) << run.output());
  INFO("pings sent " << sent << ", a send failed: " << send_failed);
  REQUIRE(code.has_value());
  CHECK(*code == 0);
  check_done(run.report());
  // Each step went on promptly after the step before was answered.
  auto starts = worker.starts();
  auto answered = worker.answered();
  REQUIRE(starts.size() == 20);
  double worst = 0;
  for (size_t i = 1; i < starts.size(); ++i) {
    const std::string prev = starts[i - 1].msg.value("run", "");
    REQUIRE(answered.count(prev));
    worst = std::max(worst, seconds_d(starts[i].at - answered.at(prev)).count());
  }
  INFO("worst wait for the next start: " << worst << " s");
  CHECK(worst < 1.0);
  CHECK(seconds_d(starts.back().at - starts.front().at).count() < 20 * 0.05 + 10.0);
  // The silent one was dropped: its sends broke, or what it finally reads ends (after at most
  // what the queue and the kernel's buffers held).
  bool dropped = send_failed.load();
  if (!dropped) dropped = silent.wait_closed(10s);
  CHECK(dropped);
}
