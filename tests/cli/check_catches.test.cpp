// `teamtree check` catches what `run` would (docs/semantics.md §6, issue 8): an unknown behavior
// kind is an error (exit 2) naming the behavior, where it is and the registered kinds — the same
// as `run` refuses it; a tree name with no behavior entry one edit from a described behavior is
// a warning with "did you mean"; a precondition that nothing in the task, the world or the
// events can ever make hold is a warning naming the behavior and the predicate — and there is
// no such warning when an effect, the initial world, an event or a maintain behavior makes it
// hold. Warnings leave the exit code 0.

#include <catch2/catch.hpp>
#include <regex>

#include "../cli_runner.hpp"
#include "../test_support.hpp"

using teamtree::testing::cli_result;
using teamtree::testing::run_cli;
using teamtree::testing::temp_dir;

namespace {

std::string both(const cli_result& r) {
  return r.out + r.err;
}

// Lines of `text` that mention `word` and "warning".
std::vector<std::string> warnings_about(const std::string& text, const std::string& word) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.find("warning") != std::string::npos && l.find(word) != std::string::npos) out.push_back(l);
  return out;
}

std::string scenario(const std::string& tree, const std::string& behaviors, const std::string& world = "",
                     const std::string& events = "") {
  std::string y = "scenario: s\ntask:\n  task: t\n  tree: \"" + tree + "\"\n  behaviors:\n" + behaviors +
                  "robots: [{id: r1}, {id: r2}]\n";
  if (!world.empty()) y += "world: " + world + "\n";
  if (!events.empty()) y += "events: " + events + "\n";
  return y;
}

}  // namespace

SCENARIO("check refuses an unknown behavior kind as run does", "[cli][check][kind]") {
  temp_dir dir;
  GIVEN("a task whose behavior grab has kind teleport") {
    auto file =
        dir.write("kind.yaml", scenario("a THEN grab", "    a: {duration: 1}\n    grab: {kind: teleport}\n"));
    WHEN("it is checked") {
      auto r = run_cli({"check", file});
      INFO(both(r));
      THEN("exit 2; stderr names the file:line:col, grab, teleport and the registered kinds") {
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains("teleport"));
        CHECK_THAT(r.err, Catch::Contains("grab"));
        CHECK(std::regex_search(r.err, std::regex("kind\\.yaml:[0-9]+:[0-9]+: error")));
        for (const char* k : {"timed", "condition", "maintain"}) CHECK_THAT(r.err, Catch::Contains(k));
      }
    }
    WHEN("it is run") {
      auto r = run_cli({"run", file});
      INFO(both(r));
      THEN("run refuses it too, exit 2, before anything starts") {
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains("teleport"));
        CHECK_THAT(r.out, !Catch::Contains(" start "));
      }
    }
  }
  GIVEN("a task file (not a scenario) with an unknown kind") {
    auto file = dir.write("task_kind.yaml", "task: t\ntree: \"a\"\nbehaviors:\n  a: {kind: warp}\n");
    auto r = run_cli({"check", file});
    INFO(both(r));
    THEN("exit 2 naming warp") {
      CHECK(r.code == 2);
      CHECK_THAT(r.err, Catch::Contains("warp"));
    }
  }
  GIVEN("a task whose kinds are all built in") {
    auto file =
        dir.write("good.yaml", scenario("a THEN (b WHILE c) THEN d",
                                        "    a: {}\n    b: {}\n    c: {kind: maintain, condition: p}\n"
                                        "    d: {kind: condition, condition: p}\n"));
    auto r = run_cli({"check", file});
    INFO(both(r));
    THEN("exit 0 and no warning at all") {
      CHECK(r.code == 0);
      CHECK_THAT(both(r), !Catch::Contains("warning"));
    }
  }
}

SCENARIO("check warns of a tree name one edit from a described behavior", "[cli][check][did-you-mean]") {
  temp_dir dir;
  struct variant {
    const char* what;
    const char* tree;
    const char* typo;
    const char* meant;
  };
  for (const auto& v : {variant{"a letter missing", "fetch THEN pur", "pur", "pour"},
                        variant{"a letter wrong", "fetch THEN pout", "pout", "pour"},
                        variant{"a letter too many", "fetchh THEN pour", "fetchh", "fetch"}}) {
    GIVEN("fetch and pour described, the tree says " << v.tree << " (" << v.what << ")") {
      auto file =
          dir.write("typo.yaml", scenario(v.tree, "    fetch: {duration: 1}\n    pour: {duration: 2}\n"));
      auto r = run_cli({"check", file});
      INFO(both(r));
      THEN("a warning names " << v.typo << " and asks: did you mean '" << v.meant << "'; exit 0") {
        CHECK(r.code == 0);
        auto w = warnings_about(both(r), v.typo);
        REQUIRE_FALSE(w.empty());
        CHECK_THAT(w.front(), Catch::Contains("did you mean") && Catch::Contains(v.meant));
      }
    }
  }
  GIVEN("a tree name far from every described behavior") {
    auto file = dir.write("far.yaml",
                          scenario("fetch THEN zzz", "    fetch: {duration: 1}\n    pour: {duration: 2}\n"));
    auto r = run_cli({"check", file});
    INFO(both(r));
    THEN("no 'did you mean' for it") {
      CHECK(r.code == 0);
      CHECK_THAT(both(r), !Catch::Contains("did you mean"));
    }
  }
}

