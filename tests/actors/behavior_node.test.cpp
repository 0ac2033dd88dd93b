// One behavior node actor (actors/src/behavior_node.cpp), alone, on the deterministic
// scheduler: its parent, its robot and the world are probes. It tells its robot (the arbiter)
// what it may do, takes in its peer copies' reports (docs/semantics.md §4) and tells its parent
// the team view (§2). What a success waits for (answers, holds, contested claims) is
// behavior_answers.test.cpp.

#include "behavior_steps.hpp"

using namespace teamtree::testing::actors;

SCENARIO("behavior_node/an activation tells the robot that the leaf may start", "[actors][behavior]") {
  GIVEN("leaf a of a THEN b") {
    node_fixture f("a THEN b", leaf, 2);
    WHEN("it receives (1, enabled)") {
      f.tell(activation_msg{1.0, true});
      THEN("the robot hears: level 1, enabled, inactive, idle; nothing starts by itself") {
        REQUIRE(f.robot().count<leaf_msg>() == 1);
        auto m = f.robot().of<leaf_msg>()[0];
        CHECK(m.node == leaf);
        CHECK(m.level == Approx(1.0));
        CHECK(m.enabled);
        CHECK(m.status == node_status::inactive);
        CHECK(m.phase == ta::leaf_phase::idle);
        CHECK_FALSE(m.claims);
        CHECK(f.world().got.empty());
      }
    }
  }
}

SCENARIO("behavior_node/a teammate's claim and completion reach the parent and the robot",
         "[actors][behavior][peers]") {
  GIVEN("leaf a of a THEN b, enabled") {
    node_fixture f("a THEN b", leaf, 2);
    f.tell(activation_msg{1.0, true});
    WHEN("robot 1 reports it runs a") {
      f.tell(from_teammate(node_status::active));
      THEN("the parent sees a active elsewhere, the robot sees robot 1's claim") {
        auto up = f.node(0).of<status_msg>();
        REQUIRE_FALSE(up.empty());
        CHECK(up.back().active_elsewhere);
        CHECK(up.back().status == node_status::inactive);
        auto l = f.robot().of<leaf_msg>().back();
        CHECK(l.claims);
        CHECK(l.claim_robot == 1);
      }
      AND_WHEN("robot 1 reports a DONE") {
        f.tell(from_teammate(node_status::done));
        THEN("the leaf adopts it: DONE to its parent, with no work left, and traced as done") {
          auto up = f.node(0).of<status_msg>().back();
          CHECK(up.status == node_status::done);
          CHECK(up.remaining == 0);
          CHECK_FALSE(up.held_here);  // done elsewhere: it holds nothing here
          CHECK(f.robot().of<leaf_msg>().back().status == node_status::done);
          CHECK(traced(f, "done"));
        }
      }
    }
  }
}

SCENARIO("behavior_node/a malformed peer report is dropped", "[actors][behavior][peers]") {
  GIVEN("leaf a of a THEN b, enabled, in a team of two") {
    node_fixture f("a THEN b", leaf, 2);
    f.tell(activation_msg{1.0, true});
    const auto up = f.node(0).got.size(), told = f.robot().got.size();
    WHEN("a report from robot #7, or about another node, arrives") {
      auto stranger = from_teammate(node_status::done);
      stranger.robot = 7;
      f.tell(stranger);
      auto elsewhere = from_teammate(node_status::done);
      elsewhere.node = 2;
      f.tell(elsewhere);
      THEN("nothing changes: neither the parent nor the robot hears anything") {
        CHECK(f.node(0).got.size() == up);
        CHECK(f.robot().got.size() == told);
      }
    }
  }
}

SCENARIO("behavior_node/a running leaf keeps running on a withdrawal older than its start",
         "[actors][behavior][race]") {
  // docs/semantics.md §3: the parent chose the withdrawal before it knew the leaf had started;
  // its answer to the start follows, and that one counts.
  GIVEN("leaf a of a OR b, started") {
    node_fixture f("a OR b", leaf, 2);
    f.tell(activation_msg{1.0, true});
    start_leaf(f);
    auto up = f.node(0).of<status_msg>();
    REQUIRE_FALSE(up.empty());
    REQUIRE(up.back().active_here);
    const auto start = up.back().seq;
    auto aborted = [&] { return traced(f, "abort"); };
    WHEN("a withdrawal stamped before the start arrives") {
      f.tell(activation_msg{0, false, start - 1});
      THEN("it keeps running") {
        CHECK_FALSE(aborted());
        CHECK(f.node(0).of<status_msg>().back().active_here);
        CHECK(f.robot().of<leaf_msg>().back().level == Approx(1.0));
      }
      AND_WHEN("the parent's answer to the start withdraws it too") {
        f.tell(activation_msg{0, false, start});
        THEN("it aborts") {
          CHECK(aborted());
          CHECK_FALSE(f.node(0).of<status_msg>().back().active_here);
        }
      }
      AND_WHEN("the parent's answer keeps it") {
        f.tell(activation_msg{1.0, true, start});
        THEN("it runs on") {
          CHECK_FALSE(aborted());
        }
      }
      AND_WHEN("the run ends otherwise first") {
        f.tell(ta::abort_msg{leaf, "test"});
        THEN("the held withdrawal applies: the robot sees level 0") {
          CHECK(f.robot().of<leaf_msg>().back().level == Approx(0));
        }
      }
    }
    WHEN("a withdrawal that knew the start arrives") {
      f.tell(activation_msg{0, false, start});
      THEN("it aborts at once") {
        CHECK(aborted());
      }
    }
  }
}

