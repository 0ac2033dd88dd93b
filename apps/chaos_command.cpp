// `teamtree chaos TEAM.yaml --trials N`: fault trials. Each trial launches the team as `launch`
// does (the world and every robot as child processes, TLS) and, at a random moment after the
// team has started working, does one fault to a random robot: SIGKILL; SIGSTOP for 1–5 s, then
// SIGCONT; or a restart (SIGKILL, then the same robot started again with the same id a moment
// later). Every draw comes from one seeded generator (printed), so a run's faults can be
// repeated; the runtime's timing cannot. Per trial one line: the fault, the outcome, the
// behaviors completed once, twice and never, the DONE lost and the processes left behind
// (team_report.hpp defines them). Exit 0 when every trial is done with none of those.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sstream>

#include "commands.hpp"
#include "live_output.hpp"
#include "task_input.hpp"
#include "team_processes.hpp"
#include "team_report.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/task/bounds.hpp"

namespace teamtree::cli {

namespace {

using clock_type = std::chrono::steady_clock;

struct chaos_options : launch_options {
  int trials = 10;
  std::string kind = "mixed";
  std::uint64_t seed = 0;  // 0: from the clock (printed)
  std::string out;         // where trials' files go ("": a temporary directory)
  bool keep_all = false;   // keep every trial's files, not only the failed ones'
  double from = 0;         // the fault comes this many wall seconds after the first start, or later
  double until = -1;       // ... and before this (< 0: the team's lower bound in wall seconds)
  double stop_min = 1, stop_max = 5;
  double restart_min = 0.1, restart_max = 1.0;
};

// One trial's fault, drawn before the trial starts.
struct fault {
  std::string kind;  // kill, stop, restart
  size_t robot = 0;  // rank
  double after = 0;  // wall seconds after the team's first start
  double hold = 0;   // stop: seconds stopped; restart: seconds dead before the restart
};

struct trial_result {
  nlohmann::json record;
  bool ok = false;
};

double elapsed(clock_type::time_point since, clock_type::time_point now = clock_type::now()) {
  return std::chrono::duration<double>(now - since).count();
}

clock_type::time_point later(clock_type::time_point t, double s) {
  return t + std::chrono::duration_cast<clock_type::duration>(std::chrono::duration<double>(s));
}

std::string fixed(double v, int digits = 2) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

int exit_code_of(const child& c) {
  if (!c.exited) return -1;
  return WIFEXITED(c.status) ? WEXITSTATUS(c.status) : 128 + WTERMSIG(c.status);
}

trial_result run_trial(const chaos_options& o, const task::scenario_spec& team,
                       const std::vector<task::robot_spec>& robots, const task::task_tree& tree,
                       const std::filesystem::path& dir, team_setup setup, const fault& f, int number) {
  setup.dir = dir;
  setup.trace = true;  // each process's trace, for a failed trial's merged trace
  std::filesystem::create_directories(dir);
  std::ofstream log(dir / "output.log");
  const double speed = team.clock.speed;
  const std::string victim = robots[f.robot].id;

  // Watching the lines: the first start (the team at work) anchors the fault and world time.
  static const std::regex start_re(R"(^\[\s*([0-9.]+)\] \S+ start )");
  std::optional<clock_type::time_point> work_wall;
  double work_world = 0;
  // When the victim's first process printed each "end" (read here within milliseconds): a
  // completion printed just before a SIGKILL may not have left the process.
  static const std::regex end_re(R"(^\[\s*[0-9.]+\] (\S+) end .* \(([0-9.]+)\)$)");
  std::map<std::string, clock_type::time_point> victim_ends;
  line_sink sink = [&](const child& c, const std::string& line) {
    log << "[" << c.name << "] " << line << "\n";
    std::smatch m;
    if (c.name == victim && std::regex_match(line, m, end_re) && m[1] == victim)
      victim_ends[m[2]] = clock_type::now();
    if (!work_wall && !c.robot.empty() && std::regex_search(line, m, start_re)) {
      work_wall = clock_type::now();
      work_world = std::stod(m[1]);
    }
  };

  auto start_wall = clock_type::now();
  std::deque<child> cs;
  nlohmann::json fr{{"kind", f.kind}, {"robot", victim}, {"planned_after_s", f.after}};
  if (f.kind == "stop") fr["for_s"] = f.hold;
  if (f.kind == "restart") fr["restart_after_s"] = f.hold;
  std::string fault_note;  // what happened to the fault, if it did not go as planned
  bool applied = false, resumed = false, restarted = false;
  clock_type::time_point applied_at{};
  try {
    cs.push_back(start_world(setup));
    for (const auto& r : robots) cs.push_back(start_robot(setup, r.id, r.id));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    stop_all(cs, sink);
    return {{{"trial", number}, {"error", e.what()}}, false};
  }
  const size_t victim_slot = f.robot + 1;
  auto others_done = [&] {
    for (size_t i = 1; i < cs.size(); ++i)
      if (i != victim_slot && !cs[i].exited) return false;
    return true;
  };
  auto tick = [&] {
    auto now = clock_type::now();
    if (!applied && fault_note.empty() && work_wall && elapsed(*work_wall, now) >= f.after) {
      child& v = cs[victim_slot];
      if (v.exited) {
        fault_note = "missed: " + victim + " had already ended";
        return;
      }
      applied = true;
      applied_at = now;
      kill(v.pid, f.kind == "stop" ? SIGSTOP : SIGKILL);
      double world_at = work_world + elapsed(*work_wall, now) * speed;
      fr["at_wall_s"] = elapsed(start_wall, now);
      fr["after_s"] = elapsed(*work_wall, now);
      fr["at_world_s"] = world_at;
      log << "[chaos] " << (f.kind == "stop" ? "SIGSTOP" : "SIGKILL") << " to " << victim << " (pid " << v.pid
          << ") at world ~" << fixed(world_at) << " s\n";
      return;
    }
    if (!applied) return;
    if (f.kind == "stop" && !resumed && elapsed(applied_at, now) >= f.hold) {
      resumed = true;
      fr["back_at_world_s"] = work_world + elapsed(*work_wall, now) * speed;
      kill(cs[victim_slot].pid, SIGCONT);
      log << "[chaos] SIGCONT to " << victim << " after " << fixed(elapsed(applied_at, now)) << " s\n";
    }
    if (f.kind == "restart" && !restarted && fault_note.empty() && elapsed(applied_at, now) >= f.hold) {
      if (others_done()) {
        // The team finished without it: nobody would start it again (it would redo the task alone).
        fault_note = "not restarted: the team had finished";
        return;
      }
      restarted = true;
      try {
        cs.push_back(start_robot(setup, victim, victim + ".2"));
      } catch (const std::exception& e) {
        fault_note = std::string("not restarted: ") + e.what();
        return;
      }
      fr["restarted_at_wall_s"] = elapsed(start_wall, now);
      log << "[chaos] started " << victim << " again (pid " << cs.back().pid << ")\n";
    }
  };
  // When tick has something due: the fault, the SIGCONT, the restart.
  auto due = [&]() -> clock_type::time_point {
    if (!applied && fault_note.empty() && work_wall) return later(*work_wall, f.after);
    if (applied &&
        ((f.kind == "stop" && !resumed) || (f.kind == "restart" && !restarted && fault_note.empty())))
      return later(applied_at, f.hold);
    return clock_type::time_point::max();
  };
  auto end = supervise(cs, later(start_wall, o.timeout), sink, tick, due);
  stop_all(cs, sink);
  double wall = elapsed(start_wall);
  if (!applied && fault_note.empty())
    fault_note = work_wall ? "missed: the team ended first" : "missed: no work started";
  if (!fault_note.empty()) fr["note"] = fault_note;
  fr["applied"] = applied;

  // Whatever of this trial is still alive: its processes all name the trial's directory.
  auto orphans = leftover_processes(dir.string() + "/");
  for (auto pid : orphans) {
    kill(pid, SIGKILL);
    kill(pid, SIGCONT);
  }

  std::vector<robot_process> ps;
  nlohmann::json codes = nlohmann::json::object();
  for (size_t i = 1; i < cs.size(); ++i) {
    ps.push_back({cs[i].robot, cs[i].name, read_report(cs[i].report_path), cs[i].ended});
    codes[cs[i].name] = exit_code_of(cs[i]);
  }
  auto t = merge_reports(ps, robots, tree, wall);
  // A stopped robot back to nobody: the others' task was done (their makespan) before it came
  // back. Their last DONE never reached it (its connections closed at the loss timeout), so
  // after its quarantine deadline it goes on alone with what it knows: its duplicates are of
  // that kind.
  if (fr.contains("back_at_world_s")) {
    double team_done = -1;
    for (const auto& p : ps)
      if (p.robot != victim && p.report.is_object() && p.report.value("outcome", "") == "done")
        team_done = std::max(team_done, p.report.value("makespan", 0.0));
    fr["back_after_team_end"] = team_done >= 0 && fr["back_at_world_s"].get<double>() >= team_done;
  }
  std::string outcome = end == team_end::timeout       ? "timeout"
                        : end == team_end::world_ended ? "world ended"
                        : end == team_end::signal      ? "interrupted"
                                                       : t["outcome"].get<std::string>();
  int once = 0;
  for (auto& [id, who] : t["completions"].items()) once += who.size() == 1;
  // A duplicate of the victim's work that it printed done just before the SIGKILL: its DONE was
  // still in flight (behavior_node's report after the "end" line, through the middleman) and
  // its teammates, having never heard of it, did it again (semantics.md §8).
  auto& twice = t["duplicated"];
  int in_flight = 0;
  for (auto& d : twice) {
    auto e = victim_ends.find(d["node"].get<std::string>());
    if (!applied || f.kind == "stop" || e == victim_ends.end() || e->second > applied_at) continue;
    double gap = elapsed(e->second, applied_at);
    if (gap > 0.25) continue;
    d["in_flight_ms"] = gap * 1000;
    ++in_flight;
  }
  int never = static_cast<int>(t["never"].size());
  int lost = static_cast<int>(t["done_lost"].size());
  bool ok = outcome == "done" && twice.empty() && never == 0 && lost == 0 && orphans.empty();

  nlohmann::json rec{{"trial", number},
                     {"fault", fr},
                     {"outcome", outcome},
                     {"ok", ok},
                     {"makespan", t["makespan"]},
                     {"wall_s", wall},
                     {"once", once},
                     {"twice", twice},
                     {"never", t["never"]},
                     {"done_lost", t["done_lost"]},
                     {"inferred", t["inferred"]},
                     {"orphans", orphans},
                     {"duplicates", t["duplicates"]},
                     {"in_flight", in_flight},
                     {"conflicts", t["conflicts"]},
                     {"lost", t["lost"]},
                     {"exit_codes", codes}};
  if (!t["reason"].get<std::string>().empty()) rec["reason"] = t["reason"];

  // The line.
  std::ostringstream line;
  line << "trial " << std::setw(3) << number << "/" << o.trials << ": " << std::left << std::setw(7) << f.kind
       << std::right << " " << victim;
  if (applied) {
    line << " at world " << fixed(fr["at_world_s"].get<double>()) << " s (wall +"
         << fixed(fr["after_s"].get<double>()) << " s)";
    if (f.kind == "stop")
      line << " for " << fixed(f.hold) << " s"
           << (fr.value("back_after_team_end", false) ? " [back after the team's end]" : "");
    if (f.kind == "restart")
      line << ", back " << fixed(f.hold) << " s later" << (restarted ? "" : " [not restarted]");
  } else {
    line << " [" << fault_note << "]";
  }
  line << " -> " << outcome;
  if (outcome == "done") line << " (makespan " << fixed(t["makespan"].get<double>()) << " s)";
  line << ", once " << once << ", twice " << twice.size() << ", never " << never << ", DONE lost " << lost
       << ", orphans " << orphans.size() << ", wall " << fixed(wall, 1) << " s" << (ok ? "  ok" : "  FAILED");
  for (const auto& d : twice) {
    line << "\n    twice: " << d["name"].get<std::string>() << " (" << d["node"].get<std::string>() << ") by";
    for (const auto& w : d["by"]) line << " " << w.get<std::string>();
    if (d.contains("in_flight_ms"))
      line << " [in flight: " << victim << " printed its end " << fixed(d["in_flight_ms"].get<double>(), 1)
           << " ms before the SIGKILL; its DONE never reached a teammate]";
  }
  for (const auto& d : t["never"])
    line << "\n    never: " << d["name"].get<std::string>() << " (" << d["node"].get<std::string>() << ")";
  for (const auto& d : t["done_lost"])
    line << "\n    DONE lost: " << d["name"].get<std::string>() << " (" << d["node"].get<std::string>()
         << ")";
  if (!t["reason"].get<std::string>().empty()) line << "\n    reason: " << t["reason"].get<std::string>();
  std::cout << line.str() << std::endl;

  log.close();
  if (ok && !o.keep_all) {
    std::filesystem::remove_all(dir);
  } else {
    std::ofstream(dir / "team.json") << t.dump(2) << "\n";
    std::ofstream(dir / "trial.json") << rec.dump(2) << "\n";
    write_merged_trace((dir / "trace.jsonl").string(), dir, tags_of(ps), robots, tree);
    rec["files"] = dir.string();
    if (!ok) std::cout << "    files: " << dir.string() << std::endl;
  }
  return {rec, ok};
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

nlohmann::json summarize(const std::vector<nlohmann::json>& recs, const std::string& kind) {
  int n = 0, done = 0, dup_trials = 0, duplicates = 0, in_flight = 0, after_end = 0, lost = 0, never = 0,
      orphans = 0, ok = 0, missed = 0;
  std::vector<double> walls, makespans;
  nlohmann::json failed = nlohmann::json::array();
  for (const auto& r : recs) {
    if (!r.contains("fault") || (kind != "all" && r["fault"]["kind"] != kind)) continue;
    ++n;
    done += r["outcome"] == "done";
    dup_trials += !r["twice"].empty();
    duplicates += r.value("duplicates", 0);
    in_flight += r.value("in_flight", 0);
    if (r["fault"].value("back_after_team_end", false)) after_end += r.value("duplicates", 0);
    lost += static_cast<int>(r["done_lost"].size());
    never += static_cast<int>(r["never"].size());
    orphans += static_cast<int>(r["orphans"].size());
    missed += !r["fault"].value("applied", false);
    ok += r.value("ok", false);
    walls.push_back(r.value("wall_s", 0.0));
    if (r["outcome"] == "done") makespans.push_back(r.value("makespan", 0.0));
    if (!r.value("ok", false)) failed.push_back(r["trial"]);
  }
  double total = 0, max_wall = 0;
  for (double w : walls) total += w, max_wall = std::max(max_wall, w);
  return {{"kind", kind},
          {"trials", n},
          {"done", done},
          {"ok", ok},
          {"duplicates", duplicates},
          {"trials_with_duplicates", dup_trials},
          {"duplicates_in_flight", in_flight},
          {"duplicates_back_after_team_end", after_end},
          {"done_lost", lost},
          {"never", never},
          {"orphans", orphans},
          {"faults_missed", missed},
          {"wall_s_median", median(walls)},
          {"wall_s_max", max_wall},
          {"wall_s_total", total},
          {"makespan_median", median(makespans)},
          {"failed_trials", failed}};
}

void print_summary_line(const nlohmann::json& s) {
  std::cout << "  " << std::left << std::setw(8) << s["kind"].get<std::string>() << std::right << " trials "
            << s["trials"] << ", done " << s["done"] << ", duplicates " << s["duplicates"] << " (in "
            << s["trials_with_duplicates"] << " trials; " << s["duplicates_in_flight"]
            << " in flight at a kill, " << s["duplicates_back_after_team_end"]
            << " by a stopped robot back after the team's end), DONE lost " << s["done_lost"] << ", never "
            << s["never"] << ", orphans " << s["orphans"] << ", faults missed " << s["faults_missed"]
            << ", wall median " << fixed(s["wall_s_median"].get<double>(), 1) << " s / max "
            << fixed(s["wall_s_max"].get<double>(), 1) << " s / total "
            << fixed(s["wall_s_total"].get<double>(), 0) << " s, makespan median "
            << fixed(s["makespan_median"].get<double>()) << " s";
  if (!s["failed_trials"].empty()) std::cout << ", failed trials " << s["failed_trials"].dump();
  std::cout << "\n";
}

int run_chaos(chaos_options o) {
  auto loaded = load_team_or_say(o);
  if (!loaded) return bad_input;
  task::scenario_spec team = std::move(*loaded);
  // Children are given the team file's absolute path: it is also how their processes are found.
  o.team_file = std::filesystem::absolute(o.team_file).string();
  if (o.stop_min > o.stop_max || o.restart_min > o.restart_max) {
    std::cerr << "error: chaos: a range's minimum is above its maximum\n";
    return bad_input;
  }
  auto robots = sim::team_of(team, o.robots);
  auto tree = task::task_tree::build(team.task);
  const double speed = team.clock.speed;
  if (o.until < 0) {
    double fastest = 0;
    for (const auto& r : robots) fastest = std::max(fastest, r.speed);
    double bound = task::lower_bound(tree, static_cast<int>(robots.size()), fastest > 0 ? fastest : 1);
    o.until = std::isinf(bound) ? 5.0 : std::max(o.from + 0.1, bound / speed);
  }
  if (o.until < o.from) {
    std::cerr << "error: chaos: --fault-until is before --fault-from\n";
    return bad_input;
  }
  if (o.seed == 0)
    o.seed = static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count()) %
             1000000007ull;
  std::filesystem::path base =
      o.out.empty() ? std::filesystem::temp_directory_path() / ("teamtree-chaos-" + std::to_string(getpid()))
                    : std::filesystem::path(o.out);
  team_setup setup;
  if (!prepare_team(o, team, robots, base, setup)) return bad_input;
  std::filesystem::create_directories(base);
  install_stop_handlers();
  std::cout << "chaos: team '" << team.team << "' (" << robots.size() << " robots, speed " << speed << "), "
            << o.trials << " trials of " << o.kind << ", seed " << o.seed << ", faults " << fixed(o.from)
            << "-" << fixed(o.until) << " wall s after the first start, loss timeout " << o.loss_timeout
            << " s, files in " << base.string() << std::endl;

  std::mt19937_64 gen(o.seed);
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); };
  const std::vector<std::string> kinds{"kill", "stop", "restart"};
  std::vector<nlohmann::json> recs;
  bool all_ok = true;
  auto began = clock_type::now();
  for (int i = 1; i <= o.trials && stop_signal.load() == 0; ++i) {
    fault f;
    // Always the same draws, in the same order, whatever the kind.
    size_t k = std::uniform_int_distribution<size_t>(0, kinds.size() - 1)(gen);
    f.kind = o.kind == "mixed" ? kinds[k] : o.kind;
    f.robot = std::uniform_int_distribution<size_t>(0, robots.size() - 1)(gen);
    f.after = uniform(o.from, o.until);
    double stop_for = uniform(o.stop_min, o.stop_max);
    double back_after = uniform(o.restart_min, o.restart_max);
    f.hold = f.kind == "stop" ? stop_for : f.kind == "restart" ? back_after : 0;
    std::ostringstream name;
    name << "trial-" << std::setw(3) << std::setfill('0') << i;
    auto r = run_trial(o, team, robots, tree, base / name.str(), setup, f, i);
    all_ok = all_ok && r.ok;
    recs.push_back(r.record);
  }
  std::cout << "chaos summary (seed " << o.seed << ", " << fixed(elapsed(began), 0) << " s):\n";
  nlohmann::json summary = nlohmann::json::array();
  std::vector<std::string> shown{"all"};
  if (o.kind == "mixed")
    shown.insert(shown.end(), kinds.begin(), kinds.end());
  else
    shown = {o.kind};
  for (const auto& k2 : shown) {
    auto s = summarize(recs, k2);
    if (s["trials"] == 0) continue;
    summary.push_back(s);
    print_summary_line(s);
  }
  if (!o.json.empty()) {
    nlohmann::json j{{"team", team.team},
                     {"team_file", o.team_file},
                     {"robots", robots.size()},
                     {"speed", speed},
                     {"kind", o.kind},
                     {"seed", o.seed},
                     {"trials", recs},
                     {"summary", summary},
                     {"loss_timeout", o.loss_timeout},
                     {"fault_window_s", {o.from, o.until}}};
    std::ofstream(o.json) << j.dump(2) << "\n";
  }
  std::error_code ec;
  if (o.out.empty() && std::filesystem::is_empty(base, ec)) std::filesystem::remove(base, ec);
  if (stop_signal.load() != 0) return 130;
  return all_ok && static_cast<int>(recs.size()) == o.trials ? ok : run_failed;
}

}  // namespace

