// GET /metrics (docs/user-guide.md#metrics) from the outside: the endpoint's route itself, then
// `teamtree run --serve` and `teamtree robot --serve` as real processes on the real clock,
// scraped over plain HTTP while they run and after (--linger), the text read by a strict reader
// of the exposition format (metrics_parse.hpp) and its counts held against the --json report.

#include <catch2/catch.hpp>

#include "controller_client.hpp"
#include "metrics_parse.hpp"
#include "net_support.hpp"
#include "teamtree/net/endpoint.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

struct scrape {
  http_response http;
  prom_doc doc;
};

scrape get_metrics(int port) {
  scrape s;
  s.http = http_get(port, "/metrics");
  s.doc = parse_prometheus(s.http.body);
  return s;
}

double per_robot(const prom_doc& d, const std::string& name, const std::string& robot) {
  return d.value(name, {{"robot", robot}}).value_or(-1);
}

/// The robots' completions as the report credits them.
size_t report_behaviors(const json& report, const std::string& robot) {
  if (!report.contains("robots") || !report["robots"].contains(robot)) return 0;
  return report["robots"][robot].value("behaviors", json::array()).size();
}

/// While the run goes: well formed, and no robot has completed more than it started.
void check_during(const scrape& s, const std::vector<std::string>& robots) {
  INFO(s.http.body << s.doc.error_text());
  REQUIRE(s.http.status == 200);
  CHECK(s.doc.errors.empty());
  for (const auto& r : robots) {
    INFO("robot " << r);
    CHECK(per_robot(s.doc, "teamtree_behaviors_started_total", r) >=
          per_robot(s.doc, "teamtree_behaviors_completed_total", r));
  }
}

/// After the run: the counts the report has.
void check_against_report(const scrape& s, const json& report, const std::vector<std::string>& robots) {
  INFO(s.http.body << s.doc.error_text() << "\nreport: " << report.dump());
  REQUIRE(report.is_object());
  REQUIRE(s.http.status == 200);
  CHECK(s.doc.errors.empty());
  CHECK(s.doc.value("teamtree_run_ended") == 1);
  for (const auto& r : robots) {
    INFO("robot " << r);
    CHECK(per_robot(s.doc, "teamtree_behaviors_completed_total", r) ==
          static_cast<double>(report_behaviors(report, r)));
    CHECK(per_robot(s.doc, "teamtree_behaviors_started_total", r) >=
          per_robot(s.doc, "teamtree_behaviors_completed_total", r));
  }
  CHECK(s.doc.of("teamtree_behaviors_started_total").size() == robots.size());
  CHECK(s.doc.value("teamtree_conflicts_total") == report.value("conflicts", -1));
  CHECK(s.doc.value("teamtree_duplicate_completions_total") == report.value("duplicates", -1));
  CHECK(s.doc.value("teamtree_messages_total", {{"scope", "local"}}) ==
        report["messages"].value("local", -1.0));
  CHECK(s.doc.value("teamtree_messages_total", {{"scope", "between_robots"}}) ==
        report["messages"].value("remote", -1.0));
  CHECK(s.doc.value("teamtree_decision_latency_seconds_count").value_or(0) >= 1);
  // The report's makespan is within the run, whose world time went on a little after it.
  CHECK(s.doc.value("teamtree_world_time_seconds").value_or(0) >= report.value("makespan", 1e9) - 0.05);
}

const std::regex ended_line("^the run has ended; still serving");

}  // namespace

TEST_CASE("metrics/endpoint: GET /metrics serves what the hook makes, as 0.0.4 text; 404 without a hook",
          "[net][metrics]") {
  teamtree::behaviors::controller_hub hub;
  {
    teamtree::net::endpoint_info info;
    info.task = "t";
    int calls = 0;
    info.metrics = [&calls] {
      ++calls;
      return std::string("# HELP x_total x\n# TYPE x_total counter\nx_total ") + std::to_string(calls) + "\n";
    };
    teamtree::net::endpoint ep(hub, "127.0.0.1", 0, info);
    auto first = http_get(ep.port(), "/metrics");
    auto second = http_get(ep.port(), "/metrics?format=text");
    INFO(first.headers << first.body);
    CHECK(first.status == 200);
    CHECK(first.headers.find("content-type: text/plain; version=0.0.4; charset=utf-8") != std::string::npos);
    CHECK(first.body == "# HELP x_total x\n# TYPE x_total counter\nx_total 1\n");
    CHECK(second.body.find("x_total 2\n") != std::string::npos);  // made anew at each scrape
  }
  {
    teamtree::net::endpoint ep(hub, "127.0.0.1", 0, teamtree::net::endpoint_info{});
    auto r = http_get(ep.port(), "/metrics");
    INFO(r.headers << r.body);
    CHECK(r.status == 404);
    CHECK(r.body.find("no metrics") != std::string::npos);
  }
}

