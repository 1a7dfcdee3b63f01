# deploy/path_eval.sh: the evaluation loop that deploy/real_path.sh and deploy/ros2_path.sh
# share (sourced, not run): one learned table's greedy policy driving robot_emulator through
# one camera path (real_agent on MJPEG and motor lines, or on ROS 2 topics), and the same
# table played by sim_agent --vision render, on paired starts: the emulator and sim_agent
# both draw their starts with start_sampler.h from one std::mt19937_64 seeded with
# $eval_seed, so episode k is the same robot and ball pose on both. The emulator's own
# summary counts the evaluated episodes (exactly $eval_episodes, starts 1..N of that
# sequence: it waits for its camera client before the first); real_agent's count is kept
# beside it as a check. Each cell also checks the pairing: the ball's place at each
# episode's first frame in the emulator's ground truth (--log) against sim_agent's trace
# (--trace) of the render cell at the same d, and compares the two start by start: the starts
# only one of them scored and McNemar's exact p (report/path_pairs: at 200 starts, two paths
# that differ only in timing can part by several points; a p well above 0.05 says a gap is
# that). Loopback only (CYCLONEDDS_URI unset).
#
# The sourcing script sets: domain (vbrl's DDS domain), ros_domain (the emulated robot's ROS
# domain; default: domain), speed (emulated seconds per wall second), robot (the refereed
# robot's name), run (the run's folder), eval_seed, eval_episodes, and the array
# emulator_options (added to every robot_emulator). Results are appended to the array
# `results`, one line a cell. VBRL_AGENT_OPTIONS (environment): real_agent options added to
# every evaluating real_agent, for what the robot's owner knows of its camera, e.g.
# "--lens-k1 -0.12" for robot_emulator --look hard's lens, or --min-level and --min-margin.

unset CYCLONEDDS_URI
results=()
read -r -a agent_options <<<"${VBRL_AGENT_OPTIONS:-}"
ros_domain=${ros_domain:-$domain}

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

last_json() { grep '^{' "$1" | tail -n 1 || true; }  # FILE: its last --json line (empty: none)

# The camera paths a cell can take: mjpeg, image (sensor_msgs/Image, bgr8, or image-ENC for
# rgb8, yuyv, yuv422_yuy2, yuv422, uyvy), compressed (CompressedImage JPEG); image* and
# compressed with -odom: odometry feeds the dead reckoning (--ros2-odom).
check_path() {
  case ${1%-odom} in
    mjpeg | compressed | image | image-bgr8 | image-rgb8 | image-yuyv | image-yuv422_yuy2 | image-yuv422 | image-uyvy) ;;
    *) echo "path_eval: unknown path '$1' (mjpeg, image[-ENCODING], compressed, each ROS 2 one with -odom too)" >&2; exit 2 ;;
  esac
  [[ $1 == mjpeg-odom ]] && { echo "path_eval: mjpeg has no odometry (mjpeg-odom)" >&2; exit 2; }
  return 0
}
encoding_of() {  # PATH: the Image encoding of an image path
  local p=${1%-odom}
  [[ $p == image ]] && echo bgr8 || echo "${p#image-}"
}

# start_emulator PATH D OUT [robot_emulator options...]: robot_emulator as the referee of
# $robot at difficulty D, playing the robot through PATH; returns once it listens, having set
# camera and motors for mjpeg. Sets emulator_pid.
start_emulator() {
  local path=$1 d=$2 out=$3 robot_options=()
  shift 3
  case $path in
    image*) robot_options=(--ros2 --ros2-domain "$ros_domain" --ros2-image raw --ros2-encoding "$(encoding_of "$path")") ;;
    compressed*) robot_options=(--ros2 --ros2-domain "$ros_domain" --ros2-image compressed) ;;
  esac
  build/bin/robot_emulator --referee --domain "$domain" --referee-robot "$robot" --difficulty "$d" --speed "$speed" --json \
    "${robot_options[@]}" "${emulator_options[@]}" "$@" >"$out" 2>&1 &
  emulator_pid=$!
  for _ in $(seq 200); do
    if [[ $path != mjpeg ]] && grep -q 'ROS 2 domain' "$out"; then return 0; fi
    if line=$(grep -m1 -o 'camera [^ ]* motors [^ ]*' "$out"); then
      read -r _ camera _ motors <<<"$line"
      return 0
    fi
    sleep 0.05
  done
  echo "path_eval: robot_emulator did not start: $(cat "$out")" >&2
  exit 1
}
stop_emulator() {
  kill -TERM "$emulator_pid" 2>/dev/null || true
  wait "$emulator_pid" || true
}

# agent_command PATH [real_agent options...]: sets the array `agent` to the command of a
# real_agent on the emulated robot through PATH, refereed (run it in the background to have
# its pid for a signal).
agent_command() {
  local path=$1 robot_options=()
  shift
  case $path in
    mjpeg) robot_options=(--camera "$camera" --motors "$motors") ;;
    image*) robot_options=(--ros2-domain "$ros_domain" --ros2-camera /camera/image_raw --ros2-cmd-vel /cmd_vel) ;;
    compressed*) robot_options=(--ros2-domain "$ros_domain" --ros2-camera /camera/image_raw/compressed --ros2-cmd-vel /cmd_vel) ;;
  esac
  [[ $path == *-odom ]] && robot_options+=(--ros2-odom /odom)
  agent=(build/bin/real_agent --domain "$domain" --agent-id "$robot" --time-scale "$speed" --json --referee --duration 100000
    "${robot_options[@]}" "$@")
}
# drive PATH OUT [real_agent options...]: that real_agent, to its end, its output to OUT.
drive() {
  local out=$2
  agent_command "$1" "${@:3}"
  "${agent[@]}" >"$out" 2>&1
}

