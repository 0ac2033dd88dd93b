// One goal node actor (actors/src/goal_node.cpp), alone, on the deterministic scheduler: its
// children and its robot are probes. It applies its rule (docs/semantics.md §3) to its input
// and its children's statuses and sends each child what changed, and reports upward (§2).

#include <catch2/catch.hpp>

#include "node_fixture.hpp"

using namespace teamtree::testing::actors;
using ta::activation_msg;
using ta::status_msg;
using tt::node_status;

namespace {

bool same(const activation_msg& m, double level, bool enabled) {
  return m.level == Approx(level) && m.enabled == enabled;
}

status_msg child_status(int slot, node_status s, bool active_here = false, bool active_elsewhere = false) {
  status_msg m;
  m.slot = slot;
  m.status = s;
  m.active_here = active_here;
  m.active_elsewhere = active_elsewhere;
  return m;
}

// A teammate's OR copy says it works on `alternative` (-1: none), chosen at `since`.
ta::peer_msg choice_msg(int robot, int alternative, double since) {
  ta::peer_msg m;
  m.node = 0;
  m.robot = robot;
  m.status = alternative >= 0 ? node_status::active : node_status::inactive;
  m.choice = alternative;
  m.since = since;
  return m;
}

// Child `slot` reports that it started here, its report numbered `seq`.
status_msg child_started(int slot, std::uint32_t seq) {
  auto m = child_status(slot, node_status::active, true);
  m.seq = seq;
  return m;
}

}  // namespace

SCENARIO("goal_node/a THEN activates its first step and shows the next one a·d, not enabled",
         "[actors][goal]") {
  GIVEN("the root of a THEN b THEN c") {
    node_fixture f("a THEN b THEN c", 0);
    WHEN("it receives (1, enabled)") {
      f.tell(activation_msg{1.0, true});
      THEN("a gets (1, enabled), b (0.5, not enabled), c nothing") {
        REQUIRE(f.node(1).count<activation_msg>() == 1);
        CHECK(same(f.node(1).of<activation_msg>()[0], 1.0, true));
        REQUIRE(f.node(2).count<activation_msg>() == 1);
        CHECK(same(f.node(2).of<activation_msg>()[0], 0.5, false));
        CHECK(f.node(3).count<activation_msg>() == 0);
      }
      AND_WHEN("a reports DONE") {
        f.tell(child_status(0, node_status::done));
        THEN(
            "a, DONE, is sent nothing more; b gets (1, enabled), c (0.5, not enabled); the robot hears "
            "nothing yet") {
          CHECK(f.node(1).count<activation_msg>() == 1);  // its 0 would change nothing there
          CHECK(same(f.node(2).of<activation_msg>().back(), 1.0, true));
          REQUIRE(f.node(3).count<activation_msg>() == 1);
          CHECK(same(f.node(3).of<activation_msg>()[0], 0.5, false));
          CHECK(f.robot().count<status_msg>() == 0);
        }
      }
    }
  }
}

SCENARIO("goal_node/the tree's rules are what it applies", "[actors][goal][rules]") {
  GIVEN("the root of a THEN b THEN c with d = 0.25 and lookahead 2") {
    tt::rule_params rules;
    rules.decay = 0.25;
    rules.lookahead = 2;
    node_fixture f("a THEN b THEN c", 0, 1, rules);
    WHEN("it receives (1, enabled)") {
      f.tell(activation_msg{1.0, true});
      THEN("b sees 0.25 and c 0.0625, neither enabled") {
        CHECK(same(f.node(2).of<activation_msg>().at(0), 0.25, false));
        CHECK(same(f.node(3).of<activation_msg>().at(0), 0.0625, false));
      }
    }
  }
  GIVEN("the root of a THEN b with lookahead 0") {
    tt::rule_params rules;
    rules.lookahead = 0;
    node_fixture f("a THEN b", 0, 1, rules);
    f.tell(activation_msg{1.0, true});
    THEN("b hears nothing until a is done") {
      CHECK(f.node(2).count<activation_msg>() == 0);
      f.tell(child_status(0, node_status::done));
      CHECK(same(f.node(2).of<activation_msg>().at(0), 1.0, true));
    }
  }
}

