// What an OR copy knows of its teammates' choices (task/or_choices.hpp), and when the run on
// the alternative it keeps holds its completion (docs/semantics.md §5, "Two alternatives at once").

#include <catch2/catch.hpp>

#include "teamtree/task/or_choices.hpp"

using teamtree::task::or_choices;
using teamtree::task::or_completion_held;

TEST_CASE("or choices/a new choice is to answer once; the same one said again is not",
          "[rules][or][choices]") {
  or_choices team(3);
  CHECK(team.apply(1, 0, 1));
  CHECK_FALSE(team.apply(1, 0, 1));  // a sync after relinking: answered before
  CHECK(team.alternative_of(1) == 0);
  CHECK(team.since_of(1) == 1);
  SECTION("another choice of the same robot is new") {
    CHECK(team.apply(1, 2, 2));
    CHECK(team.alternative_of(1) == 2);
  }
  SECTION("the same alternative chosen again (after a pause) is new too") {
    CHECK_FALSE(team.apply(1, -1, 2));  // it works on nothing: nothing to answer
    CHECK(team.alternative_of(1) == -1);
    CHECK(team.apply(1, 0, 3));
  }
}

TEST_CASE("or choices/who works on what", "[rules][or][choices]") {
  or_choices team(4);
  team.apply(1, 0, 1);
  team.apply(3, 2, 1);
  CHECK(team.chosen_elsewhere(0));
  CHECK_FALSE(team.chosen_elsewhere(1));
  CHECK(team.chosen_elsewhere(2));
  CHECK(team.other_elsewhere(0));  // robot 3 on 2
  CHECK(team.other_elsewhere(1));
  CHECK(team.other_elsewhere(2));  // robot 1 on 0
  SECTION("a robot lost works on nothing") {
    team.drop_robot(3);
    CHECK_FALSE(team.chosen_elsewhere(2));
    CHECK_FALSE(team.other_elsewhere(0));  // only robot 1, on 0 itself
    CHECK(team.other_elsewhere(2));
  }
}

TEST_CASE("or choices/the kept alternative holds while unanswered or while another one is taken",
          "[rules][or][choices]") {
  or_choices team(3);
  CHECK_FALSE(or_completion_held(team, 0, true));
  CHECK(or_completion_held(team, 0, false));         // a teammate has not answered our choice
  CHECK_FALSE(or_completion_held(team, -1, false));  // nothing kept here: nothing to hold
  team.apply(2, 1, 1);
  CHECK(or_completion_held(team, 0, true));  // robot 2 on a later one: its OR withdraws it on reading ours
  CHECK_FALSE(or_completion_held(team, 1, true));  // the same alternative: the leaf's own rule settles it
  // An earlier one elsewhere while we keep ours: the views differ (robot 2 knows part of its
  // alternative DONE, we do not yet, or the reverse); one side withdraws once they agree.
  CHECK(or_completion_held(team, 2, true));
  team.apply(2, -1, 2);
  CHECK_FALSE(or_completion_held(team, 0, true));  // it withdrew
}

TEST_CASE("or choices/nonsense robots change nothing", "[rules][or][choices]") {
  or_choices team(2);
  CHECK_FALSE(team.apply(-1, 0, 1));
  CHECK_FALSE(team.apply(2, 0, 1));
  team.drop_robot(7);
  CHECK(team.alternative_of(5) == -1);
  CHECK_FALSE(team.chosen_elsewhere(0));
}
