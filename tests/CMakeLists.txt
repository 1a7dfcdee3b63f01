# One GoogleTest executable per module: tests/test_<module>.cpp, linked with the one library
# it tests. Tests that start real processes find them in build/bin through VBRL_BIN_DIR, are
# built after them, and each use their own DDS domain.
include(GoogleTest)

# vbrl_add_test(<name> <library> [binaries the test runs...] [LOCK <resource>] [SERIAL])
# LOCK: the file's cases share one resource (a DDS domain, a port): ctest runs them one at a time.
# SERIAL: each case runs alone, beside no other test (attacks that load both cores themselves
# and measure what their victim still got done).
function(vbrl_add_test name library)
  cmake_parse_arguments(PARSE_ARGV 2 arg "SERIAL" "LOCK" "")
  set(ARGN ${arg_UNPARSED_ARGUMENTS})
  set(properties TIMEOUT 600)
  if(arg_LOCK)
    list(APPEND properties RESOURCE_LOCK ${arg_LOCK})
  endif()
  if(arg_SERIAL)
    list(APPEND properties RUN_SERIAL TRUE)
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE VBRL_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    VBRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(ARGN)
    add_dependencies(${name} ${ARGN})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES ${properties})
endfunction()

# common/
vbrl_add_test(test_action_space vbrl_common)
vbrl_add_test(test_camera vbrl_common)
vbrl_add_test(test_polygon2d vbrl_common)
vbrl_add_test(test_progress_line vbrl_common qserver sim_agent)
vbrl_add_test(test_random_draws vbrl_common)
vbrl_add_test(test_start_sampler vbrl_common)
vbrl_add_test(test_state_layout vbrl_common)
vbrl_add_test(test_topics vbrl_common)
# robot_agent/ (the simulator and vision on real OpenCV images)
vbrl_add_test(test_action_repeater vbrl_robot)
vbrl_add_test(test_agent_link vbrl_agent_link)
vbrl_add_test(test_agent_channel vbrl_agent_link)
vbrl_add_test(test_outcome_tally vbrl_agent_link)
vbrl_add_test(test_resend_timer vbrl_agent_link)
vbrl_add_test(test_last_seen_tracker vbrl_robot)
vbrl_add_test(test_motor_line vbrl_robot)
vbrl_add_test(test_sim_robot vbrl_robot)
vbrl_add_test(test_sim_world vbrl_robot)
vbrl_add_test(test_vision vbrl_robot)
vbrl_add_test(test_vision_agreement vbrl_robot)
vbrl_add_test(test_field_lines vbrl_robot)
vbrl_add_test(test_refereed_body vbrl_robot)
vbrl_add_test(test_field_robots vbrl_robot)
vbrl_add_test(test_keeper_view vbrl_robot)
vbrl_add_test(test_real_agent vbrl_robot qserver qctl real_agent)
vbrl_add_test(test_robot_emulator vbrl_emulator robot_emulator qserver sim_agent real_agent)
vbrl_add_test(test_referee vbrl_robot robot_emulator qserver sim_agent real_agent qctl referee)
vbrl_add_test(test_keeper_robot vbrl_emulator robot_emulator qserver real_agent qctl sim_agent vbrl_dashboard)
vbrl_add_test(test_calibrate vbrl_robot robot_emulator vbrl_calibrate real_agent)
# the ROS 2 path: names, types, Twist and images without a network; then real_agent against
# robot_emulator --ros2 and against the test playing a ROS 2 robot (domains 143, 144, 193-197, 223)
vbrl_add_test(test_ros2_messages vbrl_emulator)
vbrl_add_test(test_ros2_frames vbrl_emulator LOCK dds_domain_118)
vbrl_add_test(test_ros2_path vbrl_emulator qserver sim_agent real_agent robot_emulator)
# qserver's status as ROS 2 reads it, /vbrl/status (domains 140-142)
vbrl_add_test(test_ros2_status vbrl_server qserver sim_agent)
# server/
vbrl_add_test(test_agent_owners vbrl_server)
vbrl_add_test(test_agent_release vbrl_server)
vbrl_add_test(test_answer_path vbrl_server)
vbrl_add_test(test_batch vbrl_common qserver qctl sim_agent)
vbrl_add_test(test_checkpointer vbrl_server)
vbrl_add_test(test_control_service vbrl_server)
vbrl_add_test(test_mission_service vbrl_server)
add_subdirectory(old_wire)  # old_mission_client: a client of the protocol before MissionRequest.reply_partition
vbrl_add_test(test_old_clients vbrl_common qserver old_mission_client)
vbrl_add_test(test_reply_routes vbrl_server)
vbrl_add_test(test_status_snapshot vbrl_server)
vbrl_add_test(test_control_budget vbrl_server)
vbrl_add_test(test_control_request vbrl_server)
vbrl_add_test(test_curriculum vbrl_server)
vbrl_add_test(test_learner vbrl_server)
vbrl_add_test(test_preset vbrl_server)
vbrl_add_test(test_q_table vbrl_server)
vbrl_add_test(test_store vbrl_server)
vbrl_add_test(test_learning_curve vbrl_server learning_curve)
target_link_libraries(test_learning_curve PRIVATE vbrl_vision)  # decodes the PNG it checks
vbrl_add_test(test_store_export vbrl_server qexport qserver sim_agent)
# trainer/ and research/
vbrl_add_test(test_policy_search vbrl_trainer qrefine)
vbrl_add_test(test_spec_evaluation vbrl_trainer)
vbrl_add_test(test_learn_in_process vbrl_report learn_in_process)
target_link_libraries(test_learn_in_process PRIVATE vbrl_server)  # writes the store --table reads
vbrl_add_test(test_keeper_learning vbrl_research)
vbrl_add_test(test_co_learning vbrl_trainer)
vbrl_add_test(test_team_play vbrl_trainer)
vbrl_add_test(test_expert_copy vbrl_common expert_copy)
vbrl_add_test(test_orbit_table vbrl_research orbit_table qrefine)
vbrl_add_test(test_determinism vbrl_trainer)
vbrl_add_test(test_round_pool vbrl_trainer)
vbrl_add_test(test_opponent_curriculum vbrl_trainer)
# report/ (RESULTS.md from a reproduce.sh run directory; the figures report/plots.py draws)
vbrl_add_test(test_results_stats vbrl_results)
vbrl_add_test(test_results_report vbrl_results)
vbrl_add_test(test_path_pairs vbrl_report path_pairs)
target_link_libraries(test_path_pairs PRIVATE vbrl_emulator)  # writes a log with robot_emulator's own writer
vbrl_add_test(test_plots vbrl_results draw_paths learn_in_process)
target_link_libraries(test_plots PRIVATE vbrl_vision)  # decodes the PNGs it checks
# the processes over DDS
vbrl_add_test(test_end_to_end vbrl_common qserver qctl sim_agent)
vbrl_add_test(test_attacks vbrl_common qserver qctl sim_agent)
# the agent side: forged statuses, missions, referees and ids (domains 211-217)
vbrl_add_test(test_attacks_agent vbrl_robot qserver qctl sim_agent real_agent robot_emulator SERIAL)
vbrl_add_test(test_attacks_server vbrl_common qserver qctl sim_agent)
vbrl_add_test(test_security vbrl_robot qserver qctl sim_agent referee)
vbrl_add_test(test_control_plane vbrl_server qserver qctl sim_agent)
vbrl_add_test(test_crash vbrl_server qserver sim_agent)
# vbrl_dashboard with qserver and sim_agent processes coming and going (domain 134, port 4401);
# it reads the page's snapshot with cpp-httplib's client.
vbrl_add_test(test_dashboard vbrl_common qserver qctl sim_agent vbrl_dashboard)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(test_dashboard PRIVATE PkgConfig::TEST_HTTPLIB)
vbrl_add_test(test_roles vbrl_server qserver qctl sim_agent vbrl_dashboard)  # roles on one server, shown by qctl and the dashboard
target_link_libraries(test_roles PRIVATE PkgConfig::TEST_HTTPLIB)
target_link_libraries(test_keeper_robot PRIVATE PkgConfig::TEST_HTTPLIB)
vbrl_add_test(test_keeper_field vbrl_common qserver qctl sim_agent)  # a shooter and a learning keeper per field through one qserver
# issue 30's attacks on vbrl_dashboard over HTTP and DDS, each refused and counted (domain 161, port 4417)
vbrl_add_test(test_dashboard_attacks vbrl_common qserver sim_agent vbrl_dashboard LOCK dds_domain_161)
target_link_libraries(test_dashboard_attacks PRIVATE PkgConfig::TEST_HTTPLIB)
# the one config file (common/config_file.h) and the settings a resumed store keeps
vbrl_add_test(test_config_file vbrl_server qserver sim_agent real_agent train_knobs)
target_link_libraries(test_config_file PRIVATE vbrl_config_file)

