#!/usr/bin/env bash
# deploy/real_path.sh: the whole real-robot path on one machine, robot_emulator playing the
# robot. qserver learns from simulated robots (sim_agent) and, on the same table at the same
# time, from real_agent --learn driving the emulated robot through its MJPEG camera, its UDP
# motor port and its referee (vbrl/referee). Then the learned table's greedy policy drives the
# emulated robot through the real path at d = 0 and d = 0.3, and sim_agent --vision render
# plays the same table on the simulator's own renderer for comparison. Everything lands in
# runs/real-<time>/. Loopback only, like every vbrl binary without CYCLONEDDS_URI.
#
# Knobs (environment): VBRL_DOMAIN (default 43; VBRL_COMPARE also uses the next one),
# VBRL_PRESET (qserver --preset, default beyond), VBRL_EPISODES (sim_agent's learning episodes,
# default 3000), VBRL_EVAL_EPISODES (greedy episodes per d and per path, default 30),
# VBRL_SPEED (emulated seconds per wall second, default 4), VBRL_LOOKS (the emulated robots the
# table is evaluated on, ';'-separated, default "default"): default (the emulator's own look),
# hard (robot_emulator --look hard), wheels (both wheels 10% fast), drift (left wheel 5% slow,
# right 5% fast), or NAME:OPTIONS for any robot_emulator options; VBRL_COMPARE=1 also learns
# on simulated robots alone, as many episodes, and evaluates both tables in the simulator
# (500 greedy episodes at d = 0, 0.3 and 1).
set -euo pipefail
cd "$(dirname "$0")/.."
deploy/setup.sh qserver sim_agent real_agent robot_emulator qctl >/dev/null

domain=${VBRL_DOMAIN:-43}
preset=${VBRL_PRESET:-beyond}
episodes=${VBRL_EPISODES:-3000}
eval_episodes=${VBRL_EVAL_EPISODES:-30}
speed=${VBRL_SPEED:-4}
IFS=';' read -r -a looks <<<"${VBRL_LOOKS:-default}"
compare=${VBRL_COMPARE:-0}
run=runs/real-$(date +%Y%m%d-%H%M%S)
mkdir -p "$run"
unset CYCLONEDDS_URI
robot=real-path-$$
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT

build/bin/qserver --store "$run/vbrl.sqlite" --domain "$domain" --preset "$preset" --progress 5 >"$run/qserver.log" 2>&1 &
server_pid=$!

# emulator OUT D LIMIT [OPTIONS...]: starts robot_emulator as the referee of $robot at
# difficulty D, episodes timed up after LIMIT emulated seconds; sets camera and motors from
# the line it prints once it listens.
emulator() {
  local out=$1 d=$2 limit=$3
  shift 3
  build/bin/robot_emulator --referee --domain "$domain" --referee-robot "$robot" --difficulty "$d" --speed "$speed" \
    --time-limit "$limit" --seed 11 "$@" >"$out" 2>&1 &
  emulator_pid=$!
  for _ in $(seq 200); do
    if line=$(grep -m1 -o 'camera [^ ]* motors [^ ]*' "$out"); then
      read -r _ camera _ motors <<<"$line"
      return 0
    fi
    sleep 0.05
  done
  echo "real_path: robot_emulator did not start: $(cat "$out")" >&2
  exit 1
}
real_agent() {
  build/bin/real_agent --domain "$domain" --agent-id "$robot" --camera "$camera" --motors "$motors" --time-scale "$speed" --json "$@"
}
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

echo "real_path: learning: 8 simulated robots ($episodes episodes) and real_agent --learn through robot_emulator at d = 0.3, preset $preset, DDS domain $domain"
emulator "$run/emulator-learn.log" 0.3 30  # a stuck robot learns little after 30 s
build/bin/sim_agent --domain "$domain" --count 8 --episodes "$episodes" --seed 1 --json >"$run/sim-learn.json" &
sims=$!
build/bin/real_agent --domain "$domain" --agent-id "$robot" --camera "$camera" --motors "$motors" --time-scale "$speed" --json --learn \
  --duration 100000 >"$run/real-learn.log" 2>&1 &
learner=$!
wait "$sims"
kill -TERM "$learner"
wait "$learner" || true
kill -TERM "$emulator_pid"
wait "$emulator_pid" || true
learned=$(tail -n 1 "$run/real-learn.log")
echo "real_path: the real path learned $(json_field episodes "$learned") episodes ($(json_field goals "$learned") goals) beside $episodes simulated ones"

