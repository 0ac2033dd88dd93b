// The oracle against the runtime on random scenarios (virtual clock: outcome, makespan and the
// completed behaviors must agree; real clock: the runtime finishes what the oracle finishes) and
// on the regression cases in tests/oracle/cases/.
//
// TEAMTREE_ORACLE_SEEDS (default 2000), TEAMTREE_ORACLE_FIRST (1), TEAMTREE_ORACLE_REAL_SEEDS
// (300), TEAMTREE_ORACLE_SPEED (500) run more or fewer locally.

#include <catch2/catch.hpp>
#include <chrono>
#include <iostream>
#include <map>
#include <sstream>

#include "compare.hpp"
#include "random_scenarios.hpp"

namespace tt = teamtree::task;
namespace to = teamtree::oracle;
using namespace teamtree::oracle::testing;
using teamtree::testing::temp_dir;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void keep(const std::string& name, const std::string& yaml) {
  teamtree::testing::write_text(failures_dir() / name, yaml);
}

}  // namespace

TEST_CASE("oracle/random_scenarios_agree_with_the_runtime_under_the_virtual_clock", "[oracle][virtual]") {
  const long first = env_long("TEAMTREE_ORACLE_FIRST", 1);
  const long count = env_long("TEAMTREE_ORACLE_SEEDS", 2000);
  temp_dir dir;
  auto t0 = std::chrono::steady_clock::now();
  long agree = 0, behaviors_differ = 0, shown = 0;
  std::map<std::string, long> outcomes;
  std::vector<long> bad;
  // Disagreements in runs that went through a situation already reported (oracle flags), by
  // flag, are set apart only with TEAMTREE_ORACLE_STRICT=0 (the default counts them as failures).
  const bool strict = env_long("TEAMTREE_ORACLE_STRICT", 1) != 0;
  std::map<std::string, std::vector<long>> known;
  std::vector<long> rounds_differ;  // agreeing otherwise
  for (long seed = first; seed < first + count; ++seed) {
    const std::string yaml = to::random_scenario(static_cast<std::uint64_t>(seed));
    tt::scenario_spec s;
    try {
      s = load_yaml(dir, yaml);
    } catch (const std::exception& e) {
      FAIL_CHECK("seed " << seed << ": the loader refused a generated scenario: " << e.what() << "\n" << yaml);
      continue;
    }
    auto c = compare(s);
    ++outcomes[c.rt.outcome];
    if (c.agree && c.behaviors_agree && !c.rounds_agree && (strict || c.o.flags.empty())) {
      rounds_differ.push_back(seed);
      keep("rounds_seed_" + std::to_string(seed) + ".yaml", yaml);
    }
    if (c.agree && c.behaviors_agree) {
      ++agree;
      continue;
    }
    if (!strict && !c.o.flags.empty()) {  // a disagreement of a kind already reported
      std::string k;
      for (auto& f : c.o.flags) k += (k.empty() ? "" : "+") + f;
      known[k].push_back(seed);
      keep("known_seed_" + std::to_string(seed) + ".yaml", yaml);
      continue;
    }
    if (c.agree) ++behaviors_differ;
    bad.push_back(seed);
    keep("virtual_seed_" + std::to_string(seed) + ".yaml", yaml);
    if (shown++ < 3) {
      INFO(report("seed " + std::to_string(seed), yaml, c));
      CHECK(c.agree);
      CHECK(c.behaviors_agree);
    }
  }
  std::ostringstream summary;
  summary << "virtual clock: " << agree << " of " << count << " seeds agree (" << behaviors_differ
          << " differ only in completed behaviors); runtime outcomes:";
  for (auto& [k, v] : outcomes) summary << " " << k << " " << v;
  summary << "; " << seconds_since(t0) << " s; disagreeing seeds:";
  for (size_t i = 0; i < bad.size() && i < 60; ++i) summary << " " << bad[i];
  summary << " (scenarios in " << failures_dir().string() << ")";
  for (auto& [k, v] : known) {
    summary << "\n  known (" << k << "): " << v.size() << " seeds:";
    for (size_t i = 0; i < v.size() && i < 30; ++i) summary << " " << v[i];
  }
  summary << "\n  agreeing but for the number of decision rounds: " << rounds_differ.size() << " seeds:";
  for (size_t i = 0; i < rounds_differ.size() && i < 30; ++i) summary << " " << rounds_differ[i];
  std::cout << summary.str() << std::endl;
  INFO(summary.str());
  CHECK(bad.empty());
}

