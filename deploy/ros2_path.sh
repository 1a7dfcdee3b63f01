#!/usr/bin/env bash
# deploy/ros2_path.sh: greedy success of one learned table through each camera path, against
# the simulator's own renderer: robot_emulator playing the robot over MJPEG and motor lines
# (real_agent --camera --motors), as a ROS 2 robot with sensor_msgs/Image (bgr8, or another
# encoding) or CompressedImage (JPEG) and Twist (real_agent --ros2-camera --ros2-cmd-vel),
# optionally with its odometry feeding the dead reckoning (--ros2-odom), and sim_agent --vision
# render. qserver learns from simulated robots (sim_agent) first; every path then plays the same
# table at each d on the same starts as the render (paired: deploy/path_eval.sh), refereed by
# the emulator (vbrl/referee). Everything lands in runs/ros2-<time>/; the last lines are the
# table of results. Loopback only, like every vbrl binary without CYCLONEDDS_URI.
# The binaries must be built (cmake --build build --target qserver sim_agent real_agent robot_emulator path_pairs).
#
# Knobs (environment): VBRL_DOMAIN (default 146: vbrl's and the emulated robot's ROS domain),
# VBRL_PRESET (qserver --preset, default beyond; rich for a layout that dead-reckons),
# VBRL_EPISODES (sim_agent's learning episodes, default 3000), VBRL_EVAL_EPISODES (greedy
# episodes per d and per path, default 30), VBRL_EVAL_SEED (the seed of the evaluation starts,
# default 2026), VBRL_SPEED (emulated seconds per wall second, default 4), VBRL_DIFFICULTIES
# (default "0 0.3"), VBRL_PATHS (default "render mjpeg image compressed"; also image-ENCODING
# for rgb8, yuyv, yuv422_yuy2, yuv422 or uyvy, and any ROS 2 path with -odom), VBRL_EMULATOR_OPTIONS
# (added to every robot_emulator, e.g. "--wheel-error-left -5 --wheel-error-right 5"),
# VBRL_TOGETHER=1 (the paths of one d run at the same time, each its own robot and ROS domain,
# VBRL_DOMAIN + 1, + 2, ...: faster, but they share the machine's load).
set -euo pipefail
cd "$(dirname "$0")/.."
for b in qserver sim_agent real_agent robot_emulator path_pairs; do
  [[ -x build/bin/$b ]] || { echo "ros2_path: build/bin/$b is missing: cmake --build build --target $b" >&2; exit 2; }
done

domain=${VBRL_DOMAIN:-146}
preset=${VBRL_PRESET:-beyond}
episodes=${VBRL_EPISODES:-3000}
eval_episodes=${VBRL_EVAL_EPISODES:-30}
eval_seed=${VBRL_EVAL_SEED:-2026}
speed=${VBRL_SPEED:-4}
read -r -a difficulties <<<"${VBRL_DIFFICULTIES:-0 0.3}"
read -r -a paths <<<"${VBRL_PATHS:-render mjpeg image compressed}"
read -r -a emulator_options <<<"${VBRL_EMULATOR_OPTIONS:-}"
run=runs/ros2-$(date +%Y%m%d-%H%M%S)
mkdir -p "$run"
robot=ros2-path-$$
source deploy/path_eval.sh
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT
for p in "${paths[@]}"; do [[ $p == render ]] || check_path "$p"; done

build/bin/qserver --store "$run/vbrl.sqlite" --domain "$domain" --preset "$preset" --progress 5 >"$run/qserver.log" 2>&1 &
echo "ros2_path: learning: 8 simulated robots, $episodes episodes, preset $preset, DDS domain $domain"
build/bin/sim_agent --domain "$domain" --count 8 --episodes "$episodes" --seed 1 --json >"$run/sim-learn.json"

for d in "${difficulties[@]}"; do
  [[ " ${paths[*]} " == *" render "* ]] && evaluate_render "$d"  # first: its trace is what the pairing is checked against
  emulated=()
  for path in "${paths[@]}"; do [[ $path == render ]] || emulated+=("$path"); done
  if [[ ${VBRL_TOGETHER:-0} == 1 ]]; then
    evaluate_paths_together "$d" "${emulated[@]}"
  else
    for path in "${emulated[@]}"; do evaluate_path "$path" "$d" "$path"; done
  fi
done

echo
echo "ros2_path results ($run), greedy, $eval_episodes episodes per d and path (evaluation seed $eval_seed), preset $preset, $episodes learning episodes"
for r in "${results[@]}"; do echo "  $r"; done
