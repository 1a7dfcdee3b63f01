# vbrl_referee: the referee's calls on vbrl/referee, written (a person's keys, an overhead
# camera) and heard (a real robot's agent); the referee program.
add_library(vbrl_referee STATIC
  overhead_referee.cpp
  referee_call.cpp
  referee_listener.cpp
  referee_writer.cpp)
target_link_libraries(vbrl_referee PUBLIC vbrl_vision)
add_executable(referee referee.cpp key_referee.cpp)
target_link_libraries(referee PRIVATE vbrl_referee vbrl_real CLI11::CLI11)  # an overhead camera is a CaptureSource
install(TARGETS referee RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
