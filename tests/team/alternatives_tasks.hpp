#pragma once
// The OR-heavy task texts of the alternatives suites (alternatives_load.test.cpp in this
// process, tests/net/alternatives_pinned.test.cpp for the binary and a team of processes).

#include <cctype>
#include <random>
#include <set>
#include <sstream>
#include <string>

namespace teamtree::testing::team::alternatives {

/// `copies` roots, copy q of shape q % 4 (behavior names suffixed _q):
///   0: (a OR b OR c) THEN ((d THEN e) OR (f AND g) OR h) THEN (i OR (j WHILE keep))
///   1: ((a OR (b THEN c)) AND (d OR e)) THEN (((f OR g) WHILE keep) OR h)
///   2: (a THEN (b OR c OR d)) AND ((e OR f) THEN (g OR (h AND i) OR (j THEN k)))
///   3: ((a OR b) AND (c OR d) AND (e OR f)) THEN (g OR h OR (i OR j))
/// Short durations (0.05 to 0.8 world s, drawn from `seed`), some behaviors more suitable than
/// others; `keep_q` maintains `held_q` (false at first) on a resource of its own. Robots r1…rR
/// with speeds 1, 1.25, 0.8 in turn; robot i prefers (suitability 3) the second alternative's
/// first behavior of each copy when i % 3 == 1, the third's when i % 3 == 2: teammates reach for
/// different alternatives of one OR at the same moment. With `go`, every behavior waits for the
/// world predicate `go`, set at t = 0.5 for everyone at once (a burst). `head` is the file's
/// first line, `world_fields` what else its world map holds: a team file for `teamtree launch`
/// is the same scenario with a team name and the world's address.
inline std::string or_heavy_yaml(int copies, int robots, std::uint32_t seed, bool go = false,
                                 const std::string& head = "scenario: or_heavy",
                                 const std::string& world_fields = "") {
  static const char* shapes[] = {
      "(a OR b OR c) THEN ((d THEN e) OR (f AND g) OR h) THEN (i OR (j WHILE keep))",
      "((a OR (b THEN c)) AND (d OR e)) THEN (((f OR g) WHILE keep) OR h)",
      "(a THEN (b OR c OR d)) AND ((e OR f) THEN (g OR (h AND i) OR (j THEN k)))",
      "((a OR b) AND (c OR d) AND (e OR f)) THEN (g OR h OR (i OR j))",
  };
  // Per shape: the names robots of class 1 and 2 prefer.
  static const char* prefer1[] = {"b", "b", "c", "b"};
  static const char* prefer2[] = {"c", "h", "d", "d"};
  static const double durations[] = {0.05, 0.1, 0.2, 0.4, 0.8};
  static const double suits[] = {1, 1, 1, 0.5, 2};
  std::mt19937 rng(seed);
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  std::ostringstream tree, behaviors, world;
  for (int q = 0; q < copies; ++q) {
    std::string shape = shapes[q % 4], out;
    std::set<std::string> names;
    for (size_t k = 0; k < shape.size();) {
      if (std::isalpha(static_cast<unsigned char>(shape[k]))) {
        size_t e = k;
        while (e < shape.size() && std::isalpha(static_cast<unsigned char>(shape[e]))) ++e;
        std::string w = shape.substr(k, e - k);
        if (w == "OR" || w == "AND" || w == "THEN" || w == "WHILE") {
          out += w;
        } else {
          out += w + "_" + std::to_string(q);
          names.insert(w);
        }
        k = e;
      } else {
        out += shape[k++];
      }
    }
    tree << (q ? ", " : "") << "\"" << out << "\"";
    for (const auto& w : names) {
      std::string name = w + "_" + std::to_string(q);
      if (w == "keep") {
        behaviors << "    " << name << ": {kind: maintain, condition: held_" << q
                  << ", duration: 0.1, resources: [hand]" << (go ? ", preconditions: [go]" : "") << "}\n";
        world << ", held_" << q << ": false";
        continue;
      }
      behaviors << "    " << name << ": {duration: " << durations[pick(5)]
                << ", suitability: " << suits[pick(5)] << (go ? ", preconditions: [go]" : "") << "}\n";
    }
  }
  std::ostringstream y;
  y << head << "\ntask:\n  task: or_heavy\n  tree: [" << tree.str() << "]\n  behaviors:\n"
    << behaviors.str() << "robots:\n";
  for (int i = 0; i < robots; ++i) {
    static const double speeds[] = {1, 1.25, 0.8};
    y << "  - {id: r" << i + 1 << ", speed: " << speeds[i % 3];
    if (i % 3) {
      y << ", suitability: {";
      for (int q = 0; q < copies; ++q)
        y << (q ? ", " : "") << (i % 3 == 1 ? prefer1 : prefer2)[q % 4] << "_" << q << ": 3";
      y << "}";
    }
    y << "}\n";
  }
  y << "world: {" << world_fields << "predicates: {go: false" << world.str() << "}}\n";
  if (go) y << "events: [{at: 0.5, set: {go: true}}]\n";
  return y.str();
}

inline std::set<std::string> keeps(int copies) {
  std::set<std::string> out;
  for (int q = 0; q < copies; ++q)
    if (q % 4 == 0 || q % 4 == 1) out.insert("keep_" + std::to_string(q));
  return out;
}

/// A burst of ORs: at t = 0.5 (`go`, heard by every robot at once) twelve ORs of three equal
/// alternatives become possible together, then six ORs whose alternatives are a leaf, a THEN and
/// an AND. Robot i prefers alternative i % 3 of every OR of the first wave (suitability 2), so
/// that robots that decide in the same instant take different alternatives of one OR.
/// `identical`: no preferences (the team comes from -n).
inline std::string burst_yaml(int robots, bool identical = false) {
  std::ostringstream tree, beh, rob;
  tree << "(";
  for (int k = 0; k < 12; ++k) tree << (k ? " AND " : "") << "(a" << k << " OR b" << k << " OR c" << k << ")";
  tree << ") THEN (";
  for (int k = 0; k < 6; ++k)
    tree << (k ? " AND " : "") << "(x" << k << " OR (y" << k << " THEN z" << k << ") OR (u" << k << " AND v"
         << k << "))";
  tree << ")";
  for (int i = 0; i < robots && !identical; ++i) {
    rob << "  - {id: r" << i + 1;
    if (i % 3) {
      rob << ", suitability: {";
      for (int k = 0; k < 12; ++k) rob << (k ? ", " : "") << (i % 3 == 1 ? "b" : "c") << k << ": 2";
      rob << "}";
    }
    rob << "}\n";
  }
  std::ostringstream y;
  y << "scenario: or_burst\ntask:\n  task: or_burst\n  tree: \"" << tree.str() << "\"\n"
    << "  defaults: {duration: 0.2}\n  behaviors:\n";
  for (int k = 0; k < 12; ++k)
    for (const char* p : {"a", "b", "c"}) y << "    " << p << k << ": {duration: 0.2, preconditions: [go]}\n";
  y << "robots:\n" << (identical ? std::string("  - {id: r1}\n") : rob.str());
  y << "world: {predicates: {go: false}}\nevents: [{at: 0.5, set: {go: true}}]\n";
  return y.str();
}

}  // namespace teamtree::testing::team::alternatives