# emulator_balls CSV: "episode ball_x ball_y" (to 0.001) at each episode's first frame of a
# robot_emulator --log file; sim_balls CSV: the same of a sim_agent --trace file, its
# run_episode (the start's index from 0) counted from 1, and the ball in its last two columns
# (the state labels before them are quoted and may hold commas). Both sorted as join wants.
emulator_balls() {
  awk -F, 'NR > 1 && !seen[$2]++ { printf "%d %.3f %.3f\n", $2, $6, $7 }' "$1" | sort -k1,1
}
sim_balls() {
  awk -F, 'NR > 1 && !seen[$1]++ { printf "%d %.3f %.3f\n", $1 + 1, $(NF - 1), $NF }' "$1" | sort -k1,1
}
# paired_starts EMULATOR_CSV SIM_TRACE: "K of N starts paired": of the emulator's N episodes,
# those whose ball stood where it stood in the render's episode of the same number (to 0.01
# field units; another start's ball is many units away).
paired_starts() {
  local n same
  n=$(emulator_balls "$1" | wc -l)
  same=$(join <(emulator_balls "$1") <(sim_balls "$2") | awk 'function abs(v) { return v < 0 ? -v : v }
    abs($2 - $4) <= 0.01 && abs($3 - $5) <= 0.01' | wc -l)  # the two files print 6 significant digits, not always the same last one
  echo "$same of $n starts paired"
}
# outcome_pairs EMULATOR_CSV SIM_TRACE: "only this path scored A, only the render B (McNemar p P)".
outcome_pairs() {
  local pairs
  pairs=$(build/bin/path_pairs --emulator "$1" --trace "$2" --json) || { echo "no outcome pairs"; return 0; }
  printf 'only this path scored %s, only the render %s (McNemar p %.3f)' "$(json_field only_emulator "$pairs")" \
    "$(json_field only_simulator "$pairs")" "$(json_field mcnemar_p "$pairs")"
}

# evaluate_render D: sim_agent --vision render on the table at D over the paired starts.
evaluate_render() {
  local d=$1 sim
  sim=$(build/bin/sim_agent --domain "$domain" --eval --difficulty "$d" --episodes "$eval_episodes" --count 8 --seed "$eval_seed" \
    --vision render --trace "$run/render-d$d.csv" --json | tail -n 1)
  echo "$sim" >"$run/render-d$d.json"
  results+=("$(printf 'd = %-4s %-18s %s of %s (%s)' "$d" "sim render" "$(json_field goals "$sim")" "$(json_field episodes "$sim")" \
    "$(percent "$(json_field success_rate "$sim")" 1)")")
}

# evaluate_path PATH D NAME [robot_emulator options...]: real_agent through PATH at D on the
# paired starts, the emulator refereeing; one result line under NAME, also kept in
# $run/result-d$D-$NAME.txt (evaluate_paths_together reads it from there).
evaluate_path() {
  local path=$1 d=$2 name=$3 real emulated n pairing=""
  shift 3
  start_emulator "$path" "$d" "$run/emulator-$name-d$d.log" --time-limit 60 --seed "$eval_seed" --episodes "$eval_episodes" --wait-client \
    --log "$run/emulator-$name-d$d.csv" "$@"  # the 60 s of docs/EVALUATION.md, as sim_agent
  drive "$path" "$run/real-$name-d$d.log" --episodes "$eval_episodes" "${agent_options[@]}" || true
  stop_emulator
  real=$(last_json "$run/real-$name-d$d.log")  # not tail: FFmpeg may note the stream's end after it
  emulated=$(last_json "$run/emulator-$name-d$d.log")
  echo "$real" >"$run/real-$name-d$d.json"
  n=$(json_field episodes "$emulated")
  [[ -f $run/render-d$d.csv ]] &&
    pairing="   $(paired_starts "$run/emulator-$name-d$d.csv" "$run/render-d$d.csv"): $(outcome_pairs "$run/emulator-$name-d$d.csv" "$run/render-d$d.csv")"
  results+=("$(printf 'd = %-4s %-18s %s of %s (%s)   real_agent counted %s of %s   frames %s of %s sent   frame to command p50 %s ms, p99 %s ms%s' \
    "$d" "$name" "$(json_field goals "$emulated")" "$n" "$(percent "$(json_field goals "$emulated")" "$n")" \
    "$(json_field goals "$real")" "$(json_field episodes "$real")" "$(json_field frames "$real")" "$(json_field frames_sent "$emulated")" \
    "$(jq -r '.frame_to_line_ms.p50 | . * 100 | round / 100' <<<"$emulated")" \
    "$(jq -r '.frame_to_line_ms.p99 | . * 100 | round / 100' <<<"$emulated")" "$pairing")")
  echo "${results[-1]}" >"$run/result-d$d-$name.txt"
  echo "path_eval: ${results[-1]}"
}

# evaluate_paths_together D PATH...: evaluate_path for each PATH at D at the same time (a
# faster run on a machine with cores to spare; the paths then share its load), each on a
# robot of its own (name $robot-K) and, for ROS 2, a ROS domain of its own ($ros_domain + K,
# K from 1), all against the one server.
evaluate_paths_together() {
  local d=$1 k=0 pids=() path
  shift
  for path in "$@"; do
    k=$((k + 1))
    (robot=$robot-$k; ros_domain=$((ros_domain + k)); evaluate_path "$path" "$d" "$path") &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid" || true; done
  for path in "$@"; do results+=("$(cat "$run/result-d$d-$path.txt")"); done
}
