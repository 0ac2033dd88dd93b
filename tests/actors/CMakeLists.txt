# Single actors on CAF 0.17's deterministic scheduler (test_coordinator): a message in, the
# messages out. The node actors' headers are private to actors/src.
foreach(t goal_node behavior_node behavior_answers world_actor)
  teamtree_test(actors_${t}_test SOURCES ${t}.test.cpp LIBS teamtree::sim TIMEOUT 60)
  target_include_directories(actors_${t}_test PRIVATE ${PROJECT_SOURCE_DIR}/actors/src)
endforeach()

# The run's scheduler on real threads.
teamtree_test(actors_scheduler_test SOURCES scheduler.test.cpp LIBS teamtree::actors TIMEOUT 120)
teamtree_test(actors_claim_window_test SOURCES claim_window.test.cpp LIBS teamtree::actors)
teamtree_test(actors_settle_wait_test SOURCES settle_wait.test.cpp LIBS teamtree::actors)
teamtree_test(actors_relay_tree_test SOURCES relay_tree.test.cpp LIBS teamtree::actors)