SCENARIO("goal_node/an AND boosts the child active on this robot", "[actors][goal]") {
  GIVEN("the root of a AND b, activated (0.8, enabled)") {
    node_fixture f("a AND b", 0);
    f.tell(activation_msg{0.8, true});
    CHECK(same(f.node(1).of<activation_msg>().back(), 0.8, true));
    CHECK(same(f.node(2).of<activation_msg>().back(), 0.8, true));
    WHEN("b reports that it runs here") {
      f.tell(child_status(1, node_status::active, true));
      THEN("b gets 0.8·(1 + β) = 1.2; a, unchanged, hears nothing new") {
        CHECK(same(f.node(2).of<activation_msg>().back(), 1.2, true));
        CHECK(f.node(1).count<activation_msg>() == 1);
      }
    }
  }
}

SCENARIO("goal_node/an OR gives all to the child a teammate took", "[actors][goal]") {
  GIVEN("the root of a OR b, activated (1, enabled)") {
    node_fixture f("a OR b", 0);
    f.tell(activation_msg{1.0, true});
    WHEN("b reports that a teammate runs it") {
      f.tell(child_status(1, node_status::inactive, false, true));
      THEN("a gets 0, b (1, enabled)") {
        CHECK(same(f.node(1).of<activation_msg>().back(), 0, false));
        CHECK(same(f.node(2).of<activation_msg>().back(), 1.0, true));
      }
    }
  }
}

SCENARIO("goal_node/a root tells its robot only that the task ended", "[actors][goal]") {
  GIVEN("the root of a AND b") {
    node_fixture f("a AND b", 0);
    f.tell(activation_msg{1.0, true});
    WHEN("a becomes active, then done") {
      f.tell(child_status(0, node_status::active, true));
      f.tell(child_status(0, node_status::done));
      THEN("the robot hears nothing") {
        CHECK(f.robot().count<status_msg>() == 0);
      }
      AND_WHEN("b fails") {
        f.tell(child_status(1, node_status::failed));
        THEN("the robot hears FAILED once, with the path of failing nodes") {
          REQUIRE(f.robot().count<status_msg>() == 1);
          auto m = f.robot().of<status_msg>()[0];
          CHECK(m.status == node_status::failed);
          CHECK_THAT(m.fail_path, Catch::StartsWith("AND@0(0)"));
          CHECK(same(f.node(2).of<activation_msg>().back(), 0, false));
        }
      }
    }
  }
}

SCENARIO("goal_node/a withdrawal sent before a child's start was known is said again, stamped with the start",
         "[actors][goal][race]") {
  // docs/semantics.md §3: an OR copy that hears a teammate's claim on its second alternative
  // before its own first alternative reports its start withdraws the first alternative with a
  // stale view. The start's report then brings the verdict of both claims, stamped with it.
  GIVEN("the root of a OR b, activated") {
    node_fixture f("a OR b", 0);
    f.tell(activation_msg{1.0, true});
    WHEN("b is claimed elsewhere before a reports its start here") {
      auto b = child_status(1, node_status::inactive, false, true);
      b.seq = 1;
      f.tell(b);
      REQUIRE(same(f.node(1).of<activation_msg>().back(), 0, false));
      CHECK(f.node(1).of<activation_msg>().back().seen == 0);
      auto a = child_started(0, 1);
      f.tell(a);
      THEN("a gets the activation back, stamped with its start; b is withdrawn") {
        auto last = f.node(1).of<activation_msg>().back();
        CHECK(same(last, 1.0, true));
        CHECK(last.seen == 1);
        CHECK(same(f.node(2).of<activation_msg>().back(), 0, false));
      }
    }
    WHEN("a is claimed elsewhere before b reports its start here") {
      auto a = child_status(0, node_status::inactive, false, true);
      a.seq = 1;
      f.tell(a);
      REQUIRE(same(f.node(2).of<activation_msg>().back(), 0, false));
      const auto withdrawals = f.node(2).count<activation_msg>();
      auto b = child_started(1, 1);
      f.tell(b);
      THEN("b's withdrawal stands and is said again, stamped with b's start") {
        REQUIRE(f.node(2).count<activation_msg>() == withdrawals + 1);
        auto last = f.node(2).of<activation_msg>().back();
        CHECK(same(last, 0, false));
        CHECK(last.seen == 1);
        AND_WHEN("b reports again, still active") {
          auto again = b;
          again.seq = 2;
          again.active_elsewhere = true;
          f.tell(again);
          THEN("the withdrawal is said once more, for the report it did not know") {
            CHECK(f.node(2).count<activation_msg>() == withdrawals + 2);
            CHECK(f.node(2).of<activation_msg>().back().seen == 2);
          }
        }
      }
    }
  }
}

