# vbrl_calibration: the blob detector's colour thresholds from a camera's frames; vbrl_calibrate.
add_library(vbrl_calibration STATIC colour_calibration.cpp)
target_link_libraries(vbrl_calibration PUBLIC vbrl_vision)
add_executable(vbrl_calibrate vbrl_calibrate.cpp)
target_link_libraries(vbrl_calibrate PRIVATE vbrl_calibration vbrl_real CLI11::CLI11)
install(TARGETS vbrl_calibrate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
