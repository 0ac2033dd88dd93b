// The virtual clock makes a run a function of the scenario and the seed alone (docs/semantics.md §7):
// the same trace, line by line, and the same report (wall-clock figures aside) for 1 and 2
// scheduler threads and across repeated runs.

#include <catch2/catch.hpp>
#include <random>

#include "run_support.hpp"

using namespace teamtree::testing::run;
using teamtree::testing::temp_dir;

namespace {

/// A larger single-robot task: a THEN of AND/OR groups over 60+ behaviors with random
/// durations and failure rates, one behavior waiting for a world event, and a WHILE whose
/// maintained condition the world takes away at times.
std::string generated_scenario(std::uint32_t seed, int min_behaviors = 64) {
  std::mt19937 rng(seed);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int next = 0;
  std::ostringstream specs;
  auto leaf = [&]() {
    std::string name = "b" + std::to_string(next++);
    specs << "    " << name << ": {duration: " << pick(1, 10) * 0.5;
    if (pick(0, 9) < 4) specs << ", failure_rate: " << pick(1, 4) * 0.1 << ", max_retries: " << pick(3, 6);
    specs << "}\n";
    return name;
  };
  std::vector<std::string> parts;
  int group = 0;
  while (next < min_behaviors) {
    const char* op = group++ % 2 == 0 ? " AND " : " OR ";
    std::string g = "(";
    int subs = pick(2, 4);
    for (int s = 0; s < subs; ++s) {
      if (s) g += op;
      int len = pick(1, 3);
      if (len == 1) {
        g += leaf();
      } else {
        g += "(";
        for (int k = 0; k < len; ++k) g += (k ? " THEN " : "") + leaf();
        g += ")";
      }
    }
    parts.push_back(g + ")");
  }
  // A behavior that waits for a world event, and a WHILE in the middle of the chain.
  parts.insert(parts.begin() + 2, "(door AND (w WHILE m))");
  specs << "    door: {duration: 1.5, preconditions: [door_open]}\n"
        << "    w: {duration: 6, resources: [hand]}\n"
        << "    m: {kind: maintain, condition: m_ok, duration: 0.5, resources: [base]}\n";
  std::string tree;
  for (size_t i = 0; i < parts.size(); ++i) tree += (i ? " THEN " : "") + parts[i];
  std::ostringstream y;
  y << "scenario: generated_" << seed << "\n"
    << "task:\n  task: generated\n  tree: \"" << tree << "\"\n  behaviors:\n"
    << specs.str() << "robots: [{id: r1}]\n"
    << "world: {predicates: {door_open: false, m_ok: false}}\n"
    << "events:\n"
    << "  - {at: 12, set: {door_open: true}}\n";
  for (int k = 0; k < 12; ++k) y << "  - {at: " << 10 + 1.75 * k << ", set: {m_ok: false}}\n";
  y << "seed: 7\n";
  return y.str();
}

struct one_run {
  std::string trace;
  nlohmann::json report;
  std::uint64_t messages = 0;
};

one_run observe(const tt::scenario_spec& s, int threads) {
  auto r = run(s, with_threads(threads));
  return {r.jsonl(), comparable_json(r.report, false), r.report.messages_local};
}

/// Runs `s` `repeats` times with 1 thread and as often with 2, and compares every run with
/// the first: trace line by line, report without the wall-clock figures, message counts.
void check_reproducible(const tt::scenario_spec& s, int repeats) {
  auto base = observe(s, 1);
  INFO("first run's trace:\n" << base.trace);
  REQUIRE_FALSE(base.trace.empty());
  int differing_messages = 0;
  for (int threads : {1, 2}) {
    for (int i = 0; i < repeats; ++i) {
      auto again = observe(s, threads);
      INFO("threads " << threads << ", repeat " << i);
      REQUIRE(again.trace == base.trace);
      REQUIRE(again.report.dump(2) == base.report.dump(2));
      if (again.messages != base.messages) ++differing_messages;
    }
  }
  // §5a: the report is the same, wall-clock figures aside; the message count is no
  // wall-clock figure.
  CHECK(differing_messages == 0);
}

}  // namespace

