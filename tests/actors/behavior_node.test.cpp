// One behavior node actor (actors/src/behavior_node.cpp), alone, on the deterministic
// scheduler: its parent, its robot and the world are probes. It tells its robot (the arbiter)
// what it may do, takes in its peer copies' reports (docs/semantics.md §4) and tells its parent
// the team view (§2).

#include <algorithm>
#include <catch2/catch.hpp>

#include "node_fixture.hpp"

using namespace teamtree::testing::actors;
using ta::activation_msg;
using ta::leaf_msg;
using ta::peer_msg;
using ta::status_msg;
using tt::node_status;

namespace {

// Leaf a (node 1) of the THEN at the root (node 0), robot 0 of a team of two.
constexpr tt::node_index leaf = 1;

peer_msg from_teammate(node_status s) {
  peer_msg m;
  m.node = leaf;
  m.robot = 1;
  m.status = s;
  m.score = 1;
  return m;
}

// The number of the leaf's last report to its parent, which says it is active here.
std::uint32_t start_report(node_fixture& f) {
  auto up = f.node(0).of<status_msg>();
  return !up.empty() && up.back().active_here ? up.back().seq : 0;
}

enum class parent { answers, silent };

// Starts the leaf, as its robot would; its parent answers the start as a goal does with the
// real clock (docs/semantics.md §3, "A start the parent has not seen"): with the activation it
// gave it, (1, enabled), stamped with the start's report.
void start_leaf(node_fixture& f, parent p = parent::answers) {
  ta::start_msg go;
  go.node = leaf;
  go.order = 1;
  f.tell(go);
  if (auto seq = start_report(f); p == parent::answers && seq > 0) f.tell(activation_msg{1.0, true, seq});
}

// Whether the leaf's trace has `event`.
bool traced(node_fixture& f, const std::string& event) {
  auto trace = f.env().log().sorted();
  return std::any_of(trace.begin(), trace.end(),
                     [&](const auto& e) { return e.node == leaf && e.event == event; });
}

// A success that waits: not DONE, and still working for the robot.
void check_success_waits(node_fixture& f) {
  CHECK_FALSE(traced(f, "end"));
  CHECK(f.node(0).of<status_msg>().back().status != node_status::done);
  CHECK(f.robot().of<leaf_msg>().back().phase == ta::leaf_phase::working);
}

// A teammate's copy got one answer from us (robot 0) to its claim begun at `since`.
void check_answered_once(inbox& copy, double since) {
  auto answers = copy.of<ta::peer_ack_msg>();
  REQUIRE(answers.size() == 1);
  CHECK(answers[0].node == leaf);
  CHECK(answers[0].robot == 0);
  CHECK(answers[0].since == since);
}

// Fires the run's timers (its behavior's, a confirm wait's) until none is left.
void run_out_timers(node_fixture& f) {
  for (int i = 0; i < 10 && f.fire_timers() > 0;) ++i;
}

}  // namespace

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

SCENARIO("behavior_node/with the real clock a run completes once its parent has answered its start",
         "[actors][behavior][race]") {
  // On a loaded machine a goal runs late: its robot may start an OR's second alternative from
  // a view the OR has yet to correct (the first one started, or ended, moments ago). The OR
  // reads the start after that news; its answer says whether the run counts.
  GIVEN("leaf a of a OR b, started, and its parent silent so far") {
    node_fixture f("a OR b", leaf, 2);
    f.tell(activation_msg{1.0, true});
    start_leaf(f, parent::silent);
    const auto start = start_report(f);
    REQUIRE(start > 0);
    auto has = [&](const char* event) { return traced(f, event); };
    WHEN("its behavior succeeds") {
      run_out_timers(f);
      THEN("the success waits: not DONE, still working for the robot") {
        check_success_waits(f);
      }
      AND_WHEN("an activation stamped before the start comes (a level the parent chose earlier)") {
        f.tell(activation_msg{0.8, true, start - 1});
        THEN("it still waits") {
          CHECK_FALSE(has("end"));
        }
      }
      AND_WHEN("the parent answers the start, keeping it") {
        f.tell(activation_msg{1.0, true, start});
        THEN("the success counts") {
          CHECK(has("end"));
          CHECK(f.node(0).of<status_msg>().back().status == node_status::done);
        }
      }
      AND_WHEN("the parent answers with a withdrawal (it had another alternative already)") {
        f.tell(activation_msg{0, false, start});
        THEN("the run aborts and never counts") {
          CHECK(has("abort"));
          CHECK_FALSE(has("end"));
          CHECK(f.node(0).of<status_msg>().back().status == node_status::inactive);
        }
      }
    }
    WHEN("the parent answers before the behavior succeeds") {
      f.tell(activation_msg{1.0, true, start});
      run_out_timers(f);
      THEN("the success counts at once") {
        CHECK(has("end"));
      }
    }
  }
}

