// How long an early success waits across processes (run_env::confirm_window, docs/semantics.md
// §5): the claim window, widened to twice the age at which teammates' claims lately arrive; the
// window for contesting a claim stays the configured one.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "teamtree/actors/run_env.hpp"

using teamtree::actors::run_env;

TEST_CASE("claim window/without late claims it is the configured one", "[claim_window]") {
  run_env env(false, 1.0);
  env.set_claim_window(0.01);
  CHECK(env.confirm_window() == Approx(0.01));
  env.note_claim_age(0.002);  // on time: twice it is still inside the window
  CHECK(env.confirm_window() == Approx(0.01));
}

TEST_CASE("claim window/late claims widen it to twice their age, at most the cap", "[claim_window]") {
  run_env env(false, 1.0);
  env.set_claim_window(0.01);
  env.note_claim_age(0.2);
  CHECK(env.confirm_window() == Approx(0.4).epsilon(0.01));
  env.note_claim_age(0.05);  // a smaller age does not shrink what was seen
  CHECK(env.confirm_window() == Approx(0.4).epsilon(0.01));
  env.note_claim_age(30);
  CHECK(env.confirm_window() == Approx(run_env::max_claim_window_s));
  CHECK(env.claim_window() == Approx(0.01));  // contesting: as configured
}

TEST_CASE("claim window/the cap is in wall seconds: world seconds scale with the speed", "[claim_window]") {
  run_env env(false, 10.0);
  env.set_claim_window(0.1);  // 10 ms of wall time at speed 10
  env.note_claim_age(100);
  CHECK(env.confirm_window() == Approx(run_env::max_claim_window_s * 10));
}

TEST_CASE("claim window/nonsense ages and a firm window change nothing", "[claim_window]") {
  run_env env(false, 1.0);
  env.set_claim_window(0.01);
  env.note_claim_age(-1);  // a teammate's clock ahead of ours
  env.note_claim_age(std::numeric_limits<double>::quiet_NaN());
  CHECK(env.confirm_window() == Approx(0.01));
  run_env firm(false, 1.0);  // --claim-window 0: first come, first served
  firm.note_claim_age(0.5);
  CHECK(firm.confirm_window() == 0);
}
