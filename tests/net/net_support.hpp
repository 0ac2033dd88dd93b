#pragma once
// A team across processes for one test: a temporary directory with the team and task files,
// a block of free ports (the world's, then one a robot), the world and robot processes started
// from the built `teamtree` (with TLS, the default: the team's certificates are made beside the
// team file the first time a process of it starts, unless it is given --certs or --insecure),
// their live lines parsed, their JSON reports read, and at the end a check that every process
// is gone and every port is free again.

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "../test_support.hpp"
#include "process_helper.hpp"

namespace teamtree::testing {

/// The tea-and-sandwich task of the project's configs.
inline std::string tea_task_path() {
  return (source_dir() / "configs" / "tea_and_sandwich.yaml").string();
}

/// Node ids of tea-and-sandwich's behaviors.
inline const std::map<std::string, std::string>& tea_nodes() {
  static const std::map<std::string, std::string> m{
      {"cup", "0.0.0"},    {"sugar", "0.0.1.0"},   {"tea", "0.0.1.1"},      {"left_bread", "0.1.0"},
      {"meat", "0.1.1.0"}, {"lettuce", "0.1.1.1"}, {"right_bread", "0.1.2"}};
  return m;
}

/// One live line of a robot: "[    4.05] r1 start cup (0.0.0)" or "[    0.10] r1 joined robot r2".
struct live_event {
  double t = 0;
  std::string robot;  // who printed it
  std::string event;  // start, end, abort, joined, lost, ...
  std::string label;  // behavior or goal name, or the other robot for joined/lost
  std::string node;   // node id ("" for joined/lost)
  std::string detail;
};

inline std::vector<live_event> parse_events(const std::string& text) {
  static const std::regex node_re(R"(^\[\s*([0-9.]+)\] (\S+) (\S+) (\S+) \(([0-9.]+)\)(?:: (.*))?$)");
  static const std::regex robot_re(R"(^\[\s*([0-9.]+)\] (\S+) (joined|lost|left) robot (\S+)$)");
  std::vector<live_event> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_match(l, m, robot_re))
      out.push_back({std::stod(m[1]), m[2], m[3], m[4], "", ""});
    else if (std::regex_match(l, m, node_re))
      out.push_back({std::stod(m[1]), m[2], m[3], m[4], m[5], m[6]});
  }
  return out;
}

inline std::vector<live_event> events_of(const std::vector<live_event>& all, const std::string& event,
                                         const std::string& label = "") {
  std::vector<live_event> out;
  for (const auto& e : all)
    if (e.event == event && (label.empty() || e.label == label)) out.push_back(e);
  return out;
}

inline nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

/// The nodes a robot's own report says it completed.
inline std::vector<std::string> own_nodes(const nlohmann::json& report) {
  std::vector<std::string> out;
  if (!report.is_object()) return out;
  std::string id = report.value("robot", "");
  if (!report.contains("robots") || !report["robots"].contains(id)) return out;
  for (const auto& n : report["robots"][id].value("nodes", nlohmann::json::array()))
    out.push_back(n.get<std::string>());
  return out;
}

inline std::set<std::string> lost_in(const nlohmann::json& report) {
  std::set<std::string> out;
  if (report.is_object() && report.contains("lost"))
    for (const auto& l : report["lost"]) out.insert(l.value("robot", ""));
  return out;
}

/// A node id → how many times it was completed, over several lists.
inline std::map<std::string, int> count_nodes(const std::vector<std::vector<std::string>>& lists) {
  std::map<std::string, int> c;
  for (const auto& l : lists)
    for (const auto& n : l) ++c[n];
  return c;
}

inline std::string describe(const std::map<std::string, int>& counts) {
  std::string s;
  for (const auto& [n, k] : counts) s += n + "×" + std::to_string(k) + " ";
  return s;
}

class net_team {
 public:
  /// A block of `ports` free ports: the world's first, then the robots' (world + 1 + rank).
  explicit net_team(int ports = 5) : base_(free_port_base(ports)), count_(ports) {}

  ~net_team() {
    // Kill first (their destructors), then the directory goes.
    procs_.clear();
  }

  const fs::path& dir() const { return dir_.path(); }
  int world_port() const { return base_; }
  int port(int rank) const { return base_ + 1 + rank; }

  /// Writes a file into the temporary directory; returns its path.
  std::string write(const std::string& name, const std::string& text) const { return dir_.write(name, text); }

