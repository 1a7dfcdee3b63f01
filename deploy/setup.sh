#!/usr/bin/env bash
# deploy/setup.sh [TARGET...]: installs vbrl's Debian 12 packages if any is missing, then
# configures and builds (Release) into build/: the given targets, or everything (binaries,
# tests, benchmarks, report tools), and installs the browser test's npm packages
# (tests/browser, npm ci into its node_modules/). Safe to run again: it only does what is not
# done yet.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config cyclonedds-dev cyclonedds-tools libeigen3-dev libopencv-dev
  libcli11-dev libspdlog-dev nlohmann-json3-dev libtomlplusplus-dev libsqlite3-dev libgtest-dev libbenchmark-dev openssl
  jq  # tests/multi_host.sh reads qctl's JSON
  clang libclang-rt-14-dev llvm  # deploy/fuzz.sh: clang, libFuzzer's runtime, llvm-symbolizer for its traces
  libcpp-httplib-dev             # vbrl_dashboard's HTTP server
  chromium nodejs                # the dashboard's browser test (tests/browser: playwright-core drives chromium)
  dpkg-dev curl                  # tests/package.sh: dpkg-shlibdeps for the .deb's Depends, curl for the installed page
  python3                        # research/failure_traces: reads learn_in_process traces
  python3-rosidl rosidl-tools python3-catkin-pkg python3-empy ros-sensor-msgs ros-geometry-msgs ros-nav-msgs ros-std-msgs  # idl/ros2: ROS 2 types from their .msg (rosidl translate)
  python3-matplotlib)            # report/plots.py draws every figure (learning_curve, draw_paths, reproduce.sh)
# npm comes with some builds of nodejs (NodeSource's); Debian's own is a package of its own.
command -v npm >/dev/null || packages+=(npm)
# Packages only one script needs (deploy/profile.sh: linux-perf), named by that script.
read -r -a extra <<<"${VBRL_SETUP_EXTRA:-}"
packages+=("${extra[@]}")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
if ! cmake --build build -j"$(nproc)" "${targets[@]}" >build/build.log 2>&1; then
  tail -n 60 build/build.log >&2
  echo "setup: build failed (full log: build/build.log)" >&2
  exit 1
fi
browser_tests=tests/browser
if [[ ! -d $browser_tests/node_modules || $browser_tests/package-lock.json -nt $browser_tests/node_modules ]]; then
  (cd "$browser_tests" && npm ci --no-audit --no-fund >/dev/null) || { echo "setup: npm ci in $browser_tests failed" >&2; exit 1; }
fi
echo "setup: built ${*:-everything} in build/"

