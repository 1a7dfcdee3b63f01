# tests/old_wire: a client of an older protocol version (old_vbrl.idl), built on its own so
# its types, which carry today's C names, never meet vbrl_wire's in one binary.
idlc_generate(TARGET vbrl_old_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/old_vbrl.idl DEFAULT_EXTENSIBILITY final)
add_executable(old_mission_client old_mission_client.c)
target_link_libraries(old_mission_client PRIVATE vbrl_old_idl CycloneDDS::ddsc)
set_target_properties(old_mission_client PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
