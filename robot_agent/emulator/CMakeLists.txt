# vbrl_emulator: the simulated field served as a camera robot (MJPEG over HTTP and motor lines,
# or a ROS 2 robot's topics, ros2_robot.h; faults on request; a goalkeeper robot beside the
# shooter, keeper_station.h); robot_emulator.
add_library(vbrl_emulator STATIC
  camera_look.cpp
  emulated_camera.cpp
  emulated_field.cpp
  field_markings.cpp
  line_latency.cpp
  ground_truth_log.cpp
  keeper_station.cpp
  mjpeg_server.cpp
  motor_receiver.cpp
  overhead_view.cpp
  ros2_image_encoder.cpp
  ros2_robot.cpp)
target_link_libraries(vbrl_emulator PUBLIC vbrl_sim vbrl_real)
add_executable(robot_emulator robot_emulator.cpp)
target_link_libraries(robot_emulator PRIVATE vbrl_emulator CLI11::CLI11)
install(TARGETS robot_emulator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
