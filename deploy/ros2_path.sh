#!/usr/bin/env bash
# deploy/ros2_path.sh: greedy success of one learned table through each camera path, against
# the simulator's own renderer: robot_emulator playing the robot over MJPEG and motor lines
# (real_agent --camera --motors), as a ROS 2 robot with sensor_msgs/Image (bgr8) or
# CompressedImage (JPEG) and Twist (real_agent --ros2-camera --ros2-cmd-vel), optionally with
# its odometry feeding the dead reckoning (--ros2-odom), and sim_agent --vision render. qserver
# learns from simulated robots (sim_agent) first; every path then plays the same table at each
# d, refereed by the emulator (vbrl/referee). Everything lands in runs/ros2-<time>/; the last
# lines are the table of results. Loopback only, like every vbrl binary without CYCLONEDDS_URI.
# The binaries must be built (cmake --build build --target qserver sim_agent real_agent robot_emulator).
#
# Knobs (environment): VBRL_DOMAIN (default 146: vbrl's and the emulated robot's ROS domain),
# VBRL_PRESET (qserver --preset, default beyond; rich for a layout that dead-reckons),
# VBRL_EPISODES (sim_agent's learning episodes, default 3000), VBRL_EVAL_EPISODES (greedy
# episodes per d and per path, default 30), VBRL_SPEED (emulated seconds per wall second,
# default 4), VBRL_DIFFICULTIES (default "0 0.3"), VBRL_PATHS (default "mjpeg image compressed
# render"; also image-odom and compressed-odom), VBRL_EMULATOR_OPTIONS (added to every
# robot_emulator, e.g. "--wheel-error-left -5 --wheel-error-right 5").
set -euo pipefail
cd "$(dirname "$0")/.."
for b in qserver sim_agent real_agent robot_emulator; do
  [[ -x build/bin/$b ]] || { echo "ros2_path: build/bin/$b is missing: cmake --build build --target $b" >&2; exit 2; }
done

domain=${VBRL_DOMAIN:-146}
preset=${VBRL_PRESET:-beyond}
episodes=${VBRL_EPISODES:-3000}
eval_episodes=${VBRL_EVAL_EPISODES:-30}
speed=${VBRL_SPEED:-4}
read -r -a difficulties <<<"${VBRL_DIFFICULTIES:-0 0.3}"
read -r -a paths <<<"${VBRL_PATHS:-mjpeg image compressed render}"
read -r -a emulator_options <<<"${VBRL_EMULATOR_OPTIONS:-}"
run=runs/ros2-$(date +%Y%m%d-%H%M%S)
mkdir -p "$run"
unset CYCLONEDDS_URI
robot=ros2-path-$$
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT

for p in "${paths[@]}"; do
  case $p in mjpeg | image | compressed | image-odom | compressed-odom | render) ;;
    *) echo "ros2_path: unknown path '$p' in VBRL_PATHS (mjpeg, image, compressed, image-odom, compressed-odom, render)" >&2; exit 2 ;;
  esac
done

json_field() { jq -r --arg field "$1" '.[$field]' <<<"$2"; }  # field json-line: one field of a --json line
# percent PART WHOLE: 100 * PART / WHOLE as "%5.1f%%" (0 when WHOLE is 0), "n/a" when either is no number.
percent() {
  local value
  if value=$(jq -n --argjson part "$1" --argjson whole "$2" 'if $whole == 0 then 0 else 100 * $part / $whole end' 2>/dev/null); then
    printf '%5.1f%%' "$value"
  else
    printf '%6s' n/a
  fi
}

build/bin/qserver --store "$run/vbrl.sqlite" --domain "$domain" --preset "$preset" --progress 5 >"$run/qserver.log" 2>&1 &
echo "ros2_path: learning: 8 simulated robots, $episodes episodes, preset $preset, DDS domain $domain"
build/bin/sim_agent --domain "$domain" --count 8 --episodes "$episodes" --seed 1 --json >"$run/sim-learn.json"

