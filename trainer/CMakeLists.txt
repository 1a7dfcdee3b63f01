# vbrl_trainer: the layer above the server and the robots. The server's Learner and simulated
# robots in one process: in-process learning, the evaluation (docs/EVALUATION.md) without DDS, and the policy
# search, the second stage of learning that the main job runs between qserver's learning and
# the evaluation.
#   learn_in_process  Learner + simulated robots in one thread: quick, deterministic trials
#   learn_keeper      a goalkeeper learning against a frozen shooter (keeper_learning.h)
#   co_learn          the shooter and the goalkeeper learning against each other (co_learning.h)
#   team_play         two shooters of one table against a keeper, goals per minute (team_play.h)
#   qrefine           the policy search (policy_search.h) on a qserver store's table
#   train_knobs       the [train] section of a config file as VBRL_* lines for deploy/train.sh
#   push_reach        what one straight push scores against a scripted keeper (a bound for the keeper-aware shooter)
add_library(vbrl_trainer STATIC
  in_process_agent.cpp
  in_process_channel.cpp
  co_learning.cpp
  in_process_learning.cpp
  keeper_learning.cpp
  player_reports.cpp
  solo_shooter.cpp
  opponent_curriculum.cpp
  round_pool.cpp
  policy_search.cpp
  spec_evaluation.cpp
  team_play.cpp)
target_link_libraries(vbrl_trainer PUBLIC vbrl_server vbrl_robot)
foreach(tool learn_in_process co_learn qrefine train_knobs push_reach)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE vbrl_trainer vbrl_config_file CLI11::CLI11)
endforeach()
# learn_in_process can evaluate through robot_emulator's camera (--eval-look)
target_link_libraries(learn_in_process PRIVATE vbrl_emulator)
add_executable(team_play team_play_main.cpp)
target_link_libraries(team_play PRIVATE vbrl_trainer CLI11::CLI11)
# learn_keeper also plays the keeper against the expert shooter (research/expert_against_keeper.h)
add_executable(learn_keeper learn_keeper.cpp)
target_link_libraries(learn_keeper PRIVATE vbrl_research CLI11::CLI11)
install(TARGETS qrefine RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
