# Benchmarks run by deploy/bench.sh: vision and simulator costs (Google Benchmark), and the
# DDS clients that time the control loop and its scaling against a running qserver. All
# share bench_rows.h (figures as rows for the script), hence benchmark::benchmark for all.
foreach(name bench_vision bench_sim loop_latency scale_client flood_client)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE vbrl_robot benchmark::benchmark CLI11::CLI11)
endforeach()

# kill_bench kills and restarts the real qserver (tests/kill_loop.h): it finds the binaries in
# build/bin, as the DDS tests do.
add_executable(kill_bench kill_bench.cpp)
target_link_libraries(kill_bench PRIVATE vbrl_server benchmark::benchmark CLI11::CLI11)
target_compile_definitions(kill_bench PRIVATE VBRL_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(kill_bench qserver sim_agent)
