# vbrl_common: what both sides of the wire share and no image is needed for: states and their
# layouts, actions, the camera model, the discretiser and its memory, episode outcomes, start
# sampling, the wire's strings and the DDS wrappers, the progress line of long work. It links no
# OpenCV, so the server (server/) is built without it. Its include root is the repository, so
# every consumer includes "common/camera.h", "server/learner.h", ...
add_library(vbrl_common STATIC
  action_space.cpp
  ball_contact.cpp
  camera.cpp
  dds.cpp
  dds_identity.cpp
  discretiser.cpp
  field_lines.cpp
  keeper_eye.cpp
  keeper_layout.cpp
  last_seen_tracker.cpp
  outcome.cpp
  polygon2d.cpp
  progress_line.cpp
  random_draws.cpp
  scene_projection.cpp
  start_sampler.cpp
  state_layout.cpp)
target_include_directories(vbrl_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vbrl_common PUBLIC vbrl_wire Eigen3::Eigen spdlog::spdlog Threads::Threads)

# The loopback-only configuration, compiled in so a binary works from any directory.
# Re-run the configure step when the XML changes, so a rebuild embeds the new one.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VBRL_DDS_CONFIG})
file(READ ${VBRL_DDS_CONFIG} VBRL_DDS_CONFIG_XML)
configure_file(dds_default_config.h.in ${CMAKE_CURRENT_BINARY_DIR}/dds_default_config.h @ONLY)
target_include_directories(vbrl_common PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

# vbrl_vision (vision/): the image code, OpenCV's users: the blob detector, vision noise, the
# scene's colours. The agents, the trainer and the report tools link it; the server does not.
add_subdirectory(vision)

# vbrl_config_file: the one TOML config file fed into a program's CLI11 options (config_file.h).
find_package(tomlplusplus REQUIRED)
add_library(vbrl_config_file STATIC config_file.cpp)
target_include_directories(vbrl_config_file PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vbrl_config_file PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog PRIVATE tomlplusplus::tomlplusplus)
