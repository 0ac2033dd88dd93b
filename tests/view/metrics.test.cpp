// view::prometheus_text, the formatter behind GET /metrics: the exposition format 0.0.4 as a
// scraper reads it (tests/net/metrics_parse.hpp checks every rule of the format), the escapes,
// the histogram's cumulative buckets, the numbers' spelling.

#include "teamtree/view/metrics.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "../net/metrics_parse.hpp"

namespace tv = teamtree::view;
using teamtree::testing::parse_prometheus;

namespace {

tv::metrics_sample two_robots() {
  tv::metrics_sample s;
  s.task = "tea";
  tv::robot_metrics r1;
  r1.robot = "r1";
  r1.started = 5;
  r1.completed = 3;
  r1.failed = 1;
  r1.aborted = 1;
  r1.peers_linked = 2;
  tv::robot_metrics r2;
  r2.robot = "r2";
  r2.started = 2;
  r2.completed = 2;
  r2.peers_lost = 1;
  r2.peers_left = 1;
  s.robots = {r1, r2};
  s.conflicts = 4;
  s.duplicates = 0;
  s.messages_local = 258;
  s.messages_remote = 24;
  for (double x : {5e-6, 1e-5, 3e-5, 0.002, 2.0}) s.decision_latency.observe(x);
  s.world_time = 12.5;
  s.ended = false;
  return s;
}

bool has_line(const std::string& text, const std::string& line) {
  return ("\n" + text).find("\n" + line + "\n") != std::string::npos;
}

}  // namespace

TEST_CASE("metrics/text: every series of a sample, in the exposition format", "[view][metrics]") {
  const std::string text = tv::prometheus_text(two_robots());
  auto doc = parse_prometheus(text);
  INFO(text);
  INFO(doc.error_text());
  CHECK(doc.errors.empty());
  for (const char* family :
       {"teamtree_behaviors_started_total", "teamtree_behaviors_completed_total",
        "teamtree_behaviors_failed_total", "teamtree_behaviors_aborted_total", "teamtree_peers_linked_total",
        "teamtree_peers_lost_total", "teamtree_peers_left_total", "teamtree_conflicts_total",
        "teamtree_duplicate_completions_total", "teamtree_messages_total"}) {
    INFO(family);
    CHECK(doc.types[family] == "counter");
    CHECK(!doc.helps[family].empty());
  }
  CHECK(doc.types["teamtree_decision_latency_seconds"] == "histogram");
  CHECK(doc.types["teamtree_world_time_seconds"] == "gauge");
  CHECK(doc.types["teamtree_run_ended"] == "gauge");
  CHECK(doc.types["teamtree_task_info"] == "gauge");

  CHECK(has_line(text, "teamtree_task_info{task=\"tea\"} 1"));
  CHECK(has_line(text, "teamtree_behaviors_started_total{robot=\"r1\"} 5"));
  CHECK(has_line(text, "teamtree_behaviors_started_total{robot=\"r2\"} 2"));
  CHECK(doc.value("teamtree_behaviors_completed_total", {{"robot", "r1"}}) == 3);
  CHECK(doc.value("teamtree_behaviors_failed_total", {{"robot", "r1"}}) == 1);
  CHECK(doc.value("teamtree_behaviors_aborted_total", {{"robot", "r1"}}) == 1);
  CHECK(doc.value("teamtree_peers_linked_total", {{"robot", "r1"}}) == 2);
  CHECK(doc.value("teamtree_peers_lost_total", {{"robot", "r2"}}) == 1);
  CHECK(doc.value("teamtree_peers_left_total", {{"robot", "r2"}}) == 1);
  CHECK(has_line(text, "teamtree_conflicts_total 4"));
  CHECK(has_line(text, "teamtree_duplicate_completions_total 0"));
  CHECK(has_line(text, "teamtree_messages_total{scope=\"local\"} 258"));
  CHECK(has_line(text, "teamtree_messages_total{scope=\"between_robots\"} 24"));
  CHECK(has_line(text, "teamtree_world_time_seconds 12.5"));
  CHECK(has_line(text, "teamtree_run_ended 0"));
  // HELP then TYPE, at the head of each family.
  CHECK(text.find("# HELP teamtree_conflicts_total ") < text.find("# TYPE teamtree_conflicts_total counter"));
  CHECK(text.find("# TYPE teamtree_conflicts_total counter") < text.find("\nteamtree_conflicts_total 4"));
}

