# One GoogleTest executable per module: tests/test_<module>.cpp. Tests that start real
# processes find them in build/bin through VBRL_BIN_DIR and each use their own DDS domain.
include(GoogleTest)
file(GLOB VBRL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${VBRL_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE vbrl_server vbrl_robot GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE VBRL_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    VBRL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)
endforeach()
# Tests that start the real processes need them built first.
foreach(src ${VBRL_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_dependencies(${name} qserver qctl sim_agent real_agent learning_curve learn_in_process expert_copy orbit_table qrefine)
endforeach()

# Server and agents on two "hosts" (network namespaces joined by veth), as README describes.
add_test(NAME multi_host COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multi_host.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR})
set_tests_properties(multi_host PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
