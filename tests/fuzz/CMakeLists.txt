# The libFuzzer targets (option VBRL_FUZZ, clang only; deploy/fuzz.sh builds them in build-fuzz/
# and runs each for a bounded time). Every library is instrumented by the top level's VBRL_FUZZ
# flags; the targets link libFuzzer's main. One file per target, each saying what it feeds and
# what must hold.
set(server_targets fuzz_report_sequence fuzz_store_reader fuzz_control_request)
foreach(target ${server_targets})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE vbrl_server)
endforeach()
# The motor line alone (with vbrl_common's actions): the fuzz build need not build the whole
# robot library, the simulator and the camera renderer, for one 6-byte parser.
add_executable(fuzz_motor_line fuzz_motor_line.cpp ${PROJECT_SOURCE_DIR}/robot_agent/real/motor_line.cpp)
target_link_libraries(fuzz_motor_line PRIVATE vbrl_common)
foreach(target ${server_targets} fuzz_motor_line)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The store fuzzer's seed corpus (store_seeds.cpp), written by deploy/fuzz.sh.
add_executable(store_seeds store_seeds.cpp)
target_link_libraries(store_seeds PRIVATE vbrl_server)
