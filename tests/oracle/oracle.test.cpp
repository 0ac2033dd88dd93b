// The oracle against the runtime on random scenarios (virtual clock: outcome, makespan and the
// completed behaviors must agree; real clock: the runtime finishes what the oracle finishes) and
// on the regression cases in tests/oracle/cases/.
//
// TEAMTREE_ORACLE_SEEDS (default 2000), TEAMTREE_ORACLE_DENSE_SEEDS (1000), TEAMTREE_ORACLE_FIRST
// (1), TEAMTREE_ORACLE_REAL_SEEDS (500), TEAMTREE_ORACLE_SPEED (500) run more or fewer locally;
// TEAMTREE_ORACLE_REAL_DENSE=1 makes the real-clock scenarios dense.

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <iostream>
#include <map>
#include <regex>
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

/// A failing seed is kept as a regression case: tests/oracle/cases/new/NAME (to be triaged: moved
/// to cases/ once settled, or to cases/open/ when the runtime is wrong), or, when the source tree
/// is not writable, in failures_dir(). Returns where it went.
std::string keep(const std::string& name, const std::string& yaml, const std::string& why) {
  std::string text = "# " + why + "\n" + yaml;
  for (auto& ch : text)
    if (ch == '\r') ch = ' ';
  auto dir = teamtree::testing::source_dir() / "tests" / "oracle" / "cases" / "new";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!ec) {
    try {
      teamtree::testing::write_text(dir / name, text);
      return (dir / name).string();
    } catch (const std::exception&) {
    }
  }
  teamtree::testing::write_text(failures_dir() / name, text);
  return (failures_dir() / name).string();
}

/// One line for a comment: newlines out.
std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

// Strict: every seed must agree on outcome and makespan, the completed behaviors per robot, and
// the runtime must report no duplicate. No disagreement is set apart. Seed k is generator seed
// k + offset.
void virtual_seeds(const char* label, long first, long count, std::uint64_t offset,
                   const to::generator_options& g) {
  temp_dir dir;
  auto t0 = std::chrono::steady_clock::now();
  long agree = 0, behaviors_differ = 0, shown = 0;
  std::map<std::string, long> outcomes;
  std::vector<long> bad;
  std::vector<std::string> kept;
  std::vector<long> rounds_differ;  // agreeing otherwise (reported, not a failure)
  for (long seed = first; seed < first + count; ++seed) {
    const std::uint64_t gseed = static_cast<std::uint64_t>(seed) + offset;
    const std::string yaml = to::random_scenario(gseed, g);
    tt::scenario_spec s;
    try {
      s = load_yaml(dir, yaml);
    } catch (const std::exception& e) {
      FAIL_CHECK(label << " seed " << seed << ": the loader refused a generated scenario: " << e.what()
                       << "\n"
                       << yaml);
      continue;
    }
    auto c = compare(s);
    if (c.o.duplicates != 0) {
      c.agree = false;
      c.what += "oracle duplicates " + std::to_string(c.o.duplicates) + "; ";
    }
    ++outcomes[c.rt.outcome];
    if (c.agree && c.behaviors_agree && !c.rounds_agree) rounds_differ.push_back(seed);
    if (c.agree && c.behaviors_agree) {
      ++agree;
      continue;
    }
    if (c.agree) ++behaviors_differ;
    bad.push_back(seed);
    kept.push_back(keep(std::string(label) + "_seed_" + std::to_string(seed) + ".yaml", yaml,
                        std::string("oracle_test ") + label + " seed " + std::to_string(seed) +
                            " (generator seed " + std::to_string(gseed) + "): " + one_line(c.what)));
    if (shown++ < 3) {
      INFO(report(std::string(label) + " seed " + std::to_string(seed), yaml, c));
      CHECK(c.agree);
      CHECK(c.behaviors_agree);
    }
  }
  std::ostringstream summary;
  summary << label << " (virtual clock): " << agree << " of " << count << " seeds (from " << first
          << ") agree (" << behaviors_differ << " differ only in completed behaviors); runtime outcomes:";
  for (auto& [k, v] : outcomes) summary << " " << k << " " << v;
  summary << "; " << seconds_since(t0) << " s; disagreeing seeds:";
  for (size_t i = 0; i < bad.size() && i < 60; ++i) summary << " " << bad[i];
  for (size_t i = 0; i < kept.size() && i < 10; ++i) summary << "\n  kept " << kept[i];
  summary << "\n  agreeing but for the number of decision rounds: " << rounds_differ.size() << " seeds:";
  for (size_t i = 0; i < rounds_differ.size() && i < 30; ++i) summary << " " << rounds_differ[i];
  std::cout << summary.str() << std::endl;
  INFO(summary.str());
  CHECK(bad.empty());
}

}  // namespace

TEST_CASE("oracle/random_scenarios_agree_with_the_runtime_under_the_virtual_clock", "[oracle][virtual]") {
  virtual_seeds("virtual", env_long("TEAMTREE_ORACLE_FIRST", 1), env_long("TEAMTREE_ORACLE_SEEDS", 2000), 0,
                {});
}

