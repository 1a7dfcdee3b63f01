# vbrl_server: Q table, exploration, curriculum, agent bookkeeping, SQLite store; qserver, qctl
# and the learning-curve plotter.
set(VBRL_SERVER_MAINS ${CMAKE_CURRENT_SOURCE_DIR}/qserver.cpp ${CMAKE_CURRENT_SOURCE_DIR}/qctl.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/learning_curve.cpp)
file(GLOB VBRL_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM VBRL_SERVER_SOURCES ${VBRL_SERVER_MAINS})
add_library(vbrl_server STATIC ${VBRL_SERVER_SOURCES})
target_include_directories(vbrl_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vbrl_server PUBLIC vbrl_common SQLite::SQLite3 nlohmann_json::nlohmann_json)
foreach(main ${VBRL_SERVER_MAINS})
  if(EXISTS ${main})
    get_filename_component(name ${main} NAME_WE)
    add_executable(${name} ${main})
    target_link_libraries(${name} PRIVATE vbrl_server CLI11::CLI11)
  endif()
endforeach()
