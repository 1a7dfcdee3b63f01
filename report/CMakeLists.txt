# report/: the tools that turn real qserver / sim_agent runs into figures and tables.
#   plot_series     CSV (x, series, seed, y[, panel]) -> line plot, mean line and min-max band
#   store_curve     qserver store -> CSV of accumulated goals per learning episode
#   draw_paths      sim_agent --trace CSV -> top-down picture of chosen episodes
#   table1_log      sim_agent --trace CSV -> markdown table like Table 1 of the paper
#   learning_curve  qserver store -> PNG of the moving success rate and curriculum stage
#   results_report  deploy/reproduce.sh's run directory -> docs/RESULTS.md (vbrl_results)
#   progress_step   one progress line (common/progress_line.h) for a shell script's step (reproduce.sh)
add_library(vbrl_report STATIC trace_csv.cpp plot_canvas.cpp)
target_link_libraries(vbrl_report PUBLIC vbrl_vision)
foreach(tool plot_series draw_paths table1_log progress_step)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE vbrl_report CLI11::CLI11)
endforeach()
foreach(tool store_curve learning_curve)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE vbrl_report vbrl_server CLI11::CLI11)
endforeach()
# RESULTS.md from a reproduce.sh run: its statistics, the run directory, each section's figures, the text.
add_library(vbrl_results STATIC results_stats.cpp results_run.cpp results_figures.cpp results_render.cpp
  results_render_tracks.cpp)
target_link_libraries(vbrl_results PUBLIC vbrl_report nlohmann_json::nlohmann_json)
add_executable(results_report results_report.cpp)
target_link_libraries(results_report PRIVATE vbrl_results CLI11::CLI11)
install(TARGETS learning_curve RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