// More robots, joint behaviors, failures, ORs and special goals (generator_options::dense).
TEST_CASE("oracle/dense_random_scenarios_agree_with_the_runtime_under_the_virtual_clock",
          "[oracle][virtual][dense]") {
  to::generator_options g;
  g.dense = true;
  virtual_seeds("dense", env_long("TEAMTREE_ORACLE_FIRST", 1), env_long("TEAMTREE_ORACLE_DENSE_SEEDS", 1000),
                2000000, g);
}

// Real clock: who is first depends on timing, so only what must hold whatever the timing is
// checked: the runtime finishes every scenario the oracle finishes, with no duplicate. (The
// generator's real-clock-safe scenarios make the outcome independent of who was first.) A run the
// runtime finishes and the oracle does not is counted, not failed.
TEST_CASE("oracle/the_runtime_finishes_under_the_real_clock_what_the_oracle_finishes", "[oracle][real]") {
  const long first = env_long("TEAMTREE_ORACLE_FIRST", 1);
  const long count = env_long("TEAMTREE_ORACLE_REAL_SEEDS", 500);
  const double speed = static_cast<double>(env_long("TEAMTREE_ORACLE_SPEED", 500));
  temp_dir dir;
  auto t0 = std::chrono::steady_clock::now();
  to::generator_options g;
  g.real_clock_safe = true;
  g.max_nodes = 30;
  g.dense = env_long("TEAMTREE_ORACLE_REAL_DENSE", 0) != 0;  // more contested claims
  // Unrestricted scenarios (failures, several joints, special goals): whether the runtime
  // finishes may depend on timing, so only the duplicates are checked.
  const bool unsafe = env_long("TEAMTREE_ORACLE_REAL_UNSAFE", 0) != 0;
  if (unsafe) g.real_clock_safe = false;
  to::runtime_options ro;
  ro.real_clock = true;
  ro.speed = speed;
  ro.stall_timeout_s = 0.5;
  long ok = 0, shown = 0;
  std::vector<long> bad, runtime_only;
  std::vector<std::string> kept;
  for (long seed = first; seed < first + count; ++seed) {
    const std::string yaml = to::random_scenario(static_cast<std::uint64_t>(seed) + 1000000, g);
    auto s = load_yaml(dir, yaml);
    auto o = to::run(s);
    auto rt = to::run_runtime(s, ro);
    std::string why;
    if (rt.duplicates != 0) why += "runtime duplicates " + std::to_string(rt.duplicates) + "; ";
    if (o.gave_up) why += o.reason + "; ";
    if (!unsafe && o.result == to::outcome::done && rt.outcome != "done")
      why += "oracle done, runtime " + rt.outcome + " (" + rt.reason + "); ";
    if (why.empty()) {
      ++ok;
      if (o.result != to::outcome::done && rt.outcome == "done") runtime_only.push_back(seed);
      continue;
    }
    bad.push_back(seed);
    kept.push_back(keep(
        "real_seed_" + std::to_string(seed) + ".yaml",
        std::regex_replace(yaml, std::regex("clock: \\{kind: virtual\\}"),
                           "clock: {kind: real, speed: " + std::to_string(static_cast<long>(speed)) + "}"),
        "oracle_test real seed " + std::to_string(seed) + " (generator seed " +
            std::to_string(seed + 1000000) + "): " + one_line(why)));
    if (shown++ < 3) {
      INFO("real seed " << seed << ": " << why << "\n--- scenario\n"
                        << yaml << "--- runtime " << rt.outcome << " (" << rt.reason << ") makespan "
                        << rt.makespan << "\n"
                        << rt.trace << "--- " << to::format_trace(o, s));
      CHECK(why.empty());
    }
  }
  std::ostringstream summary;
  summary << "real clock (speed " << speed << "): " << ok << " of " << count << " seeds (from " << first
          << ") consistent; " << seconds_since(t0) << " s; inconsistent seeds:";
  for (size_t i = 0; i < bad.size() && i < 60; ++i) summary << " " << bad[i];
  for (size_t i = 0; i < kept.size() && i < 10; ++i) summary << "\n  kept " << kept[i];
  summary << "\n  finished by the runtime and not by the oracle (timing): " << runtime_only.size()
          << " seeds:";
  for (size_t i = 0; i < runtime_only.size() && i < 30; ++i) summary << " " << runtime_only[i];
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

// Disagreements where the runtime is wrong (docs/semantics.md says so), reported and not yet
// fixed: they run with the suite and are reported, but [!mayfail] keeps them from failing it.
// `oracle_test "[open]"` runs only these.
TEST_CASE("oracle/open_cases_agree", "[oracle][open][!mayfail]") {
  replay_cases(teamtree::testing::source_dir() / "tests" / "oracle" / "cases" / "open");
  SUCCEED("open cases replayed (none is an error)");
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

// The random scenario of one seed, as YAML: TEAMTREE_ORACLE_PRINT=seed oracle_test "[print]"
// (TEAMTREE_ORACLE_PRINT_REAL=1: the real-clock-safe one of that real seed).
TEST_CASE("oracle/print_scenario", "[.][print]") {
  const long seed = env_long("TEAMTREE_ORACLE_PRINT", 1);
  to::generator_options g;
  std::uint64_t s = static_cast<std::uint64_t>(seed);
  if (env_long("TEAMTREE_ORACLE_PRINT_REAL", 0)) {
    g.real_clock_safe = true;
    g.max_nodes = 30;
    s += 1000000;
  }
  std::cout << to::random_scenario(s, g);
  SUCCEED();
}
