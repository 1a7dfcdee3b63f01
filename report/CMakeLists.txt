# report/: the tools that turn real qserver / sim_agent runs into figures and tables.
#   plots.py        every figure, drawn with matplotlib from a CSV (series: mean line and
#                   min-max band over seeds; learning-curve; paths); the tools below call it
#   store_curve     qserver store -> CSV of accumulated goals per learning episode (plots.py series)
#   draw_paths      sim_agent --trace CSV -> CSV and top-down picture (plots.py paths) of chosen episodes
#   table1_log      sim_agent --trace CSV -> markdown table like Table 1 of the paper
#   learning_curve  qserver store -> curve.csv and PNG (plots.py learning-curve) of the moving
#                   success rate and curriculum stage
#   results_report  deploy/reproduce.sh's run directory -> docs/RESULTS.md (vbrl_results)
#   path_pairs      robot_emulator --log CSV + sim_agent --trace CSV of the same starts -> the
#                   starts each path scored and McNemar's exact p (deploy/path_eval.sh)
#   progress_step   one progress line (common/progress_line.h) for a shell script's step (reproduce.sh)
add_library(vbrl_report STATIC trace_csv.cpp plot_script.cpp paired_outcomes.cpp)
target_link_libraries(vbrl_report PUBLIC vbrl_common)
# plots.py where the tools look for it, ../share/vbrl/ beside their bin/ (plot_script.h): the
# build tree has the installation's layout. Copied again whenever the source changes.
set(VBRL_PLOTS_BUILD_COPY ${CMAKE_BINARY_DIR}/share/vbrl/plots.py)
add_custom_command(OUTPUT ${VBRL_PLOTS_BUILD_COPY}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/plots.py ${VBRL_PLOTS_BUILD_COPY}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plots.py)
add_custom_target(vbrl_plots_script ALL DEPENDS ${VBRL_PLOTS_BUILD_COPY})
add_dependencies(vbrl_report vbrl_plots_script)
foreach(tool draw_paths table1_log progress_step)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE vbrl_report CLI11::CLI11)
endforeach()
add_executable(path_pairs path_pairs.cpp)
target_link_libraries(path_pairs PRIVATE vbrl_report CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(tool store_curve learning_curve)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE vbrl_report vbrl_server CLI11::CLI11)
endforeach()
# RESULTS.md from a reproduce.sh run: its statistics, the run directory, each section's figures, the text.
add_library(vbrl_results STATIC results_stats.cpp results_manifest.cpp results_run.cpp results_figures.cpp results_render.cpp
  results_render_tracks.cpp results_render_keepers.cpp)
target_link_libraries(vbrl_results PUBLIC vbrl_report nlohmann_json::nlohmann_json)
add_executable(results_report results_report.cpp)
target_link_libraries(results_report PRIVATE vbrl_results CLI11::CLI11)
install(TARGETS learning_curve RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
