# vbrl_sim: the simulated field and robot, its camera (projected or drawn), K robots driven by
# one thread (sim_fleet.h), a shooter and a learning keeper per field (keeper_field.h), what a
# dashboard sees of them; sim_agent.
add_library(vbrl_sim STATIC
  camera_renderer.cpp
  geometric_camera.cpp
  keeper_body.cpp
  keeper_field.cpp
  keeper_script.cpp
  sim_body.cpp
  sim_fleet.cpp
  sim_robot.cpp
  sim_view.cpp
  sim_world.cpp
  trace_csv_writer.cpp)
target_link_libraries(vbrl_sim PUBLIC vbrl_agent_link vbrl_vision nlohmann_json::nlohmann_json)
add_executable(sim_agent sim_agent.cpp)
target_link_libraries(sim_agent PRIVATE vbrl_sim vbrl_config_file CLI11::CLI11)
install(TARGETS sim_agent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