TEST_CASE("metrics/run: scraped while a real-clock run goes and after it, the counts are the report's",
          "[net][metrics]") {
  temp_dir dir;
  const std::string json_path = (dir.path() / "report.json").string();
  // Three identical robots on tea-and-sandwich at 3x: about 3 s of wall time, and claims to
  // contest at the start (conflicts, maybe).
  process p({TEAMTREE_BINARY, "run", (source_dir() / "configs" / "tea_and_sandwich_2robots.yaml").string(),
             "-n", "3", "--clock", "real", "--speed", "3", "--serve", "127.0.0.1:0", "--linger", "60",
             "--json", json_path},
            dir.path() / "run.out", dir.path() / "run.err");
  auto serving = p.wait_for_line(std::regex("^serving controllers on 127\\.0\\.0\\.1:[0-9]+"), 10s);
  INFO(p.all());
  REQUIRE(serving);
  const int port = std::stoi(serving->substr(serving->rfind(':') + 1));
  const std::vector<std::string> robots{"r1", "r2", "r3"};

  // During: the first scrape that sees work started, before the run ends.
  scrape during;
  bool seen = wait_until(
      [&] {
        during = get_metrics(port);
        return during.doc.sum("teamtree_behaviors_started_total") >= 1;
      },
      10s);
  REQUIRE(seen);
  check_during(during, robots);
  CHECK(during.doc.value("teamtree_run_ended") == 0);
  const double t0 = during.doc.value("teamtree_world_time_seconds").value_or(-1);
  scrape later;
  REQUIRE(wait_until(
      [&] {
        later = get_metrics(port);
        return later.doc.value("teamtree_world_time_seconds").value_or(-1) > t0;
      },
      5s));
  check_during(later, robots);

  // After: the run has ended and said so; the endpoint is still there.
  REQUIRE(p.wait_for_line(ended_line, 30s));
  auto after = get_metrics(port);
  check_against_report(after, read_json(json_path), robots);
  auto again = get_metrics(port);
  CHECK(again.http.body == after.http.body);  // nothing moves once the run is over

  p.signal(SIGTERM);  // ends the lingering, not the run: the run's exit code
  CHECK(p.wait(10s) == std::optional<int>(0));
}

TEST_CASE("metrics/across processes: each robot's endpoint counts its own robot, as its report does",
          "[net][metrics][processes]") {
  net_team t(5);  // world, r1, r2, and the two endpoints
  const int serve1 = t.port(2), serve2 = t.port(3);
  const std::string team = t.write_tea_team("team.yaml", "metrics_team", 2, 2);
  t.world(team, {"--insecure"});
  const std::vector<std::string> linger{"--insecure", "--linger", "60", "--serve"};
  auto with_serve = [&](int port) {
    auto a = linger;
    a.push_back("127.0.0.1:" + std::to_string(port));
    return a;
  };
  auto& p1 = t.robot(team, "r1", with_serve(serve1));
  auto& p2 = t.robot(team, "r2", with_serve(serve2));
  for (auto [p, port] : {std::pair<process*, int>{&p1, serve1}, {&p2, serve2}}) {
    INFO(t.outputs({"r1", "r2"}));
    REQUIRE(
        p->wait_for_line(std::regex("serving controllers on 127\\.0\\.0\\.1:" + std::to_string(port)), 15s));
  }
  // During: r1 has linked r2 and started work.
  scrape during;
  bool seen = wait_until(
      [&] {
        during = get_metrics(serve1);
        return during.doc.value("teamtree_peers_linked_total", {{"robot", "r1"}}).value_or(0) >= 1 &&
               during.doc.sum("teamtree_behaviors_started_total") >= 1;
      },
      20s);
  {
    INFO(during.http.body << t.outputs({"r1", "r2"}));
    REQUIRE(seen);
  }
  check_during(during, {"r1"});

  for (auto [id, port] : {std::pair<std::string, int>{"r1", serve1}, {"r2", serve2}}) {
    INFO(id << "\n" << t.outputs({"world", "r1", "r2"}));
    auto& p = id == "r1" ? p1 : p2;
    REQUIRE(p.wait_for_line(ended_line, 40s));
    auto after = get_metrics(port);
    const json report = t.report(id);
    CHECK(report.value("outcome", "") == "done");
    check_against_report(after, report, {id});
    // Only its own robot: the teammate's work is in the teammate's process.
    CHECK(after.doc.of("teamtree_behaviors_completed_total").size() == 1);
    CHECK(after.doc.value("teamtree_peers_linked_total", {{"robot", id}}).value_or(0) >= 1);
  }
  t.finish();
}
