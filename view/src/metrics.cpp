#include "teamtree/view/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <utility>

namespace teamtree::view {

histogram::histogram(std::vector<double> upper_bounds)
    : bounds(std::move(upper_bounds)), counts(bounds.size() + 1, 0) {}

void histogram::observe(double x) {
  // The first bound ≥ x: le is "less than or equal".
  auto at = std::lower_bound(bounds.begin(), bounds.end(), x) - bounds.begin();
  ++counts[static_cast<size_t>(at)];
  sum += x;
}

std::uint64_t histogram::count() const {
  std::uint64_t n = 0;
  for (auto c : counts) n += c;
  return n;
}

std::vector<double> latency_buckets_s() {
  // Written out, not computed: 2.5 * 1e-5 is not the double nearest 2.5e-05.
  return {1e-5, 2.5e-5, 5e-5, 1e-4, 2.5e-4, 5e-4, 1e-3, 2.5e-3, 5e-3, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1};
}

std::string escape_label_value(std::string_view v) {
  std::string out;
  out.reserve(v.size());
  for (char c : v) {
    if (c == '\\')
      out += "\\\\";
    else if (c == '"')
      out += "\\\"";
    else if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out;
}

std::string format_value(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  char buf[40];
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

namespace {

// HELP text escapes backslash and line feed only.
std::string escape_help(std::string_view v) {
  std::string out;
  for (char c : v) {
    if (c == '\\')
      out += "\\\\";
    else if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out;
}

class writer {
 public:
  void family(const char* name, const char* type, std::string_view help) {
    out_ += "# HELP ";
    out_ += name;
    out_ += ' ';
    out_ += escape_help(help);
    out_ += "\n# TYPE ";
    out_ += name;
    out_ += ' ';
    out_ += type;
    out_ += '\n';
  }
  /// name{k="v",...} value; `labels` as pairs, values escaped here.
  void sample(std::string_view name, std::initializer_list<std::pair<const char*, std::string_view>> labels,
              double value) {
    out_ += name;
    if (labels.size() > 0) {
      out_ += '{';
      bool first = true;
      for (const auto& [k, v] : labels) {
        if (!first) out_ += ',';
        first = false;
        out_ += k;
        out_ += "=\"";
        out_ += escape_label_value(v);
        out_ += '"';
      }
      out_ += '}';
    }
    out_ += ' ';
    out_ += format_value(value);
    out_ += '\n';
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

// A counter family with one sample a robot.
template <class Field>
void per_robot(writer& w, const metrics_sample& s, const char* name, const char* help, Field field) {
  w.family(name, "counter", help);
  for (const auto& r : s.robots) w.sample(name, {{"robot", r.robot}}, static_cast<double>(field(r)));
}

}  // namespace

std::string prometheus_text(const metrics_sample& s) {
  writer w;
  w.family("teamtree_task_info", "gauge", "The task this process runs (always 1).");
  w.sample("teamtree_task_info", {{"task", s.task}}, 1);

  using rm = robot_metrics;
  per_robot(w, s, "teamtree_behaviors_started_total", "Behavior attempts started (trace event start).",
            [](const rm& r) { return r.started; });
  per_robot(w, s, "teamtree_behaviors_completed_total", "Behavior attempts that succeeded (trace event end).",
            [](const rm& r) { return r.completed; });
  per_robot(w, s, "teamtree_behaviors_failed_total", "Behavior attempts that failed (trace event fail).",
            [](const rm& r) { return r.failed; });
  per_robot(w, s, "teamtree_behaviors_aborted_total",
            "Behavior attempts given up: a conflict lost, a teammate's DONE, a stop (trace event abort).",
            [](const rm& r) { return r.aborted; });
  per_robot(w, s, "teamtree_peers_linked_total", "Teammates linked (trace event joined).",
            [](const rm& r) { return r.peers_linked; });
  per_robot(w, s, "teamtree_peers_lost_total",
            "Teammates lost: silent past the loss timeout, or gone (lost).",
            [](const rm& r) { return r.peers_lost; });
  per_robot(w, s, "teamtree_peers_left_total", "Teammates that said goodbye at their end (left).",
            [](const rm& r) { return r.peers_left; });

  w.family("teamtree_conflicts_total", "counter",
           "Claims of one behavior by two robots, settled by the verdict (the loser aborts).");
  w.sample("teamtree_conflicts_total", {}, static_cast<double>(s.conflicts));
  w.family("teamtree_duplicate_completions_total", "counter",
           "Second completions of an exclusive behavior: a bug (the run exits 3).");
  w.sample("teamtree_duplicate_completions_total", {}, static_cast<double>(s.duplicates));
  w.family("teamtree_messages_total", "counter",
           "Messages between node and robot actors: within a robot (local) or between robots.");
  w.sample("teamtree_messages_total", {{"scope", "local"}}, static_cast<double>(s.messages_local));
  w.sample("teamtree_messages_total", {{"scope", "between_robots"}}, static_cast<double>(s.messages_remote));

  const char* lat = "teamtree_decision_latency_seconds";
  w.family(lat, "histogram",
           "From the later of 'the robot became free' and 'the leaf became wanted' to the start: the "
           "robot's reaction (wall seconds).");
  const auto& h = s.decision_latency;
  std::uint64_t cumulative = 0;
  const std::string bucket = std::string(lat) + "_bucket";
  for (size_t i = 0; i < h.bounds.size(); ++i) {
    cumulative += i < h.counts.size() ? h.counts[i] : 0;
    w.sample(bucket, {{"le", format_value(h.bounds[i])}}, static_cast<double>(cumulative));
  }
  w.sample(bucket, {{"le", "+Inf"}}, static_cast<double>(h.count()));
  w.sample(std::string(lat) + "_sum", {}, h.sum);
  w.sample(std::string(lat) + "_count", {}, static_cast<double>(h.count()));

  w.family("teamtree_world_time_seconds", "gauge",
           "World time now (the virtual clock's, or wall time x speed).");
  w.sample("teamtree_world_time_seconds", {}, s.world_time);
  w.family("teamtree_run_ended", "gauge", "1 once the run has ended (done, failed or stalled), else 0.");
  w.sample("teamtree_run_ended", {}, s.ended ? 1 : 0);
  return w.take();
}

}  // namespace teamtree::view