SCENARIO("goal_node/a goal under a goal keeps running on a withdrawal older than its start",
         "[actors][goal][race]") {
  GIVEN("goal (a THEN b) of (a THEN b) OR c, activated, with a running here") {
    node_fixture f("(a THEN b) OR c", 1);
    f.tell(activation_msg{1.0, true});
    auto a = child_started(0, 1);
    f.tell(a);
    auto up = f.node(0).of<status_msg>();
    REQUIRE_FALSE(up.empty());
    REQUIRE(up.back().active_here);
    const auto start = up.back().seq;
    const auto to_a = f.node(2).count<activation_msg>();
    WHEN("its parent withdraws it with a view older than that report") {
      f.tell(activation_msg{0, false, start - 1});
      THEN("a is not withdrawn") {
        CHECK(f.node(2).count<activation_msg>() == to_a);
      }
      AND_WHEN("the parent says it again, knowing the start") {
        f.tell(activation_msg{0, false, start});
        THEN("a is withdrawn") {
          CHECK(same(f.node(2).of<activation_msg>().back(), 0, false));
        }
      }
      AND_WHEN("a stops by itself meanwhile") {
        f.tell(child_status(0, node_status::inactive));
        THEN("the held withdrawal applies: a gets 0") {
          CHECK(same(f.node(2).of<activation_msg>().back(), 0, false));
        }
      }
    }
  }
}

SCENARIO("goal_node/with the real clock a child's start is answered once the goal above knows it",
         "[actors][goal][race]") {
  // docs/semantics.md §3, "A start the parent has not seen": a run completes once its parent
  // has answered its start; a parent whose verdict is unchanged says it again, stamped with the
  // start. A goal under a goal answers once its own parent has answered a report sent after the
  // start (its own start, or an ask): the goal above may know better (an OR, of a sibling taken).
  GIVEN("the root of a OR b, activated") {
    node_fixture f("a OR b", 0);
    f.tell(activation_msg{1.0, true});
    const auto to_a = f.node(1).count<activation_msg>();
    WHEN("a reports its start") {
      auto a = child_started(0, 1);
      f.tell(a);
      THEN("a gets (1, enabled) again, stamped with its start") {
        REQUIRE(f.node(1).count<activation_msg>() == to_a + 1);
        auto last = f.node(1).of<activation_msg>().back();
        CHECK(same(last, 1.0, true));
        CHECK(last.seen == 1);
      }
      AND_WHEN("a reports again, still active (its remaining work)") {
        auto again = a;
        again.seq = 2;
        again.remaining = 0.5;
        f.tell(again);
        THEN("that is no start: nothing more is said to a") {
          CHECK(f.node(1).count<activation_msg>() == to_a + 1);
        }
      }
    }
  }
  GIVEN("goal (a THEN b) of (a THEN b) OR c, activated") {
    node_fixture f("(a THEN b) OR c", 1);
    f.tell(activation_msg{1.0, true});
    const auto to_a = f.node(2).count<activation_msg>();
    WHEN("a reports its start") {
      auto a = child_started(0, 1);
      f.tell(a);
      auto up = f.node(0).of<status_msg>();
      REQUIRE_FALSE(up.empty());
      REQUIRE(up.back().active_here);
      const auto start = up.back().seq;
      THEN("the goal, itself just started, does not answer yet") {
        CHECK(f.node(2).count<activation_msg>() == to_a);
      }
      AND_WHEN("the OR answers the goal's start, keeping it") {
        f.tell(activation_msg{1.0, true, start});
        THEN("a gets its answer, stamped with its start") {
          REQUIRE(f.node(2).count<activation_msg>() == to_a + 1);
          CHECK(same(f.node(2).of<activation_msg>().back(), 1.0, true));
          CHECK(f.node(2).of<activation_msg>().back().seen == 1);
        }
        AND_WHEN("a ends here and b starts, the goal active here all along") {
          auto a_done = child_status(0, node_status::done);
          a_done.seq = 2;
          a_done.held_here = true;  // done while it ran here (task/between_steps.hpp)
          f.tell(a_done);
          auto b = child_started(1, 1);
          f.tell(b);
          auto asked = f.node(0).of<status_msg>().back();
          THEN("the goal asks the OR (it may know better now); b waits for that answer") {
            CHECK(asked.asks);
            CHECK(asked.active_here);
            for (const auto& m : f.node(3).of<activation_msg>()) CHECK(m.seen < 1);
          }
          AND_WHEN("the OR answers the ask, keeping it") {
            f.tell(activation_msg{1.0, true, asked.seq});
            THEN("b gets its answer, stamped with its start") {
              CHECK(f.node(3).of<activation_msg>().back().seen == 1);
              CHECK(same(f.node(3).of<activation_msg>().back(), 1.0, true));
            }
          }
          AND_WHEN("the OR answers with a withdrawal (it is DONE through a teammate)") {
            f.tell(activation_msg{0, false, asked.seq});
            THEN("b is withdrawn, stamped with its start") {
              CHECK(same(f.node(3).of<activation_msg>().back(), 0, false));
              CHECK(f.node(3).of<activation_msg>().back().seen == 1);
            }
          }
        }
      }
      AND_WHEN("the OR answers with a withdrawal (c was taken first)") {
        f.tell(activation_msg{0, false, start});
        THEN("a is withdrawn, stamped with its start") {
          CHECK(same(f.node(2).of<activation_msg>().back(), 0, false));
          CHECK(f.node(2).of<activation_msg>().back().seen == 1);
        }
      }
    }
  }
}