  /// A team file `name`, `task` a path; a robot is an id (default port) or a YAML flow map;
  /// `extra` is more top-level YAML.
  std::string write_team(const std::string& name, const std::string& team, const std::string& task,
                         const std::vector<std::string>& robots, double speed,
                         const std::string& predicates = "{}", const std::string& extra = "",
                         const std::string& objects = "{}") const {
    std::ostringstream y;
    y << "team: " << team << "\n"
      << "task: " << task << "\n"
      << "robots:\n";
    for (const auto& r : robots) y << "  - " << (r.rfind('{', 0) == 0 ? r : "{id: " + r + "}") << "\n";
    y << "world:\n"
      << "  host: 127.0.0.1\n"
      << "  port: " << base_ << "\n"
      << "  predicates: " << predicates << "\n"
      << "  objects: " << objects << "\n"
      << "clock: {kind: real, speed: " << speed << "}\n"
      << "seed: 1\n"
      << extra;
    return write(name, y.str());
  }

  /// The tea-and-sandwich team file (robots and world of configs/team_tea_3robots.yaml; a
  /// fourth robot r4 stands at [0, 2]).
  std::string write_tea_team(const std::string& name, const std::string& team, double speed, int robots = 3,
                             const std::string& task = tea_task_path()) const {
    const std::vector<std::string> all{"{id: r1, position: [0, 0]}", "{id: r2, position: [-2, 1]}",
                                       "{id: r3, position: [2, 0]}", "{id: r4, position: [0, 2]}"};
    return write_team(name, team, task, std::vector<std::string>(all.begin(), all.begin() + robots), speed,
                      "{cup_on_table: false, bread_down: false, meat_in_fridge: true}", "",
                      "{cup: [1, 0], sugar: [2, 1], teapot: [2, -1], bread: [-1, 0], fridge: [-3, 2]}");
  }