# emulate PATH D OUT: robot_emulator for one path at difficulty d, the referee of $robot; for
# mjpeg sets camera and motors from the line it prints once it listens.
emulate() {
  local path=$1 d=$2 out=$3 robot_options=()
  case $path in
    mjpeg) ;;
    image*) robot_options=(--ros2 --ros2-domain "$domain" --ros2-image raw --ros2-encoding bgr8 --wait-client) ;;
    compressed*) robot_options=(--ros2 --ros2-domain "$domain" --ros2-image compressed --wait-client) ;;
  esac
  build/bin/robot_emulator --referee --domain "$domain" --referee-robot "$robot" --difficulty "$d" --speed "$speed" --time-limit 60 \
    --seed 11 --json "${robot_options[@]}" "${emulator_options[@]}" >"$out" 2>&1 &
  emulator_pid=$!
  for _ in $(seq 200); do
    if [[ $path != mjpeg ]] && grep -q 'ROS 2 domain' "$out"; then return 0; fi
    if line=$(grep -m1 -o 'camera [^ ]* motors [^ ]*' "$out"); then
      read -r _ camera _ motors <<<"$line"
      return 0
    fi
    sleep 0.05
  done
  echo "ros2_path: robot_emulator did not start: $(cat "$out")" >&2
  exit 1
}
# drive PATH OUT: real_agent on the emulated robot through one path, greedy, refereed.
drive() {
  local path=$1 out=$2 robot_options=()
  case $path in
    mjpeg) robot_options=(--camera "$camera" --motors "$motors") ;;
    image*) robot_options=(--ros2-domain "$domain" --ros2-camera /camera/image_raw --ros2-cmd-vel /cmd_vel) ;;
    compressed*) robot_options=(--ros2-domain "$domain" --ros2-camera /camera/image_raw/compressed --ros2-cmd-vel /cmd_vel) ;;
  esac
  [[ $path == *-odom ]] && robot_options+=(--ros2-odom /odom)
  build/bin/real_agent --domain "$domain" --agent-id "$robot" --time-scale "$speed" --json --referee --episodes "$eval_episodes" \
    --duration 100000 "${robot_options[@]}" >"$out" 2>&1
}

results=()
for d in "${difficulties[@]}"; do
  for path in "${paths[@]}"; do
    if [[ $path == render ]]; then
      sim=$(build/bin/sim_agent --domain "$domain" --eval --difficulty "$d" --episodes "$eval_episodes" --count 8 --seed 2026 \
        --vision render --json | tail -n 1)
      echo "$sim" >"$run/render-d$d.json"
      results+=("$(printf 'd = %-4s %-16s %s of %s (%s)' "$d" "sim render" "$(json_field goals "$sim")" "$(json_field episodes "$sim")" \
        "$(percent "$(json_field success_rate "$sim")" 1)")")
      continue
    fi
    emulate "$path" "$d" "$run/emulator-$path-d$d.log"
    drive "$path" "$run/real-$path-d$d.log" || true
    real=$(tail -n 1 "$run/real-$path-d$d.log")
    kill -TERM "$emulator_pid"
    wait "$emulator_pid" || true
    emulated=$(tail -n 1 "$run/emulator-$path-d$d.log")
    n=$(json_field episodes "$real")
    results+=("$(printf 'd = %-4s %-16s %s of %s (%s)   frame to command p50 %s ms, p99 %s ms   odometry frames %s' \
      "$d" "$path" "$(json_field goals "$real")" "$n" "$(percent "$(json_field goals "$real")" "$n")" \
      "$(jq -r '.frame_to_line_ms.p50 | . * 100 | round / 100' <<<"$emulated")" \
      "$(jq -r '.frame_to_line_ms.p99 | . * 100 | round / 100' <<<"$emulated")" "$(json_field odometry_frames "$real")")")
    echo "ros2_path: ${results[-1]}"
  done
done

echo
echo "ros2_path results ($run), greedy, $eval_episodes episodes per d and path, preset $preset, $episodes learning episodes"
for r in "${results[@]}"; do echo "  $r"; done
