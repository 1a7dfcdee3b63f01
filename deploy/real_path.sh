#!/usr/bin/env bash
# deploy/real_path.sh: the whole real-robot path on one machine, robot_emulator playing the
# robot. qserver learns from simulated robots (sim_agent) and, on the same table at the same
# time, from real_agent --learn driving the emulated robot through its MJPEG camera, its UDP
# motor port and its referee (vbrl/referee). Then the learned table's greedy policy drives the
# emulated robot through the real path at d = 0 and d = 0.3, and sim_agent --vision render
# plays the same table on the simulator's own renderer for comparison, on the same starts
# (paired: deploy/path_eval.sh). Everything lands in
# runs/real-<time>/. Loopback only, like every vbrl binary without CYCLONEDDS_URI.
#
# Knobs (environment): VBRL_DOMAIN (default 43; VBRL_COMPARE also uses the next one),
# VBRL_PRESET (qserver --preset, default beyond), VBRL_EPISODES (sim_agent's learning episodes,
# default 3000), VBRL_EVAL_EPISODES (greedy episodes per d and per path, default 30),
# VBRL_EVAL_SEED (the seed of the evaluation starts, default 2026),
# VBRL_SPEED (emulated seconds per wall second, default 4), VBRL_LOOKS (the emulated robots the
# table is evaluated on, ';'-separated, default "default"): default (the emulator's own look),
# hard (robot_emulator --look hard), wheels (both wheels 10% fast), drift (left wheel 5% slow,
# right 5% fast), or NAME:OPTIONS for any robot_emulator options; VBRL_COMPARE=1 also learns
# on simulated robots alone, as many episodes, and evaluates both tables in the simulator
# (500 greedy episodes at d = 0, 0.3 and 1); VBRL_TABLE=FILE evaluates that store's table
# (copied into the run's folder; VBRL_PRESET must be the preset it learned with) instead of
# learning one, e.g. the main job's runs/train-*/vbrl.sqlite; VBRL_DIFFICULTIES (the evaluated
# d, default "0 0.3"); VBRL_AGENT_OPTIONS (real_agent options of the evaluation, deploy/path_eval.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
deploy/setup.sh qserver sim_agent real_agent robot_emulator qctl path_pairs >/dev/null

domain=${VBRL_DOMAIN:-43}
preset=${VBRL_PRESET:-beyond}
episodes=${VBRL_EPISODES:-3000}
eval_episodes=${VBRL_EVAL_EPISODES:-30}
eval_seed=${VBRL_EVAL_SEED:-2026}
speed=${VBRL_SPEED:-4}
IFS=';' read -r -a looks <<<"${VBRL_LOOKS:-default}"
compare=${VBRL_COMPARE:-0}
table=${VBRL_TABLE:-}
read -r -a difficulties <<<"${VBRL_DIFFICULTIES:-0 0.3}"
run=runs/real-$(date +%Y%m%d-%H%M%S)
mkdir -p "$run"
robot=real-path-$$
emulator_options=()
source deploy/path_eval.sh
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT

if [[ -n $table ]]; then  # with its write-ahead log, if the store has one: its newest pages may be there
  cp "$table" "$run/vbrl.sqlite" || exit 2
  [[ ! -f $table-wal ]] || cp "$table-wal" "$run/vbrl.sqlite-wal" || exit 2
fi
build/bin/qserver --store "$run/vbrl.sqlite" --domain "$domain" --preset "$preset" --progress 5 >"$run/qserver.log" 2>&1 &
server_pid=$!

if [[ -n $table ]]; then
  echo "real_path: evaluating $table (preset $preset), DDS domain $domain"
else
  echo "real_path: learning: 8 simulated robots ($episodes episodes) and real_agent --learn through robot_emulator at d = 0.3, preset $preset, DDS domain $domain"
  start_emulator mjpeg 0.3 "$run/emulator-learn.log" --time-limit 30 --seed 11  # a stuck robot learns little after 30 s; starts not the evaluation's
  build/bin/sim_agent --domain "$domain" --count 8 --episodes "$episodes" --seed 1 --json >"$run/sim-learn.json" &
  sims=$!
  agent_command mjpeg --learn
  "${agent[@]}" >"$run/real-learn.log" 2>&1 &
  learner=$!
  wait "$sims"
  kill -TERM "$learner"
  wait "$learner" || true
  stop_emulator
  learned=$(last_json "$run/real-learn.log")
  echo "real_path: the real path learned $(json_field episodes "$learned") episodes ($(json_field goals "$learned") goals) beside $episodes simulated ones"
fi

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

for d in "${difficulties[@]}"; do
  evaluate_render "$d"
  for look in "${looks[@]}"; do
    read -r -a options <<<"$(look_options "$look")"
    evaluate_path mjpeg "$d" "${look%%:*}" "${options[@]}"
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
if [[ $compare == 1 && -z $table ]]; then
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
[[ -n ${comparison:-} ]] && echo "$comparison"
echo "  frame-to-command timing: the 'frames/s | frame age | vision | server round trip' lines in $run/real-*-d*.log"
echo "  server by robot kind: $(grep -o '| real robots .*' "$run/qserver.log" | tail -n 1)"