SCENARIO("goal_node/a live activation a goal takes back for a crossing start is no answer to it",
         "[actors][goal][race]") {
  // A goal that held a withdrawal when a child's start came takes its last live activation back
  // (stale_withdrawal.hpp); what it sends then must not count as the answer to that start: the
  // goal above withdrew us, maybe for good (an OR DONE through another alternative).
  GIVEN("goal (a THEN b) of (a THEN b) OR c, activated, then withdrawn by the OR") {
    node_fixture f("(a THEN b) OR c", 1);
    f.tell(activation_msg{1.0, true});
    f.tell(activation_msg{0, false});
    REQUIRE(same(f.node(2).of<activation_msg>().back(), 0, false));
    WHEN("a reports a start that crossed the withdrawal") {
      auto a = child_started(0, 1);
      f.tell(a);
      THEN("a gets the live activation back, stamped before its start") {
        auto last = f.node(2).of<activation_msg>().back();
        CHECK(same(last, 1.0, true));
        CHECK(last.seen < 1);
      }
      AND_WHEN("the OR answers our start with its withdrawal") {
        auto up = f.node(0).of<status_msg>().back();
        REQUIRE(up.active_here);
        f.tell(activation_msg{0, false, up.seq});
        THEN("a is withdrawn, stamped with its start") {
          auto last = f.node(2).of<activation_msg>().back();
          CHECK(same(last, 0, false));
          CHECK(last.seen == 1);
        }
      }
    }
  }
}