SCENARIO("the virtual clock gives the same trace and report for tea-and-sandwich whatever the threads",
         "[run][determinism]") {
  GIVEN("configs/tea_and_sandwich_1robot.yaml") {
    auto s = load_file(config("tea_and_sandwich_1robot.yaml"));
    THEN("runs with 1 and 2 threads, repeated, agree line by line") {
      check_reproducible(s, 10);
    }
  }
}

SCENARIO("the virtual clock gives the same trace and report for the paper's Figure 1 whatever the threads",
         "[run][determinism][while]") {
  GIVEN("configs/paper_figure1.yaml, whose last step is a WHILE") {
    auto s = load_file(config("paper_figure1.yaml"));
    THEN("runs with 1 and 2 threads, repeated, agree line by line") {
      check_reproducible(s, 20);
    }
  }
}

SCENARIO("the virtual clock gives the same trace and report for a generated 60+ behavior task",
         "[run][determinism]") {
  temp_dir dir;
  GIVEN("a generated task with random durations, failure rates, a world event and a WHILE") {
    auto s = scenario_from(dir, generated_scenario(42));
    auto tree = tt::task_tree::build(s.task);
    size_t leaves = 0;
    for (const auto& n : tree.nodes()) leaves += n.is_leaf() ? 1 : 0;
    REQUIRE(leaves >= 60);
    WHEN("it runs once") {
      auto r = run(s);
      INFO(r.dump());
      THEN("it is done, some behaviors failed and were retried, the door waited for the world event") {
        CHECK(r.report.result == ts::outcome::done);
        size_t fails = 0;
        for (const auto& e : r.report.trace) fails += e.event == "fail" ? 1 : 0;
        CHECK(fails > 0);
        REQUIRE(r.first("door", "start").has_value());
        CHECK(*r.first("door", "start") >= 12.0);
        CHECK(r.report.duplicates == 0);
      }
    }
    THEN("runs with 1 and 2 threads, repeated, agree line by line") {
      check_reproducible(s, 5);
    }
  }
}

SCENARIO("a different seed gives a different run of the generated task (the seed is what matters)",
         "[run][determinism]") {
  temp_dir dir;
  auto s = scenario_from(dir, generated_scenario(42));
  ts::run_options a, b;
  a.seed = 7;
  b.seed = 8;
  auto ra = run(s, a), rb = run(s, b), ra2 = run(s, a);
  CHECK(ra.jsonl() != rb.jsonl());
  CHECK(ra.jsonl() == ra2.jsonl());
}

SCENARIO("every virtual-clock run of a task ending in a WHILE records the release of its condition",
         "[run][determinism][while]") {
  // §5a: "two runs give the same trace and the same report". The run must end at a quiescent
  // point: the released/end events of the maintained condition follow from the root's DONE at
  // the same instant and belong to every run's trace.
  temp_dir dir;
  auto s = scenario_from(dir, R"Y(scenario: while_last
task:
  task: while_last
  tree: "x WHILE c"
  behaviors:
    x: {duration: 5, resources: [hand]}
    c: {kind: maintain, condition: held, duration: 1, resources: [base]}
robots: [{id: r1}]
)Y");
  auto base = run(s, with_threads(2));
  INFO(base.dump());
  REQUIRE(base.report.result == ts::outcome::done);
  int missing_release = 0, differing = 0, differing_messages = 0;
  for (int i = 0; i < 100; ++i) {
    auto r = run(s, with_threads(1 + i % 2));
    if (r.count("c", "released") != 1 || r.count("c", "end") != 1) ++missing_release;
    if (r.jsonl() != base.jsonl()) ++differing;
    if (r.report.messages_local != base.report.messages_local) ++differing_messages;
  }
  CHECK(missing_release == 0);
  CHECK(differing == 0);
  CHECK(differing_messages == 0);
}
