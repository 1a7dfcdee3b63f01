# vbrl_research: probes of what a table of camera states can hold, run by deploy/reproduce.sh,
# not by the main job.
#   expert_copy  a true-geometry expert's actions copied into a table, and the copy evaluated
#   orbit_table  a hand-written camera-state policy (orbit_policy.h) as a table, evaluated and searched
add_library(vbrl_research STATIC
  expert_against_keeper.cpp
  expert_controller.cpp
  orbit_policy.cpp)
target_link_libraries(vbrl_research PUBLIC vbrl_trainer)
foreach(tool expert_copy orbit_table)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE vbrl_research CLI11::CLI11)
endforeach()