# Server and two agent hosts (network namespaces on a bridge), as README "Many hosts" describes;
# one agent host is cut off for longer than the participant lease and healed.
add_test(NAME multi_host COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multi_host.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(multi_host PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90)
# deploy/systemd's units, checked by systemd-analyze verify where it is installed.
add_test(NAME systemd_units COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/systemd_units.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(systemd_units PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 30)
# deploy/reproduce.sh's render step on the recorded quick run tests/data/results: its RESULTS.md
# and figures land in the run directory or in --out, never in docs/ (issue 34).
add_test(NAME reproduce_render COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_render.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(reproduce_render PROPERTIES TIMEOUT 60)

# The .deb built by CPack, installed with apt-get, run from /usr/bin (DDS domain 130), removed;
# skipped without root. Needs the whole build (cpack installs every target).
add_test(NAME package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS package RESOURCE_LOCK vbrl_package)

# The dashboard in a real browser (Debian's chromium through playwright-core, tests/browser/),
# against a real qserver and sim_agent on domain 121, page on port 4101; saves build/dashboard.png.
# Skipped (77) when chromium or the npm packages are missing (deploy/setup.sh installs them).
add_test(NAME dashboard_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/dashboard_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/dashboard.png)
set_tests_properties(dashboard_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90 LABELS "browser;dds")

# A Fast DDS client of qserver (docs/PROTOCOL.md, "Clients of other DDS vendors"); off by default.
option(VBRL_FASTDDS_CLIENT "build tests/interop's Fast DDS 2.9 client and its test (needs libfastrtps-dev)" OFF)
if(VBRL_FASTDDS_CLIENT)
  add_subdirectory(interop)
endif()