SCENARIO("check warns of a precondition that nothing can make hold, and only then",
         "[cli][check][precondition]") {
  temp_dir dir;
  const std::string b_needs_door = "    a: {duration: 1}\n    b: {duration: 1, preconditions: [door_open]}\n";
  struct never {
    const char* what;
    std::string yaml;
  };
  const std::vector<never> nevers{
      {"nothing mentions door_open", scenario("a THEN b", b_needs_door)},
      {"the world starts with door_open false",
       scenario("a THEN b", b_needs_door, "{predicates: {door_open: false}}")},
      {"an event sets door_open to false only",
       scenario("a THEN b", b_needs_door, "{predicates: {door_open: false}}",
                "[{at: 2, set: {door_open: false}}]")},
      {"an effect clears door_open (!door_open) only",
       scenario("a THEN b",
                "    a: {duration: 1, effects: [\"!door_open\"]}\n"
                "    b: {duration: 1, preconditions: [door_open]}\n")},
      {"an effect sets another predicate (door_opened)",
       scenario("a THEN b",
                "    a: {duration: 1, effects: [door_opened]}\n"
                "    b: {duration: 1, preconditions: [door_open]}\n")},
  };
  for (const auto& n : nevers) {
    GIVEN("b needs door_open and " << n.what) {
      auto file = dir.write("never.yaml", n.yaml);
      auto r = run_cli({"check", file});
      INFO(both(r));
      THEN("a warning names b and door_open; exit 0") {
        CHECK(r.code == 0);
        auto w = warnings_about(both(r), "door_open");
        REQUIRE_FALSE(w.empty());
        CHECK(std::regex_search(w.front(), std::regex("\\bb\\b")));
      }
    }
  }
  GIVEN("b needs !door_open and the world starts with door_open true, nothing clears it") {
    auto file = dir.write(
        "never_neg.yaml",
        scenario("a THEN b", "    a: {duration: 1}\n    b: {duration: 1, preconditions: [\"!door_open\"]}\n",
                 "{predicates: {door_open: true}}"));
    auto r = run_cli({"check", file});
    INFO(both(r));
    THEN("a warning names b and door_open") {
      CHECK(r.code == 0);
      CHECK_FALSE(warnings_about(both(r), "door_open").empty());
    }
  }
  struct can {
    const char* what;
    std::string yaml;
  };
  const std::vector<can> cans{
      {"a's effect sets door_open", scenario("a THEN b",
                                             "    a: {duration: 1, effects: [door_open]}\n"
                                             "    b: {duration: 1, preconditions: [door_open]}\n")},
      {"the initial world has door_open true",
       scenario("a THEN b", b_needs_door, "{predicates: {door_open: true}}")},
      {"an event sets door_open true", scenario("a THEN b", b_needs_door, "{predicates: {door_open: false}}",
                                                "[{at: 3, set: {door_open: true}}]")},
      {"a maintain behavior keeps door_open",
       scenario("(a THEN b) WHILE keep",
                b_needs_door + "    keep: {kind: maintain, condition: door_open}\n")},
      {"b needs !door_open, absent (false) from the start",
       scenario("a THEN b",
                "    a: {duration: 1}\n    b: {duration: 1, "
                "preconditions: [\"!door_open\"]}\n")},
      {"b needs !door_open and a's effect clears it",
       scenario("a THEN b",
                "    a: {duration: 1, effects: [\"!door_open\"]}\n"
                "    b: {duration: 1, preconditions: [\"!door_open\"]}\n",
                "{predicates: {door_open: true}}")},
  };
  for (const auto& c : cans) {
    GIVEN("b needs a door and " << c.what) {
      auto file = dir.write("can.yaml", c.yaml);
      auto r = run_cli({"check", file});
      INFO(both(r));
      THEN("no warning about door_open; exit 0") {
        CHECK(r.code == 0);
        CHECK(warnings_about(both(r), "door_open").empty());
      }
    }
  }
  GIVEN("a task file (no world, no events) whose first step's effect sets the precondition") {
    auto file = dir.write("task.yaml",
                          "task: t\ntree: \"a THEN b\"\nbehaviors:\n  a: {effects: [door_open]}\n"
                          "  b: {preconditions: [door_open]}\n");
    auto r = run_cli({"check", file});
    INFO(both(r));
    THEN("no warning") {
      CHECK(r.code == 0);
      CHECK(warnings_about(both(r), "door_open").empty());
    }
  }
}

SCENARIO("check of a task file alone warns of a precondition nothing in it sets, as run of it would stall",
         "[cli][check][precondition][bug]") {
  // `teamtree run task.yaml` runs a bare task file on one robot in an empty world: b can never
  // start and the run stalls. Seen: `check task.yaml` says nothing. (Perhaps meant: a task file
  // may be used with another scenario's world; then the docs should say so.)
  temp_dir dir;
  GIVEN("a task file whose precondition nothing in it sets") {
    auto file =
        dir.write("task_never.yaml",
                  "task: t\ntree: \"a THEN b\"\nbehaviors:\n  a: {}\n  b: {preconditions: [door_open]}\n");
    auto r = run_cli({"check", file});
    INFO(both(r));
    THEN("a warning names b and door_open") {
      CHECK(r.code == 0);
      CHECK_FALSE(warnings_about(both(r), "door_open").empty());
    }
  }
}
