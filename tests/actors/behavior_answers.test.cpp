// What a behavior node's success waits for before it counts (docs/semantics.md §3 "A start the
// parent has not seen", §5 "What a success waits for"): its parent's answer to its start, an OR
// above that holds it, the claims it contested, and every teammate's answer to its claim — in
// one process with the real clock and across processes, also for a claim that comes before its
// robot's link. One leaf actor on the deterministic scheduler; parent, robot, world and
// teammates are probes.

#include "behavior_steps.hpp"

using namespace teamtree::testing::actors;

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