TEST_CASE("metrics/text: the latency histogram's buckets are cumulative, 10 us to 1 s, then +Inf",
          "[view][metrics]") {
  const std::string text = tv::prometheus_text(two_robots());
  auto doc = parse_prometheus(text);
  INFO(text);
  REQUIRE(doc.errors.empty());
  auto buckets = doc.of("teamtree_decision_latency_seconds_bucket");
  REQUIRE(buckets.size() == 17);  // 16 bounds and +Inf
  CHECK(buckets.front()->labels.at("le") == "1e-05");
  CHECK(buckets[15]->labels.at("le") == "1");
  CHECK(buckets.back()->labels.at("le") == "+Inf");
  // 5 us and 10 us (le is ≤) in the first, 30 us by 5e-05, 2 ms by 0.0025, 2 s only in +Inf.
  CHECK(has_line(text, "teamtree_decision_latency_seconds_bucket{le=\"1e-05\"} 2"));
  CHECK(has_line(text, "teamtree_decision_latency_seconds_bucket{le=\"2.5e-05\"} 2"));
  CHECK(has_line(text, "teamtree_decision_latency_seconds_bucket{le=\"5e-05\"} 3"));
  CHECK(has_line(text, "teamtree_decision_latency_seconds_bucket{le=\"0.001\"} 3"));
  CHECK(has_line(text, "teamtree_decision_latency_seconds_bucket{le=\"0.0025\"} 4"));
  CHECK(has_line(text, "teamtree_decision_latency_seconds_bucket{le=\"1\"} 4"));
  CHECK(has_line(text, "teamtree_decision_latency_seconds_bucket{le=\"+Inf\"} 5"));
  CHECK(has_line(text, "teamtree_decision_latency_seconds_count 5"));
  CHECK(doc.value("teamtree_decision_latency_seconds_sum").value() == Approx(2.002045));
}

TEST_CASE("metrics/text: label values are escaped, and read back as they were", "[view][metrics]") {
  tv::metrics_sample s;
  s.task = "say \"hi\"\\now\nthen";
  tv::robot_metrics r;
  r.robot = "r\"1\\";
  r.started = 1;
  s.robots = {r};
  const std::string text = tv::prometheus_text(s);
  INFO(text);
  CHECK(has_line(text, "teamtree_task_info{task=\"say \\\"hi\\\"\\\\now\\nthen\"} 1"));
  CHECK(has_line(text, "teamtree_behaviors_started_total{robot=\"r\\\"1\\\\\"} 1"));
  auto doc = parse_prometheus(text);
  INFO(doc.error_text());
  CHECK(doc.errors.empty());
  CHECK(doc.value("teamtree_task_info", {{"task", s.task}}) == 1);
  CHECK(doc.value("teamtree_behaviors_started_total", {{"robot", r.robot}}) == 1);
  CHECK(tv::escape_label_value("plain") == "plain");
}

TEST_CASE("metrics/text: a process with no robot sample and an empty histogram is still well formed",
          "[view][metrics]") {
  tv::metrics_sample s;
  s.task = "t";
  s.ended = true;
  const std::string text = tv::prometheus_text(s);
  auto doc = parse_prometheus(text);
  INFO(text << doc.error_text());
  CHECK(doc.errors.empty());
  CHECK(doc.of("teamtree_behaviors_started_total").empty());
  CHECK(doc.value("teamtree_decision_latency_seconds_count") == 0);
  CHECK(doc.value("teamtree_decision_latency_seconds_bucket", {{"le", "+Inf"}}) == 0);
  CHECK(doc.value("teamtree_run_ended") == 1);
}

TEST_CASE("metrics/values: integers as such, others in their shortest exact form", "[view][metrics]") {
  CHECK(tv::format_value(0) == "0");
  CHECK(tv::format_value(258) == "258");
  CHECK(tv::format_value(12.5) == "12.5");
  CHECK(tv::format_value(0.1) == "0.1");
  CHECK(tv::format_value(1e-5) == "1e-05");
  CHECK(tv::format_value(2.5e-4) == "0.00025");
  CHECK(tv::format_value(HUGE_VAL) == "+Inf");
  CHECK(tv::format_value(-HUGE_VAL) == "-Inf");
  CHECK(tv::format_value(std::nan("")) == "NaN");
  const double third = 1.0 / 3;
  CHECK(std::stod(tv::format_value(third)) == third);
  CHECK(tv::latency_buckets_s().front() == 1e-5);
  CHECK(tv::latency_buckets_s().back() == 1);
}

TEST_CASE("metrics/histogram: a value on a bound is in that bucket (le), above the last in +Inf",
          "[view][metrics]") {
  tv::histogram h({0.1, 1});
  h.observe(0.1);
  h.observe(0.5);
  h.observe(7);
  CHECK(h.counts == std::vector<std::uint64_t>{1, 1, 1});
  CHECK(h.count() == 3);
  CHECK(h.sum == Approx(7.6));
}

TEST_CASE("metrics/reader: the tests' reader refuses what breaks the format", "[view][metrics]") {
  // Without this, a reader that took anything would pass every test above.
  CHECK(!parse_prometheus("x_total 1\n").errors.empty());                                   // no TYPE
  CHECK(!parse_prometheus("# HELP x h\n# TYPE x counter\nx 1\n").errors.empty());           // not *_total
  CHECK(!parse_prometheus("# HELP x h\n# TYPE x gauge\nx{a=\"\\q\"} 1\n").errors.empty());  // bad escape
  CHECK(!parse_prometheus("# HELP x h\n# TYPE x gauge\nx 1").errors.empty());               // no final LF
  CHECK(!parse_prometheus("# HELP h h\n# TYPE h histogram\nh_bucket{le=\"1\"} 2\nh_bucket{le=\"+Inf\"} 1\n"
                          "h_sum 1\nh_count 1\n")
             .errors.empty());  // not cumulative
  CHECK(parse_prometheus("# HELP x h\n# TYPE x gauge\nx{a=\"\\\"\"} 1\n").errors.empty());
}