SCENARIO("goal_node/an OR in a team tells its choice and holds the alternative it keeps until it is safe",
         "[actors][goal][or][choices]") {
  // docs/semantics.md §5, "Two alternatives at once": two robots on two alternatives, each
  // unaware, both completed on a loaded machine. An OR copy tells its choice and answers its
  // teammates' (one pair of actors, in order); the alternative it keeps holds its completion
  // until every teammate has answered and none works on a later alternative.
  auto choice_of = [](const ta::peer_msg& m) { return m.status == node_status::active ? m.choice : -1; };
  GIVEN("the root of a OR b, robot 0 of three in one process (robots 1 and 2: probes), activated") {
    node_fixture f("a OR b", 0, 3, {}, teammates::this_process);
    f.tell(activation_msg{1.0, true});
    CHECK(f.copy(1).got.empty());  // nothing chosen: nothing told
    WHEN("a reports its start") {
      auto a = child_started(0, 1);
      f.tell(a);
      REQUIRE(f.copy(1).count<ta::peer_msg>() == 1);
      auto told = f.copy(1).of<ta::peer_msg>().back();
      const double number = told.since;
      THEN("both teammates hear that we work on a; a's answer says: hold") {
        CHECK(choice_of(told) == 0);
        CHECK(choice_of(f.copy(2).of<ta::peer_msg>().back()) == 0);
        auto last = f.node(1).of<activation_msg>().back();
        CHECK(same(last, 1.0, true));
        CHECK(last.seen == 1);
        CHECK(last.hold);
      }
      AND_WHEN("robot 1 answers") {
        f.tell(ta::peer_ack_msg{0, 1, number});
        THEN("a is still held") {
          CHECK(f.node(1).of<activation_msg>().back().hold);
        }
        AND_WHEN("robot 2 answers") {
          f.tell(ta::peer_ack_msg{0, 2, number});
          THEN("a may complete") {
            CHECK_FALSE(f.node(1).of<activation_msg>().back().hold);
            CHECK(same(f.node(1).of<activation_msg>().back(), 1.0, true));
          }
        }
        AND_WHEN("robot 2 answers a choice of ours it did not hear last") {
          f.tell(ta::peer_ack_msg{0, 2, number - 1});
          THEN("a is still held") {
            CHECK(f.node(1).of<activation_msg>().back().hold);
          }
        }
      }
      AND_WHEN("robot 2 says it works on b (it chose before it read ours), then both answer") {
        f.tell(choice_msg(2, 1, 4));
        f.tell(ta::peer_ack_msg{0, 1, number});
        f.tell(ta::peer_ack_msg{0, 2, number});
        THEN("its choice is answered; we keep a (the lower id), held while robot 2 is on b") {
          REQUIRE(f.copy(2).count<ta::peer_ack_msg>() == 1);
          CHECK(f.copy(2).of<ta::peer_ack_msg>()[0].since == 4);
          CHECK(f.copy(2).of<ta::peer_ack_msg>()[0].robot == 0);
          CHECK(f.copy(1).count<ta::peer_ack_msg>() == 0);
          CHECK(same(f.node(1).of<activation_msg>().back(), 1.0, true));
          CHECK(f.node(1).of<activation_msg>().back().hold);
          CHECK(same(f.node(2).of<activation_msg>().back(), 0, false));
        }
        AND_WHEN("robot 2 withdraws (its OR read ours)") {
          f.tell(choice_msg(2, -1, 5));
          THEN("a may complete") {
            CHECK_FALSE(f.node(1).of<activation_msg>().back().hold);
          }
        }
        AND_WHEN("robot 2 is lost") {
          f.tell(ta::peer_lost_msg{2, false});
          THEN("a may complete") {
            CHECK_FALSE(f.node(1).of<activation_msg>().back().hold);
          }
        }
      }
    }
    WHEN("robot 1 says it works on a, and b starts here (a stale start)") {
      f.tell(choice_msg(1, 0, 1));
      THEN("robot 1's choice is answered and a gets the activation; b, nothing") {
        CHECK(f.copy(1).count<ta::peer_ack_msg>() == 1);
        CHECK(same(f.node(1).of<activation_msg>().back(), 1.0, true));
        CHECK(same(f.node(2).of<activation_msg>().back(), 0, false));
      }
      AND_WHEN("b reports its start") {
        auto b = child_started(1, 1);
        f.tell(b);
        THEN("b is withdrawn, stamped with its start: robot 1 keeps a") {
          auto last = f.node(2).of<activation_msg>().back();
          CHECK(same(last, 0, false));
          CHECK(last.seen == 1);
        }
      }
    }
    WHEN("a ends DONE here") {
      auto a = child_started(0, 1);
      f.tell(a);
      auto done = child_status(0, node_status::done);
      done.seq = 2;
      f.tell(done);
      THEN("the teammates hear our DONE itself (not a withdrawal), on the path of our answers") {
        CHECK(f.copy(1).of<ta::peer_msg>().back().status == node_status::done);
        CHECK(f.copy(2).of<ta::peer_msg>().back().status == node_status::done);
      }
    }
    WHEN("a runs here and robot 1's OR says it is DONE (it completed b)") {
      auto a = child_started(0, 1);
      f.tell(a);
      auto done = choice_msg(1, -1, 2);
      done.status = node_status::done;
      f.tell(done);
      THEN("ours is DONE too: a is withdrawn before its leaves' DONE has come") {
        CHECK(same(f.node(1).of<activation_msg>().back(), 0, false));
      }
    }
    WHEN("a teammate's choice is nonsense (an alternative out of range)") {
      f.tell(choice_msg(1, 7, 1));
      THEN("it counts as no choice: not answered, nobody withdrawn") {
        CHECK(f.copy(1).count<ta::peer_ack_msg>() == 0);
        CHECK(f.node(1).of<activation_msg>().back().level > 0);
      }
    }
  }
  GIVEN("the root of a OR b, a robot alone") {
    node_fixture f("a OR b", 0);
    f.tell(activation_msg{1.0, true});
    auto a = child_started(0, 1);
    f.tell(a);
    THEN("nothing is held") {
      CHECK_FALSE(f.node(1).of<activation_msg>().back().hold);
    }
  }
}

