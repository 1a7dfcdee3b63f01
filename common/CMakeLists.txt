# vbrl_common: everything both sides of the wire share (states, actions, camera, vision,
# discretiser, start sampler, DDS wrappers).
file(GLOB VBRL_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vbrl_common STATIC ${VBRL_COMMON_SOURCES})
target_include_directories(vbrl_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vbrl_common PUBLIC vbrl_wire Eigen3::Eigen
  ${OpenCV_LIBS} spdlog::spdlog Threads::Threads)
target_include_directories(vbrl_common PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(vbrl_common PUBLIC VBRL_DDS_CONFIG="${VBRL_DDS_CONFIG}")

# The loopback-only configuration, compiled in so a binary works from any directory.
# Re-run the configure step when the XML changes, so a rebuild embeds the new one.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VBRL_DDS_CONFIG})
file(READ ${VBRL_DDS_CONFIG} VBRL_DDS_CONFIG_XML)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/dds_default_config.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/dds_default_config.h @ONLY)
target_include_directories(vbrl_common PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
