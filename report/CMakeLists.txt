# report/: the tools deploy/reproduce.sh uses to turn real qserver / sim_agent runs into the
# figures and tables of docs/RESULTS.md, the in-process trials, and qrefine.
#   plot_series  CSV (x, series, seed, y[, panel]) -> line plot, mean line and min-max band
#   store_curve  qserver store -> CSV of accumulated goals per learning episode
#   draw_paths   sim_agent --trace CSV -> top-down picture of chosen episodes
#   table1_log   sim_agent --trace CSV -> markdown table like Table 1 of the paper
#   learning_curve  qserver store -> PNG of the moving success rate and curriculum stage
#   learn_in_process  Learner + simulated robots in one thread: quick, deterministic trials
#   expert_copy  a true-geometry expert's actions copied into a table, and the copy evaluated
#   orbit_table  a hand-written camera-state policy (orbit_policy.h) as a table, evaluated and searched
#   qrefine      the policy search (policy_search.h) on a qserver store's table: the main
#                job's second stage of learning, between qserver's learning and evaluation
add_library(vbrl_report STATIC trace_csv.cpp plot_canvas.cpp)
target_include_directories(vbrl_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vbrl_report PUBLIC vbrl_server)

foreach(tool plot_series store_curve draw_paths table1_log learning_curve)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE vbrl_report CLI11::CLI11)
endforeach()
# In-process trials: SPEC evaluation without DDS, the true-geometry expert, the policy search,
# the hand-written orbit policy.
add_library(vbrl_trial STATIC spec_evaluation.cpp expert_controller.cpp policy_search.cpp orbit_policy.cpp)
target_include_directories(vbrl_trial PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vbrl_trial PUBLIC vbrl_server vbrl_robot)
foreach(tool learn_in_process expert_copy orbit_table qrefine)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE vbrl_trial CLI11::CLI11)
endforeach()
# tests/ comes first in the tree; its policy-search and orbit tests need the trial library from here.
foreach(test test_policy_search test_orbit_table)
  if(TARGET ${test})
    target_link_libraries(${test} PRIVATE vbrl_trial)
  endif()
endforeach()