SCENARIO("goal_node/a hold from above is passed down", "[actors][goal][or][choices]") {
  GIVEN("goal (a THEN b) of (a THEN b) OR c, activated, held") {
    node_fixture f("(a THEN b) OR c", 1);
    activation_msg held{1.0, true};
    held.hold = true;
    f.tell(held);
    THEN("a is held too") {
      CHECK(f.node(2).of<activation_msg>().back().hold);
    }
    AND_WHEN("the hold ends") {
      f.tell(activation_msg{1.0, true});
      THEN("a hears it") {
        CHECK_FALSE(f.node(2).of<activation_msg>().back().hold);
      }
    }
  }
}

SCENARIO("goal_node/a shared goal stays active here between its steps until its robot lets go",
         "[actors][goal][between]") {
  GIVEN("goal (a THEN b THEN c) of (a THEN b THEN c) AND d, activated, with a running here") {
    node_fixture f("(a THEN b THEN c) AND d", 1);
    f.tell(activation_msg{1.0, true});
    f.tell(child_status(0, node_status::active, true));
    REQUIRE(f.node(0).of<status_msg>().back().active_here);
    const auto reports = f.node(0).count<status_msg>();
    auto done_here = [](int slot) {
      auto m = child_status(slot, node_status::done);
      m.held_here = true;
      return m;
    };
    WHEN("a ends DONE here") {
      f.tell(done_here(0));
      THEN("the goal stays active here and tells its parent nothing; b is enabled") {
        CHECK(f.node(0).count<status_msg>() == reports);
        CHECK(same(f.node(3).of<activation_msg>().back(), 1.0, true));
      }
      AND_WHEN("b starts here") {
        f.tell(child_status(1, node_status::active, true));
        THEN("still nothing to tell") {
          CHECK(f.node(0).count<status_msg>() == reports);
        }
        AND_WHEN("the robot lets go (it went elsewhere): nothing, b runs here") {
          f.tell(ta::let_go_msg{1});
          CHECK(f.node(0).count<status_msg>() == reports);
        }
        AND_WHEN("b's start is refused after it superseded a's hold") {
          f.tell(child_status(1, node_status::inactive));
          THEN("the goal is no longer active here") {
            CHECK_FALSE(f.node(0).of<status_msg>().back().active_here);
          }
        }
      }
      AND_WHEN("the robot lets go") {
        f.tell(ta::let_go_msg{1});
        THEN("the goal tells its parent that it is not active here any more") {
          REQUIRE(f.node(0).count<status_msg>() == reports + 1);
          CHECK_FALSE(f.node(0).of<status_msg>().back().active_here);
          CHECK(f.node(0).of<status_msg>().back().status == node_status::inactive);
        }
      }
    }
    WHEN("a becomes DONE at a teammate") {
      f.tell(child_status(0, node_status::done));
      THEN("nothing holds the goal: its parent hears it is not active here") {
        CHECK_FALSE(f.node(0).of<status_msg>().back().active_here);
      }
    }
    WHEN("all three end DONE here, one after the other") {
      f.tell(done_here(0));
      f.tell(child_status(1, node_status::active, true));
      f.tell(done_here(1));
      f.tell(child_status(2, node_status::active, true));
      f.tell(done_here(2));
      THEN("the goal reports DONE once, held: the AND above stays active here") {
        REQUIRE(f.node(0).count<status_msg>() == reports + 1);
        CHECK(f.node(0).of<status_msg>().back().status == node_status::done);
        CHECK(f.node(0).of<status_msg>().back().held_here);
      }
      AND_WHEN("the robot lets go of the DONE goal") {
        f.tell(ta::let_go_msg{1});
        THEN("nothing changes: its parent lets go of it by itself") {
          CHECK(f.node(0).count<status_msg>() == reports + 1);
        }
      }
    }
  }
  GIVEN("goal ((a THEN b) THEN c) of ((a THEN b) THEN c) AND d, with (a THEN b) active here") {
    node_fixture f("((a THEN b) THEN c) AND d", 1);
    f.tell(activation_msg{1.0, true});
    f.tell(child_status(0, node_status::active, true));
    WHEN("the robot lets go") {
      f.tell(ta::let_go_msg{1});
      THEN("it passes that on to (a THEN b), which may hold a step below") {
        CHECK(f.node(2).count<ta::let_go_msg>() == 1);
        CHECK(f.node(5).count<ta::let_go_msg>() == 0);  // c: a leaf, inactive
      }
    }
  }
}