command add_chaos_command(CLI::App& app) {
  auto o = std::make_shared<chaos_options>();
  o->timeout = 120;
  CLI::App* sub = app.add_subcommand(
      "chaos",
      "Fault trials: launch the team N times, each time killing, stopping or restarting a random robot");
  sub->add_option("team", o->team_file, "Team file: a scenario with robots' ports and the world's port")
      ->required();
  sub->add_option("--trials", o->trials, "How many trials (default 10)")->check(CLI::Range(1, 100000));
  sub->add_option("--kind", o->kind,
                  "kill (SIGKILL), stop (SIGSTOP, then SIGCONT), restart (SIGKILL, start again), mixed")
      ->check(CLI::IsMember({"kill", "stop", "restart", "mixed"}));
  sub->add_option("--seed", o->seed,
                  "Seed of the draws: robot, moment, durations (default: from the clock, printed)");
  sub->add_option("--json", o->json, "Write every trial's record and the summary as JSON to this file");
  sub->add_option("--out", o->out,
                  "Directory for the trials' files (default: a temporary one); failed trials keep theirs");
  sub->add_flag("--keep-all", o->keep_all, "Keep every trial's files, not only the failed ones'");
  sub->add_option("--fault-from", o->from,
                  "The fault comes at least this many wall seconds after the first start")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--fault-until", o->until,
                  "... and at most this many (default: the team's lower bound in wall seconds)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--stop-min", o->stop_min, "Shortest SIGSTOP, seconds (default 1)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--stop-max", o->stop_max, "Longest SIGSTOP, seconds (default 5)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--restart-min", o->restart_min,
                  "Shortest time dead before a restart, seconds (default 0.1)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--restart-max", o->restart_max, "Longest time dead before a restart, seconds (default 1)")
      ->check(CLI::NonNegativeNumber);
  add_launch_options(sub, *o);
  o->quiet = true;  // the certificates' line only
  return [o] { return run_chaos(*o); };
}

}  // namespace teamtree::cli
