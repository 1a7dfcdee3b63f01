# tests/interop: a Fast DDS 2.9 client of qserver (docs/PROTOCOL.md, "Clients of other DDS
# vendors"), built with -DVBRL_FASTDDS_CLIENT=ON (Debian: libfastrtps-dev).
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
add_executable(fastdds_agent fastdds_agent.cpp)
target_include_directories(fastdds_agent PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fastdds_agent PRIVATE fastrtps fastcdr CLI11::CLI11)
add_test(NAME fastdds_agent COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fastdds_agent.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(fastdds_agent PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90)