# look_options NAME[:OPTIONS]: the robot_emulator options of one evaluation look.
look_options() {
  case $1 in
    default) echo "" ;;
    hard) echo "--look hard" ;;
    wheels) echo "--wheel-error 10" ;;
    drift) echo "--wheel-error-left -5 --wheel-error-right 5" ;;
    *:*) echo "${1#*:}" ;;
    *) echo "real_path: unknown look '$1' in VBRL_LOOKS (default, hard, wheels, drift or NAME:OPTIONS)" >&2; exit 2 ;;
  esac
}
for look in "${looks[@]}"; do look_options "$look" >/dev/null; done

results=()
for d in 0 0.3; do
  sim=$(build/bin/sim_agent --domain "$domain" --eval --difficulty "$d" --episodes "$eval_episodes" --count 8 --seed 2026 \
    --vision render --json | tail -n 1)
  echo "$sim" >"$run/sim-render-d$d.json"
  for look in "${looks[@]}"; do
    name=${look%%:*}
    read -r -a options <<<"$(look_options "$look")"
    emulator "$run/emulator-$name-d$d.log" "$d" 60 --json "${options[@]}"  # the 60 s of docs/EVALUATION.md, as sim_agent
    real_agent --referee --episodes "$eval_episodes" --duration 100000 >"$run/real-$name-d$d.log" 2>&1
    real=$(tail -n 1 "$run/real-$name-d$d.log")
    echo "$real" >"$run/real-$name-d$d.json"
    kill -TERM "$emulator_pid"
    wait "$emulator_pid" || true
    emulated=$(tail -n 1 "$run/emulator-$name-d$d.log")
    n=$(json_field episodes "$real")
    results+=("$(printf 'd = %-4s %-8s real path %s of %s (%s)   sim_agent --vision render %s   frame to motor line p50 %s ms, p99 %s ms' \
      "$d" "$name" "$(json_field goals "$real")" "$n" "$(percent "$(json_field goals "$real")" "$n")" \
      "$(percent "$(json_field success_rate "$sim")" 1)" "$(jq -r '.frame_to_line_ms.p50 | . * 100 | round / 100' <<<"$emulated")" \
      "$(jq -r '.frame_to_line_ms.p99 | . * 100 | round / 100' <<<"$emulated")")")
  done
done
# sim_successes DOMAIN: greedy success of that domain's server's table in the simulator
# (geometric vision), 500 episodes at each d, as "d = 0 P%, d = 0.3 P%, d = 1 P%".
sim_successes() {
  local out="" d rate
  for d in 0 0.3 1; do
    rate=$(build/bin/sim_agent --domain "$1" --eval --difficulty "$d" --episodes 500 --count 8 --seed 2026 --json | tail -n 1)
    out+="${out:+, }d = $d $(percent "$(json_field success_rate "$rate")" 1)"
  done
  echo "$out"
}
if [[ $compare == 1 ]]; then
  mixed=$(sim_successes "$domain")
  echo "real_path: learning again on simulated robots alone, $episodes episodes, DDS domain $((domain + 1))"
  build/bin/qserver --store "$run/sim-only.sqlite" --domain "$((domain + 1))" --preset "$preset" --progress 5 >"$run/qserver-sim-only.log" 2>&1 &
  alone_pid=$!
  build/bin/sim_agent --domain "$((domain + 1))" --count 8 --episodes "$episodes" --seed 1 --json >"$run/sim-only-learn.json"
  alone=$(sim_successes "$((domain + 1))")
  kill -TERM "$alone_pid"
  wait "$alone_pid" || true
  comparison=$(printf '  learning, greedy in the simulator (500 episodes per d):\n    mixed (%s simulated + %s real-path episodes): %s\n    simulated alone (%s episodes):%*s%s' \
    "$episodes" "$(json_field episodes "$learned")" "$mixed" "$episodes" 19 "" "$alone")
fi
kill -TERM "$server_pid"
wait "$server_pid" || true
trap - EXIT

echo
echo "real_path results ($run), greedy, $eval_episodes episodes per d, look and path"
for r in "${results[@]}"; do echo "  $r"; done
[[ $compare == 1 ]] && echo "$comparison"
echo "  frame-to-command timing: the 'frames/s | frame age | vision | server round trip' lines in $run/real-*-d*.log"
echo "  server by robot kind: $(grep -o '| real robots .*' "$run/qserver.log" | tail -n 1)"