  /// Starts `teamtree ARGS...`; its output goes to <tag>.out and <tag>.err in the directory.
  process& start(const std::string& tag, const std::vector<std::string>& args) {
    std::vector<std::string> argv{TEAMTREE_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    procs_.push_back(std::make_unique<process>(argv, dir() / (tag + ".out"), dir() / (tag + ".err")));
    return *procs_.back();
  }

  /// `teamtree certs FILE EXTRA...`, waited for (exit 0): the team's CA and certificates.
  void certs(const std::string& team_file, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> a{"certs", team_file};
    a.insert(a.end(), extra.begin(), extra.end());
    std::string tag = "certs-" + std::to_string(procs_.size());
    process& p = start(tag, a);
    auto code = p.wait(seconds_d(30));
    INFO(output(tag));
    REQUIRE(code == std::optional<int>(0));
    if (extra.empty()) certified_.insert(team_file);
  }

  /// The default certificate directory of a team file (beside it).
  static std::string certs_dir(const std::string& team_file) {
    fs::path p(team_file);
    return (p.parent_path() / (p.stem().string() + ".certs")).string();
  }

  /// `teamtree world --team FILE`, waited for until it says it listens.
  process& world(const std::string& team_file, const std::vector<std::string>& extra = {}) {
    ensure_certs(team_file, extra);
    std::vector<std::string> a{"world", "--team", team_file};
    a.insert(a.end(), extra.begin(), extra.end());
    process& w = start("world", a);
    auto line =
        w.wait_for_line(std::regex("listening on 127\\.0\\.0\\.1:" + std::to_string(base_)), seconds_d(10));
    INFO("world stdout: " << w.out() << "\nstderr: " << w.err());
    REQUIRE(line);
    return w;
  }

  /// `teamtree robot --team FILE --id ID --json <tag>.json`.
  process& robot(const std::string& team_file, const std::string& id,
                 const std::vector<std::string>& extra = {}, std::string tag = "") {
    if (tag.empty()) tag = id;
    ensure_certs(team_file, extra);
    std::vector<std::string> a{"robot", "--team", team_file, "--id", id, "--json", json_path(tag)};
    a.insert(a.end(), extra.begin(), extra.end());
    return start(tag, a);
  }
  std::string json_path(const std::string& tag) const { return (dir() / (tag + ".json")).string(); }
  nlohmann::json report(const std::string& tag) const { return read_json(json_path(tag)); }

  /// Every process started: SIGINT to those still running, then their exit within `timeout`;
  /// then no process mentions the directory and every port is free (listener gone) again.
  void finish(seconds_d timeout = seconds_d(10)) {
    for (auto& p : procs_)
      if (p->running()) p->signal(SIGINT);
    for (auto& p : procs_) {
      INFO("process: " << p->command_line());
      CHECK(p->wait(timeout).has_value());
    }
    check_clean();
  }

  void check_clean() const {
    std::vector<pid_t> left;
    bool gone =
        wait_until([&] { return (left = processes_mentioning(dir().string())).empty(); }, seconds_d(5));
    std::string pids;
    for (auto p : left) pids += std::to_string(p) + " ";
    INFO("processes left that mention " << dir() << ": " << pids);
    CHECK(gone);
    for (int p = base_; p < base_ + count_; ++p) {
      INFO("port " << p << " still has a listener");
      CHECK(wait_until([&] { return port_bindable(p, true); }, seconds_d(5)));
    }
  }

  /// Everything the robots (tags) printed, parsed.
  std::vector<live_event> events(const std::vector<std::string>& tags) const {
    std::vector<live_event> all;
    for (const auto& t : tags) {
      auto e = parse_events(slurp(dir() / (t + ".out")));
      all.insert(all.end(), e.begin(), e.end());
    }
    std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
    return all;
  }

  /// The output of a process by tag, for messages on failure.
  std::string output(const std::string& tag) const {
    return "--- " + tag + " stdout:\n" + slurp(dir() / (tag + ".out")) + "--- " + tag + " stderr:\n" +
           slurp(dir() / (tag + ".err"));
  }
  std::string outputs(const std::vector<std::string>& tags) const {
    std::string s;
    for (const auto& t : tags) s += output(t);
    return s;
  }

 private:
  // TLS is the default: a process of a team file gets the file's certificates unless told
  // where they are (--certs) or to go without (--insecure).
  void ensure_certs(const std::string& team_file, const std::vector<std::string>& extra) {
    for (const auto& a : extra)
      if (a == "--certs" || a == "--insecure") return;
    if (!certified_.count(team_file)) certs(team_file);
  }

  temp_dir dir_;
  int base_;
  int count_;
  std::vector<std::unique_ptr<process>> procs_;
  std::set<std::string> certified_;
};

/// Lines printed are rounded to 0.01 world seconds.
inline constexpr double line_eps = 0.011;

/// Tea-and-sandwich done once: every behavior completed exactly once over `counts`, exactly one
/// of meat and lettuce, nothing else.
inline void check_tea_once(const std::map<std::string, int>& counts) {
  INFO("completions: " << describe(counts));
  const auto& n = tea_nodes();
  for (const char* b : {"cup", "sugar", "tea", "left_bread", "right_bread"}) {
    INFO("behavior " << b);
    CHECK(counts.count(n.at(b)) == 1);
    if (counts.count(n.at(b))) CHECK(counts.at(n.at(b)) == 1);
  }
  int meat = counts.count(n.at("meat")) ? counts.at(n.at("meat")) : 0;
  int lettuce = counts.count(n.at("lettuce")) ? counts.at(n.at("lettuce")) : 0;
  CHECK(meat + lettuce == 1);
  CHECK(counts.size() == 6);
}

/// THEN order of tea-and-sandwich in the live lines of every robot: no start (kept or aborted)
/// of a later step before the end of the step before it, on any robot.
inline void check_tea_order(const std::vector<live_event>& ev) {
  auto end_of = [&](const std::string& b) -> std::optional<double> {
    auto e = events_of(ev, "end", b);
    if (e.empty()) return std::nullopt;
    return e.front().t;
  };
  auto cup = end_of("cup"), bread = end_of("left_bread");
  auto filling = end_of("meat") ? end_of("meat") : end_of("lettuce");
  REQUIRE(cup);
  REQUIRE(bread);
  REQUIRE(filling);
  for (const auto& s : events_of(ev, "start")) {
    INFO(s.robot << " start " << s.label << " at " << s.t);
    if (s.label == "sugar" || s.label == "tea") CHECK(s.t >= *cup - line_eps);
    if (s.label == "meat" || s.label == "lettuce") CHECK(s.t >= *bread - line_eps);
    if (s.label == "right_bread") CHECK(s.t >= *filling - line_eps);
  }
}

/// The end lines of `robot` by node id, from its output.
inline std::vector<std::string> ended_nodes(const std::vector<live_event>& ev, const std::string& robot) {
  std::vector<std::string> out;
  for (const auto& e : ev)
    if (e.event == "end" && e.robot == robot) out.push_back(e.node);
  return out;
}

inline std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace teamtree::testing
