# vbrl_real: a real robot behind body.h: its camera (frame_source.h: capture_source.h or a ROS 2
# topic, ros2_camera.h; frame_grabber.h), a ROS 2 robot's odometry (ros2_odometry.h), its motors (motor_sink.h: line_motor_sink.h or ROS 2
# Twist, twist_sink.h; motor_watchdog.h), the referee's word on its episodes (refereed_body.h),
# its loop with the server (real_loop.h) and what that loop costs (loop_timing.h); real_agent.
# The ROS 2 topics' names, types and QoS: ros2_topics.h (types from idl/ros2, vbrl_ros2_wire).
add_library(vbrl_real STATIC
  capture_source.cpp
  frame_grabber.cpp
  line_motor_sink.cpp
  loop_timing.cpp
  motor_line.cpp
  motor_watchdog.cpp
  real_body.cpp
  real_loop.cpp
  refereed_body.cpp
  ros2_camera.cpp
  ros2_image.cpp
  ros2_odometry.cpp
  ros2_topics.cpp
  twist_drive.cpp
  twist_sink.cpp)
target_link_libraries(vbrl_real PUBLIC vbrl_agent_link vbrl_referee vbrl_vision vbrl_ros2_wire)
add_executable(real_agent real_agent.cpp)
target_link_libraries(real_agent PRIVATE vbrl_real vbrl_config_file CLI11::CLI11)
install(TARGETS real_agent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
