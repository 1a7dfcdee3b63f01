# vbrl: vision-based reinforcement learning of ball shooting (Asada et al.), over Cyclone DDS.
# The layers, each a folder and a library, every dependency pointing down:
#   idl/          vbrl_wire     the DDS types (idlc)
#   common/       vbrl_common   states, actions, camera, outcomes, DDS wrappers: both sides of the wire
#   common/vision vbrl_vision   images to features (OpenCV): the agents' and tools' side, not the server's
#   robot_agent/  vbrl_robot    the agent's side, in rooms (robot_agent/CMakeLists.txt): link/ sim/ real/
#                               referee/ calibrate/ emulator/; sim_agent, real_agent, referee, robot_emulator
#   server/       vbrl_server   Q learning, curriculum, store; qserver, qctl
#   trainer/      vbrl_trainer  in-process learning, evaluation, the policy search; qrefine
#   research/     vbrl_research probes of what a table can hold (expert copy, orbit table)
#   report/       vbrl_report   figures and docs/RESULTS.md from the runs' raw output
#   dashboard/                  vbrl_dashboard, the live web page of a domain
#   bench/, tests/              benchmarks and tests (options VBRL_BENCHMARKS, VBRL_TESTS)
#   tests/fuzz/                 libFuzzer targets (option VBRL_FUZZ, clang; deploy/fuzz.sh)
# Includes are rooted at the repository: #include "server/learner.h".
cmake_minimum_required(VERSION 3.22)
project(vbrl VERSION 0.1.0 LANGUAGES C CXX)

option(VBRL_TESTS "Build the tests (needs GoogleTest)" ON)
option(VBRL_TOOLS "Build the trainer, research and report tools" ON)
option(VBRL_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
option(VBRL_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; deploy/fuzz.sh builds them in build-fuzz/)" OFF)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wpedantic)
if(VBRL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VBRL_FUZZ needs clang and clang++ (libFuzzer), not ${CMAKE_C_COMPILER_ID}/${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++, as deploy/fuzz.sh does")
  endif()
  # Every library is instrumented for libFuzzer's coverage and checked by AddressSanitizer and
  # UBSan (undefined behaviour aborts, so the fuzzer records it as a crash); -O1 after the build
  # type's flags, so a Debug build (deploy/fuzz.sh: asserts on) still runs fast.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
endif()
include(GNUInstallDirs)
# What `cmake --install` adds beside the binaries (each folder installs its own): configurations,
# systemd units, docs; VBRL_INSTALL_DATADIR and VBRL_INSTALL_DASHBOARDDIR for the folders.
include(cmake/vbrl_install.cmake)

find_package(CycloneDDS REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

# The loopback-only DDS configuration every binary falls back to when CYCLONEDDS_URI is unset.
set(VBRL_DDS_CONFIG ${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(robot_agent)
add_subdirectory(server)
add_subdirectory(dashboard)
if(VBRL_TOOLS)
  add_subdirectory(trainer)
  add_subdirectory(research)
  add_subdirectory(report)
endif()
if(VBRL_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(VBRL_TESTS)
  if(NOT VBRL_TOOLS)
    message(FATAL_ERROR "VBRL_TESTS needs VBRL_TOOLS (the tests run the trainer and report tools)")
  endif()
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VBRL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The .deb of what is installed (cmake/vbrl_package.cmake).
include(cmake/vbrl_package.cmake)
