# teamtree::actors — every goal and behavior node an actor, the robot (arbiter and supervisor).
teamtree_library(actors
  SOURCES src/behavior_node.cpp src/goal_node.cpp src/leaf_answers.cpp src/leaf_report.cpp src/leaf_context.cpp src/messages.cpp src/node_context.cpp
          src/peer_courier.cpp src/peer_links.cpp src/robot.cpp src/robot_between_steps.cpp src/robot_outside.cpp src/robot_quarantine.cpp src/robot_team_news.cpp src/scheduler.cpp src/trace_log.cpp
  PUBLIC teamtree::task teamtree::behaviors CAF::core
  PRIVATE spdlog::spdlog)