TEST_CASE("oracle/the_runtime_finishes_under_the_real_clock_what_the_oracle_finishes", "[oracle][real]") {
  const long first = env_long("TEAMTREE_ORACLE_FIRST", 1);
  const long count = env_long("TEAMTREE_ORACLE_REAL_SEEDS", 300);
  const double speed = static_cast<double>(env_long("TEAMTREE_ORACLE_SPEED", 500));
  temp_dir dir;
  auto t0 = std::chrono::steady_clock::now();
  to::generator_options g;
  g.real_clock_safe = true;
  g.max_nodes = 30;
  to::runtime_options ro;
  ro.real_clock = true;
  ro.speed = speed;
  ro.stall_timeout_s = 0.5;
  long ok = 0, shown = 0;
  std::vector<long> bad;
  const bool strict = env_long("TEAMTREE_ORACLE_STRICT", 1) != 0;
  std::map<std::string, std::vector<long>> known;
  for (long seed = first; seed < first + count; ++seed) {
    const std::string yaml = to::random_scenario(static_cast<std::uint64_t>(seed) + 1000000, g);
    auto s = load_yaml(dir, yaml);
    auto o = to::run(s);
    auto rt = to::run_runtime(s, ro);
    std::string why;
    if (rt.duplicates != 0) why += "runtime duplicates " + std::to_string(rt.duplicates) + "; ";
    if (o.result == to::outcome::done && rt.outcome != "done") why += "oracle done, runtime " + rt.outcome + "; ";
    if (o.result != to::outcome::done && rt.outcome == "done")
      why += "oracle " + std::string(to::to_string(o.result)) + ", runtime done; ";
    if (why.empty()) {
      ++ok;
      continue;
    }
    auto flags = o.flags;
    if (!strict && !flags.empty()) {  // a situation already reported
      std::string k;
      for (auto& f : flags) k += (k.empty() ? "" : "+") + f;
      known[k].push_back(seed);
      keep("known_real_seed_" + std::to_string(seed) + ".yaml", yaml);
      continue;
    }
    bad.push_back(seed);
    keep("real_seed_" + std::to_string(seed) + ".yaml", yaml);
    if (shown++ < 3) {
      INFO("real seed " << seed << ": " << why << "\n--- scenario\n"
                        << yaml << "--- runtime " << rt.outcome << " (" << rt.reason << ") makespan " << rt.makespan
                        << "\n"
                        << rt.trace << "--- " << to::format_trace(o, s));
      CHECK(why.empty());
    }
  }
  std::ostringstream summary;
  summary << "real clock (speed " << speed << "): " << ok << " of " << count << " seeds consistent; "
          << seconds_since(t0) << " s; inconsistent seeds:";
  for (size_t i = 0; i < bad.size() && i < 60; ++i) summary << " " << bad[i];
  for (auto& [k, v] : known) {
    summary << "\n  known (" << k << "): " << v.size() << " seeds:";
    for (size_t i = 0; i < v.size() && i < 30; ++i) summary << " " << v[i];
  }
  std::cout << summary.str() << std::endl;
  INFO(summary.str());
  CHECK(bad.empty());
}

namespace {

void replay_cases(const fs::path& folder) {
  if (!fs::exists(folder)) return;
  std::vector<fs::path> files;
  for (auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (auto& f : files) {
    const std::string yaml = teamtree::testing::read_text(f);
    auto s = tt::load_scenario_file(f.string());
    if (s.clock.kind == tt::clock_kind::real_clock) {
      // A real-clock case: the runtime, run several times, must finish when the oracle does
      // (and only then), with no duplicate.
      auto o = to::run(s);
      to::runtime_options ro;
      ro.real_clock = true;
      ro.speed = s.clock.speed;
      ro.stall_timeout_s = 0.5;
      for (int i = 0; i < 10; ++i) {
        auto rt = to::run_runtime(s, ro);
        INFO(f.filename().string() << " run " << i << ": runtime " << rt.outcome << " (" << rt.reason
                                   << ") makespan " << rt.makespan << "\n"
                                   << rt.trace << "--- " << to::format_trace(o, s));
        CHECK(rt.duplicates == 0);
        CHECK((rt.outcome == "done") == (o.result == to::outcome::done));
      }
      continue;
    }
    auto c = compare(s);
    INFO(report(f.filename().string(), yaml, c));
    CHECK(c.agree);
    CHECK(c.behaviors_agree);
    CHECK(c.rounds_agree);
  }
}

}  // namespace

TEST_CASE("oracle/regression_cases_agree", "[oracle][cases]") {
  replay_cases(teamtree::testing::source_dir() / "tests" / "oracle" / "cases");
}

// Cases of disagreements reported and not yet settled: run with `oracle_test "[open]"`.
TEST_CASE("oracle/open_cases_agree", "[.][open]") {
  replay_cases(teamtree::testing::source_dir() / "tests" / "oracle" / "cases" / "open");
}

// One scenario file through both, with both traces: TEAMTREE_ORACLE_FILE=path oracle_test "[file]".
TEST_CASE("oracle/one_file", "[.][file]") {
  const char* path = std::getenv("TEAMTREE_ORACLE_FILE");
  REQUIRE(path);
  auto s = tt::load_scenario_file(path);
  to::runtime_options ro;
  if (long speed = env_long("TEAMTREE_ORACLE_REAL", 0)) {  // the runtime under the real clock
    ro.real_clock = true;
    ro.speed = static_cast<double>(speed);
    ro.stall_timeout_s = 0.5;
  }
  auto c = compare(s, ro);
  std::cout << report(path, teamtree::testing::read_text(path), c) << std::endl;
  CHECK(c.agree);
  CHECK(c.behaviors_agree);
}
