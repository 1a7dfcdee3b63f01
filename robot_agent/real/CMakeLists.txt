# vbrl_real: a real robot behind body.h: its camera (frame_source.h, frame_grabber.h), its
# motors (motor_sink.h, motor_watchdog.h), the referee's word on its episodes (refereed_body.h),
# its loop with the server (real_loop.h) and what that loop costs (loop_timing.h); real_agent.
add_library(vbrl_real STATIC
  frame_grabber.cpp
  frame_source.cpp
  loop_timing.cpp
  motor_line.cpp
  motor_sink.cpp
  motor_watchdog.cpp
  real_body.cpp
  real_loop.cpp
  refereed_body.cpp)
target_link_libraries(vbrl_real PUBLIC vbrl_agent_link vbrl_referee vbrl_vision)
add_executable(real_agent real_agent.cpp)
target_link_libraries(real_agent PRIVATE vbrl_real vbrl_config_file CLI11::CLI11)
install(TARGETS real_agent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
