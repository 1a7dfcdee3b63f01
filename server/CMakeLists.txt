# vbrl_server: Q table, exploration, curriculum, agent bookkeeping, SQLite store; qserver, qctl.
add_library(vbrl_server STATIC
  curriculum.cpp
  learner.cpp
  preset.cpp
  q_table.cpp
  server_node.cpp
  store.cpp
  wire_codec.cpp)
target_link_libraries(vbrl_server PUBLIC vbrl_common SQLite::SQLite3 nlohmann_json::nlohmann_json)
foreach(main qserver qctl)
  add_executable(${main} ${main}.cpp)
  target_link_libraries(${main} PRIVATE vbrl_server CLI11::CLI11)
endforeach()
install(TARGETS qserver qctl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