SCENARIO("behavior_node/a run held by an OR above completes once the hold ends", "[actors][behavior][or]") {
  // docs/semantics.md §5, "Two alternatives at once": the OR keeps this alternative but a
  // teammate may still complete another one it took unaware, until the OR says otherwise.
  GIVEN("leaf a of a OR b, started and answered with a hold") {
    node_fixture f("a OR b", leaf, 2);
    f.tell(activation_msg{1.0, true});
    start_leaf(f, parent::silent);
    activation_msg held{1.0, true, start_report(f)};
    held.hold = true;
    f.tell(held);
    auto has = [&](const char* event) { return traced(f, event); };
    WHEN("its behavior succeeds") {
      run_out_timers(f);
      THEN("the success waits") {
        check_success_waits(f);
      }
      AND_WHEN("the hold ends") {
        f.tell(activation_msg{1.0, true, start_report(f)});
        THEN("the success counts") {
          CHECK(has("end"));
        }
      }
      AND_WHEN("the OR withdraws it instead (the teammate's alternative was done first)") {
        f.tell(activation_msg{0, false, start_report(f)});
        THEN("it aborts and never counts") {
          CHECK(has("abort"));
          CHECK_FALSE(has("end"));
        }
      }
    }
  }
}

SCENARIO(
    "behavior_node/in one process with the real clock a run completes once every teammate has answered its "
    "claim",
    "[actors][behavior][peers][answer]") {
  // On a loaded machine a copy in this process runs late, like one in another process: a claim
  // it made before it read ours can come after our short run has ended. Its answer follows that
  // claim (one sender, one receiver: in order).
  GIVEN("leaf a of a THEN b, robot 0 of three in one process (robots 1 and 2: probes)") {
    node_fixture f("a THEN b", leaf, 3, {}, teammates::this_process);
    f.tell(activation_msg{1.0, true});
    start_leaf(f);
    auto has = [&](const char* event) { return traced(f, event); };
    REQUIRE(has("start"));
    auto claims = f.copy(1).of<peer_msg>();
    REQUIRE(claims.size() == 1);
    REQUIRE(f.copy(2).of<peer_msg>().size() == 1);
    const double since = claims.back().since;
    CHECK(claims.back().status == node_status::active);
    WHEN("its behavior succeeds before any answer") {
      run_out_timers(f);
      THEN("the success waits") {
        CHECK_FALSE(has("end"));
      }
      AND_WHEN("both teammates answer") {
        f.tell(ta::peer_ack_msg{leaf, 1, since});
        CHECK_FALSE(has("end"));
        f.tell(ta::peer_ack_msg{leaf, 2, since});
        THEN("the success counts, and the DONE goes to each teammate") {
          CHECK(has("end"));
          CHECK(f.copy(1).of<peer_msg>().back().status == node_status::done);
          CHECK(f.copy(2).of<peer_msg>().back().status == node_status::done);
        }
      }
      AND_WHEN("robot 2's own claim comes before its answer, and outranks ours") {
        auto rival = from_teammate(node_status::active);
        rival.robot = 2;
        rival.score = 5;
        rival.since = since;
        f.tell(rival);
        f.tell(ta::peer_ack_msg{leaf, 1, since});
        f.tell(ta::peer_ack_msg{leaf, 2, since});
        THEN("this run aborts and never counts") {
          CHECK(has("abort"));
          CHECK_FALSE(has("end"));
        }
      }
    }
  }
  GIVEN("the same leaf, idle") {
    node_fixture f("a THEN b", leaf, 3, {}, teammates::this_process);
    f.tell(activation_msg{1.0, true});
    WHEN("robot 1 claims it, and says the same claim again") {
      auto claim = from_teammate(node_status::active);
      claim.since = 7.5;
      f.tell(claim);
      f.tell(claim);
      THEN("robot 1's copy is answered once, for that claim; robot 2's copy hears nothing") {
        check_answered_once(f.copy(1), 7.5);
        CHECK(f.copy(2).got.empty());
      }
    }
  }
}