SCENARIO("behavior_node/while meeting the team a start waits for the state of every teammate linked",
         "[actors][behavior][peers][join]") {
  // docs/semantics.md §8: a robot that restarts learns what it finished before from its
  // teammates' state, which its links bring after its first decision may have been made.
  GIVEN("leaf a of a THEN b, in a team of three processes, told to await robots 1 and 2") {
    node_fixture f("a THEN b", leaf, 3);
    auto [copy1, box1] = f.probe();
    auto [copy2, box2] = f.probe();
    f.tell(ta::peer_link_msg{1, copy1, true});
    f.tell(ta::peer_link_msg{2, copy2, true});
    auto idle = from_teammate(node_status::inactive);
    idle.robot = 2;
    idle.sync = true;
    WHEN("robot 2's whole state came already, then the wait, an activation and a start order") {
      f.tell(idle);
      f.tell(ta::await_state_msg{{1, 2}});
      f.tell(activation_msg{1.0, true});
      start_leaf(f);
      THEN("nothing starts while robot 1's state is missing") {
        CHECK_FALSE(traced(f, "start"));
      }
      AND_WHEN("robot 1's state says it finished the leaf") {
        auto done = from_teammate(node_status::done);
        done.sync = true;
        f.tell(done);
        THEN("the leaf is done by a teammate and the order is refused: nothing started") {
          CHECK_FALSE(traced(f, "start"));
          CHECK(traced(f, "done"));
          CHECK(f.node(0).of<status_msg>().back().status == node_status::done);
        }
      }
      AND_WHEN("robot 1's state says nothing is done or held there") {
        auto nothing = from_teammate(node_status::inactive);
        nothing.sync = true;
        f.tell(nothing);
        THEN("the order held back is carried out") {
          CHECK(traced(f, "start"));
        }
      }
      AND_WHEN("robot 1's state never comes and the robot's deadline passes") {
        f.tell(ta::quarantine_over_msg{true});
        THEN("the order is carried out without it") {
          CHECK(traced(f, "start"));
        }
      }
      AND_WHEN("the robot stops the held order instead") {
        f.tell(ta::abort_msg{leaf, "robot stopping"});
        auto nothing = from_teammate(node_status::inactive);
        nothing.sync = true;
        f.tell(nothing);
        THEN("it is not carried out later") {
          CHECK_FALSE(traced(f, "start"));
        }
      }
    }
  }
  GIVEN("leaf a of a THEN b, told to await nobody (the robot met nobody)") {
    node_fixture f("a THEN b", leaf, 3);
    f.tell(ta::await_state_msg{{}});
    f.tell(activation_msg{1.0, true});
    start_leaf(f);
    THEN("the start order is carried out at once") {
      CHECK(traced(f, "start"));
    }
  }
}

SCENARIO("behavior_node/a lost teammate's DONE is written to the world for its restart",
         "[actors][behavior][peers][world]") {
  // Its own word to the world may have died with it; the world alone can tell a restart after
  // the team has left what the robot finished before.
  GIVEN("leaf a of a THEN b, across processes, that adopted robot 1's DONE") {
    node_fixture f("a THEN b", leaf, 3);
    auto [copy1, box1] = f.probe();
    f.tell(ta::peer_link_msg{1, copy1, false});
    f.tell(from_teammate(node_status::done));
    REQUIRE(traced(f, "done"));
    auto marks = [&] {
      std::vector<std::string> out;
      for (const auto& m : f.world().of<ta::world_set_msg>())
        if (m.value) out.push_back(m.predicate);
      return out;
    };
    WHEN("robot 2 is lost") {
      f.tell(ta::peer_lost_msg{2, false});
      THEN("nothing is written") {
        CHECK(marks().empty());
      }
    }
    WHEN("robot 1 leaves, done") {
      f.tell(ta::peer_lost_msg{1, true});
      THEN("nothing is written: it wrote its own before it left") {
        CHECK(marks().empty());
      }
    }
    WHEN("robot 1 is lost") {
      f.tell(ta::peer_lost_msg{1, false});
      THEN("the world is told that robot 1 finished it") {
        CHECK(marks() == std::vector<std::string>{ta::done_mark(leaf, 1)});
      }
    }
  }
}
