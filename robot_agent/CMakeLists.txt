# vbrl_robot: the agent's side of the protocol, the simulated robot (world, camera renderer,
# geometric camera) and the real robot's camera source and motor sink; sim_agent and real_agent;
# robot_emulator (emulator/), the simulated field dressed up as a real robot for real_agent.
add_library(vbrl_robot STATIC
  action_repeater.cpp
  agent_channel.cpp
  agent_link.cpp
  camera_renderer.cpp
  frame_grabber.cpp
  frame_source.cpp
  geometric_camera.cpp
  loop_timing.cpp
  motor_line.cpp
  motor_sink.cpp
  motor_watchdog.cpp
  real_body.cpp
  referee_call.cpp
  referee_listener.cpp
  referee/referee_writer.cpp
  referee/overhead_referee.cpp
  calibrate/colour_calibration.cpp
  server_layout.cpp
  sim_body.cpp
  sim_fleet.cpp
  sim_robot.cpp
  trace_csv_writer.cpp
  sim_view.cpp
  sim_world.cpp)
target_link_libraries(vbrl_robot PUBLIC vbrl_common nlohmann_json::nlohmann_json)
foreach(main sim_agent real_agent)
  add_executable(${main} ${main}.cpp)
  target_link_libraries(${main} PRIVATE vbrl_robot vbrl_config_file CLI11::CLI11)
endforeach()
# robot_emulator: the simulated field served as a camera robot (MJPEG over HTTP, motor lines).
add_library(vbrl_emulator STATIC
  emulator/camera_look.cpp
  emulator/emulated_field.cpp
  emulator/field_markings.cpp
  emulator/line_latency.cpp
  emulator/ground_truth_log.cpp
  emulator/mjpeg_server.cpp
  emulator/motor_receiver.cpp
  emulator/overhead_view.cpp)
target_link_libraries(vbrl_emulator PUBLIC vbrl_robot)
add_executable(robot_emulator emulator/robot_emulator.cpp)
target_link_libraries(robot_emulator PRIVATE vbrl_emulator CLI11::CLI11)
# vbrl_calibrate: the blob detector's colour thresholds from a camera's frames (calibrate/).
add_executable(vbrl_calibrate calibrate/vbrl_calibrate.cpp)
target_link_libraries(vbrl_calibrate PRIVATE vbrl_robot CLI11::CLI11)
# referee: a person's keys or an overhead camera call a real robot's episodes (referee/).
add_executable(referee referee/referee.cpp referee/key_referee.cpp)
target_link_libraries(referee PRIVATE vbrl_robot CLI11::CLI11)
install(TARGETS sim_agent real_agent robot_emulator referee vbrl_calibrate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