SCENARIO("behavior_node/a run that contested a claim completes only once that claim is gone",
         "[actors][behavior][peers][contest]") {
  // docs/semantics.md §5: a better-placed robot may start what a teammate claimed moments ago;
  // the teammate withdraws when it hears of it. Until then both run, and the teammate's run may
  // end first (its claim reached us fast, ours reaches it slowly: 64 processes on two cores).
  // A success of ours that counted then would complete the behavior twice.
  GIVEN("leaf a of a THEN b, robot 1's claim on it, and robot 0 (better placed by robot order) starting it") {
    node_fixture f("a THEN b", leaf, 2);
    f.env().set_claim_window(60);  // a minute: the claim below is young enough to contest
    f.tell(activation_msg{1.0, true});
    auto claim = from_teammate(node_status::active);
    claim.since = f.env().now();
    f.tell(claim);
    start_leaf(f);
    auto has = [&](const char* event) { return traced(f, event); };
    REQUIRE(has("start"));
    // The wait of an early success (the window out, in wall time) is another rule: off here.
    f.env().set_claim_window(0);
    WHEN("its behavior succeeds while robot 1 still claims a") {
      run_out_timers(f);
      THEN("the success waits: not DONE, still working for the robot") {
        check_success_waits(f);
      }
      AND_WHEN("robot 1 withdraws (it heard our claim)") {
        f.tell(from_teammate(node_status::inactive));
        run_out_timers(f);
        THEN("the success counts: DONE, traced as its end, and held here (its robot may go on next to it)") {
          CHECK(has("end"));
          CHECK(f.node(0).of<status_msg>().back().status == node_status::done);
          CHECK(f.node(0).of<status_msg>().back().held_here);
        }
      }
      AND_WHEN("robot 1's run ended first: its DONE comes") {
        f.tell(from_teammate(node_status::done));
        THEN("it is adopted, and this run does not complete a second time") {
          CHECK(has("done"));
          CHECK_FALSE(has("end"));
          CHECK(f.node(0).of<status_msg>().back().status == node_status::done);
        }
      }
      AND_WHEN("robot 1 is lost") {
        f.tell(ta::peer_lost_msg{1, false});
        run_out_timers(f);
        THEN("its claim is gone: the success counts") {
          CHECK(has("end"));
        }
      }
    }
  }
  GIVEN("the same leaf started with no claim to contest") {
    node_fixture f("a THEN b", leaf, 2);
    f.tell(activation_msg{1.0, true});
    start_leaf(f);
    WHEN("its behavior succeeds, and a teammate claims it after our start") {
      auto claim = from_teammate(node_status::active);
      claim.since = f.env().now();
      f.tell(claim);  // we outrank it (robot order): it withdraws; we do not wait for that
      run_out_timers(f);
      THEN("the success counts at once") {
        CHECK(traced(f, "end"));
      }
    }
  }
}

