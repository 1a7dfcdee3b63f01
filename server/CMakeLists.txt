# vbrl_server: the Learner (Q table, TD update, action selection, curriculum, agent records),
# SQLite store, its CSV export, qserver's parts (server_node.h lists them); qserver, qctl, qexport.
add_library(vbrl_server STATIC
  action_selection.cpp
  admission.cpp
  agent_owners.cpp
  agent_records.cpp
  agent_release.cpp
  answer_path.cpp
  batch_members.cpp
  checkpointer.cpp
  control_files.cpp
  control_budget.cpp
  control_replies.cpp
  control_request.cpp
  control_service.cpp
  curriculum.cpp
  curve_series.cpp
  greedy.cpp
  kept_settings.cpp
  learner.cpp
  learner_config.cpp
  matched_readers.cpp
  mission_service.cpp
  preset.cpp
  q_table.cpp
  reply_routes.cpp
  roles.cpp
  ros2_status.cpp
  server_node.cpp
  state_report.cpp
  status_snapshot.cpp
  store.cpp
  store_export.cpp
  td_update.cpp
  wire_codec.cpp)
target_link_libraries(vbrl_server PUBLIC vbrl_common vbrl_ros2_wire SQLite::SQLite3 nlohmann_json::nlohmann_json)
foreach(main qserver qctl qexport)
  add_executable(${main} ${main}.cpp)
  target_link_libraries(${main} PRIVATE vbrl_server vbrl_config_file CLI11::CLI11)
endforeach()
target_link_libraries(qctl PRIVATE vbrl_agent_link)  # attach_to_server: whose replies qctl takes
install(TARGETS qserver qctl qexport RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
