# vbrl: vision-based reinforcement learning of ball shooting (Asada et al.), over Cyclone DDS.
# Layout: common/ (state space, camera, vision, DDS wrappers), idl/ (wire types),
# robot_agent/ (simulator, sim_agent, real_agent), server/ (Q learning, qserver, qctl), tests/.
cmake_minimum_required(VERSION 3.22)
project(vbrl VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(CycloneDDS REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

# The loopback-only DDS configuration every binary falls back to when CYCLONEDDS_URI is unset.
set(VBRL_DDS_CONFIG ${CMAKE_SOURCE_DIR}/deploy/cyclonedds-loopback.xml)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(robot_agent)
add_subdirectory(server)

enable_testing()
add_subdirectory(tests)
if(EXISTS ${CMAKE_SOURCE_DIR}/report/CMakeLists.txt)
  add_subdirectory(report)
endif()
if(benchmark_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