SCENARIO("behavior_node/across processes a run completes once every linked teammate has answered its claim",
         "[actors][behavior][peers][answer]") {
  // docs/semantics.md §5: two robots that start one behavior unaware of each other both complete
  // it if neither claim arrives before the other's run ends (64 processes on two cores: claims
  // took longer than a 1-s behavior at speed 10). A teammate's answer (peer_ack_msg) follows,
  // on the same connection, every claim it made before it heard ours.
  GIVEN("leaf a of a THEN b, in a team of three processes, linked with robots 1 and 2 (probes)") {
    node_fixture f("a THEN b", leaf, 3);
    auto [copy1, box1] = f.probe();
    auto [copy2, box2] = f.probe();
    f.tell(ta::peer_link_msg{1, copy1, false});
    f.tell(ta::peer_link_msg{2, copy2, false});
    f.tell(activation_msg{1.0, true});
    start_leaf(f);
    auto has = [&](const char* event) { return traced(f, event); };
    REQUIRE(has("start"));
    auto claims = box1->of<peer_msg>();
    REQUIRE_FALSE(claims.empty());
    const double since = claims.back().since;
    CHECK(claims.back().status == node_status::active);
    WHEN("its behavior succeeds before any answer") {
      run_out_timers(f);
      THEN("the success waits") {
        check_success_waits(f);
      }
      AND_WHEN("robot 1 answers, and robot 2 answers a claim of another run") {
        f.tell(ta::peer_ack_msg{leaf, 1, since});
        f.tell(ta::peer_ack_msg{leaf, 2, since - 1});
        THEN("it still waits for robot 2") {
          CHECK_FALSE(has("end"));
        }
        AND_WHEN("robot 2 answers this run's claim") {
          f.tell(ta::peer_ack_msg{leaf, 2, since});
          THEN("the success counts") {
            CHECK(has("end"));
            CHECK(f.node(0).of<status_msg>().back().status == node_status::done);
          }
        }
        AND_WHEN("robot 2 is lost instead") {
          f.tell(ta::peer_lost_msg{2, false});
          THEN("the success counts") {
            CHECK(has("end"));
          }
        }
      }
      AND_WHEN("robot 2's own claim comes before its answer: it started unaware of ours, and outranks us") {
        auto rival = from_teammate(node_status::active);
        rival.robot = 2;
        rival.score = 5;
        rival.since = since;
        f.tell(rival);
        THEN("this run aborts: the verdict, not the order of completion, decides") {
          CHECK(has("abort"));
          CHECK_FALSE(has("end"));
        }
      }
    }
  }
  GIVEN("the same leaf, idle, linked with robot 1") {
    node_fixture f("a THEN b", leaf, 2);
    auto [copy1, box1] = f.probe();
    f.tell(ta::peer_link_msg{1, copy1, false});
    f.tell(activation_msg{1.0, true});
    WHEN("robot 1 claims it, and says the same claim again") {
      auto claim = from_teammate(node_status::active);
      claim.since = 7.5;
      f.tell(claim);
      f.tell(claim);
      THEN("robot 1's copy is answered once, for that claim") {
        check_answered_once(*box1, 7.5);
      }
    }
  }
}

SCENARIO("behavior_node/a claim that comes before its robot's link is answered once the link comes",
         "[actors][behavior][peers][answer]") {
  // A teammate's claim reaches a node through the courier; the link to that teammate's copy
  // comes from this robot: two paths, either first. Unanswered, the teammate's success would
  // wait for its answer until one of the two lost the other.
  GIVEN("leaf a of a THEN b, not yet linked with robot 1") {
    node_fixture f("a THEN b", leaf, 2);
    f.tell(activation_msg{1.0, true});
    auto claim = from_teammate(node_status::active);
    claim.since = 3.25;
    f.tell(claim);
    WHEN("the link to robot 1's copy comes") {
      auto [copy1, box1] = f.probe();
      f.tell(ta::peer_link_msg{1, copy1, false});
      THEN("robot 1's copy is answered for that claim") {
        auto answers = box1->of<ta::peer_ack_msg>();
        REQUIRE(answers.size() == 1);
        CHECK(answers[0].since == 3.25);
        CHECK(answers[0].robot == 0);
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
