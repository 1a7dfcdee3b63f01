# Benchmarks run by deploy/bench.sh: vision and simulator costs (Google Benchmark), and the
# DDS clients that time the control loop and its scaling against a running qserver. All
# share bench_rows.h (figures as rows for the script), hence benchmark::benchmark for all.
foreach(name bench_vision bench_sim loop_latency scale_client)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE vbrl_robot benchmark::benchmark CLI11::CLI11)
endforeach()
