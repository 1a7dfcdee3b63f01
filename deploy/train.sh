#!/usr/bin/env bash
# deploy/train.sh: vbrl's main job. Sets up if needed, then qserver and several simulated
# robots learn to shoot from scratch with LEM (a progress line with rate and time left), qrefine
# searches the learned table's greedy policy in the simulator (trainer/policy_search.h) and the
# server takes the searched table, then the greedy policy is evaluated on 500 seeded starts at
# each difficulty d (docs/EVALUATION.md) = 0, 0.3, 0.6, 1 and a learning-curve PNG is written. Everything of
# the run lands in runs/train-<time>/.
#
# Knobs (environment): VBRL_DOMAIN (DDS domain, default 42), VBRL_SEED (default 1),
# VBRL_PROCS x VBRL_ROBOTS simulated robots (default 1 x 32), VBRL_EPISODES (learning
# episodes in all, shared between the processes, default 45000 for the four rich-far presets, else 15000),
# VBRL_EVAL_EPISODES (default 500), VBRL_VISION (geometric or render, default geometric for
# learning; evaluation uses the same), VBRL_PRESET (qserver --preset: rich-far-wary, the default,
# rich-far-hold wary of what it has not seen yet (three sightings running to take it); rich-far-hold,
# rich-far-gate whose memory holds a known object against four misread frames; rich-far-gate,
# rich-far with the gated memory and state; rich-far, rich from optimistic values with gamma 0.97; beyond, on the paper's 319 states; rich,
# SARSA(lambda) on the bearing=6,walls=1 states; rich-optimistic; rich-319, rich's learning on
# the paper's 319 states; paper), VBRL_SEARCH_TRIES (the policy search's candidate changes,
# default 600, rich-* 1500; 0 skips the search), VBRL_SEARCH_STARTS (its training starts at
# d = 1, default 600, rich-* 1200), VBRL_SEARCH_PRIMITIVES (its work budget, default none,
# rich-* 110 million primitives; see trainer/policy_search.h).
# Progress (common/progress_line.h): on a terminal, qserver's learning, qrefine's search and each
# evaluation rewrite one line in place (the server's log then goes to the run's qserver.log
# only); elsewhere they print plain lines, none repeated unchanged.
# Config file: deploy/train.sh --config FILE (or VBRL_CONFIG=FILE) reads the knobs from FILE's
# [train] section (keys without VBRL_, lower case, '-' for '_': eval-episodes = 500; checked by
# train_knobs); a knob set in the environment wins over the file. qserver and sim_agent read
# their own sections of the same file; the knobs above are passed to them as flags, so they win.
# deploy/vbrl.toml lists every key with its default.
# VBRL_KEEPER=1: instead of the main job, one server learns a shooter and a goalkeeper from
# empty tables and prints issue 29's table (deploy/train_keeper.sh says how and its knobs).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS=0
if [[ ${1:-} == --config ]]; then
  [[ -f ${2:-} ]] || { echo "train.sh: --config needs an existing file (got '${2:-}')" >&2; exit 2; }
  VBRL_CONFIG=$(realpath "$2")
  export VBRL_CONFIG
elif (($#)); then
  echo "train.sh: unknown argument '$1' (usage: deploy/train.sh [--config FILE]; knobs are VBRL_* variables)" >&2
  exit 2
fi
deploy/setup.sh qserver sim_agent qctl learning_curve qrefine real_agent learn_in_process train_knobs \
  robot_emulator referee vbrl_calibrate vbrl_dashboard qexport  # every binary the README runs
config=()
if [[ -n ${VBRL_CONFIG:-} ]]; then
  knobs=$(build/bin/train_knobs --config "$VBRL_CONFIG") || exit 2
  while IFS='=' read -r name value; do
    [[ -n $name && -z ${!name+set} ]] && export "$name=$value"
  done <<<"$knobs"
  config=(--config "$VBRL_CONFIG")
fi
case ${VBRL_KEEPER:-0} in
  0) ;;
  1) exec deploy/train_keeper.sh ;;
  *) echo "train.sh: VBRL_KEEPER must be 0 or 1 (got '$VBRL_KEEPER')" >&2; exit 2 ;;
esac

domain=${VBRL_DOMAIN:-42}
seed=${VBRL_SEED:-1}
procs=${VBRL_PROCS:-1}
robots=${VBRL_ROBOTS:-32}
if ! [[ $procs =~ ^[1-9][0-9]*$ && $robots =~ ^[1-9][0-9]*$ ]]; then
  echo "train.sh: VBRL_PROCS and VBRL_ROBOTS must be positive integers (got '$procs', '$robots')" >&2
  exit 2
fi
preset=${VBRL_PRESET:-rich-far-wary}
default_episodes=15000
[[ $preset == rich-far* ]] && default_episodes=45000  # the preset's figures are for three times the learning
episodes=$(( ${VBRL_EPISODES:-$default_episodes} / procs ))  # per process
eval_episodes=${VBRL_EVAL_EPISODES:-500}
vision=${VBRL_VISION:-geometric}
case $preset in
  paper | beyond) search_defaults=(600 600 0) ;;
  rich | rich-optimistic | rich-far | rich-319 | rich-far-gate | rich-far-hold | rich-far-wary) search_defaults=(1500 1200 110000000) ;;
  *) echo "train.sh: VBRL_PRESET must be paper, beyond, rich, rich-optimistic, rich-far, rich-319, rich-far-gate, rich-far-hold or rich-far-wary (got '$preset')" >&2; exit 2 ;;
esac
search_tries=${VBRL_SEARCH_TRIES:-${search_defaults[0]}}
search_starts=${VBRL_SEARCH_STARTS:-${search_defaults[1]}}
search_primitives=${VBRL_SEARCH_PRIMITIVES:-${search_defaults[2]}}
run=runs/train-$(date +%Y%m%d-%H%M%S)
mkdir -p "$run"
unset CYCLONEDDS_URI  # the binaries then use deploy/cyclonedds-loopback.xml: nothing leaves the host

echo "vbrl: training $((procs * robots)) simulated robots ($robots in each of $procs sim_agent process(es)), $((procs * episodes)) learning episodes, preset $preset, vision $vision, seed $seed, DDS domain $domain"
server_args=("${config[@]}" --store "$run/vbrl.sqlite" --domain "$domain" --seed "$seed" --preset "$preset"
  --progress-total "$((procs * episodes))")
if [[ -t 1 ]]; then
  # qserver's progress line on the terminal (its stderr), its log into the file (its stdout).
  echo "vbrl: server log: $run/qserver.log"
  build/bin/qserver "${server_args[@]}" --progress 1 2>&1 >"$run/qserver.log" &
else
  build/bin/qserver "${server_args[@]}" --progress 5 > >(tee "$run/qserver.log") 2>&1 &
fi
server_pid=$!
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT
train_start=$SECONDS
agents=()
for i in $(seq 1 "$procs"); do
  build/bin/sim_agent "${config[@]}" --domain "$domain" --count "$robots" --episodes "$episodes" --seed "$((seed * 100 + i))" \
    --vision "$vision" --json >"$run/train-agent-$i.json" &
  agents+=($!)
done
for pid in "${agents[@]}"; do wait "$pid"; done
learn_s=$((SECONDS - train_start))
[[ -t 1 ]] && sleep 1.5  # qserver's next tick (1 s) counts the last episodes and ends its terminal line
echo "vbrl: Q-learning finished in ${learn_s} s"
search_line="skipped (VBRL_SEARCH_TRIES=0)"
if ((search_tries > 0)); then
  # The second stage: the learned table's greedy policy searched in the simulator, on training
  # starts of its own; the server then answers with the searched table.
  build/bin/qctl --domain "$domain" save --path learned.sqlite >/dev/null  # into the store's directory, $run
  search_line=$(build/bin/qrefine --store "$run/learned.sqlite" --out "$run/refined.sqlite" --tries "$search_tries" \
    --starts "$search_starts" --max-primitives "$search_primitives" --seed "$seed" | tee "$run/qrefine.log")
  build/bin/qctl --domain "$domain" load refined.sqlite >/dev/null
  echo "vbrl: policy search: ${search_line#qrefine: }"
fi
train_s=$((SECONDS - train_start))
echo "vbrl: training (learning and search) finished in ${train_s} s"

results=()
for d in 0 0.3 0.6 1; do
  line=$(build/bin/sim_agent "${config[@]}" --domain "$domain" --eval --difficulty "$d" --episodes "$eval_episodes" --count 8 \
    --seed 2026 --vision "$vision" --json --progress 10 | tail -n 1)
  echo "$line" >"$run/eval-d$d.json"
  rate=$(sed -E 's/.*"success_rate":([-0-9.e+]+).*/\1/' <<<"$line")
  results+=("$(printf 'd = %-4s greedy success %5.1f%%  (%s starts, seed 2026)' "$d" "$(awk -v r="$rate" 'BEGIN{print 100*r}')" "$eval_episodes")")
done

# The same table through the real vision pipeline (OpenCV image + colour segmentation).
line=$(build/bin/sim_agent "${config[@]}" --domain "$domain" --eval --difficulty 0 --episodes "$eval_episodes" --count 8 \
  --seed 2026 --vision render --json --progress 10 | tail -n 1)
echo "$line" >"$run/eval-render-d0.json"
rate=$(sed -E 's/.*"success_rate":([-0-9.e+]+).*/\1/' <<<"$line")
results+=("$(printf 'd = 0    greedy success %5.1f%%  (%s starts, render mode: drawn images, colour segmentation)' "$(awk -v r="$rate" 'BEGIN{print 100*r}')" "$eval_episodes")")

kill -INT "$server_pid"
wait "$server_pid" || true
trap - EXIT
build/bin/learning_curve --store "$run/vbrl.sqlite" --out "$run/learning_curve.png" --title "vbrl, LEM (preset $preset), seed $seed" >/dev/null

echo
echo "vbrl results ($run)"
for r in "${results[@]}"; do echo "  $r"; done
echo "  learning curve: $run/learning_curve.png"
echo "  store (table, curriculum, episode log): $run/vbrl.sqlite"
echo "  policy search: ${search_line#qrefine: }"
echo "  wall time: training ${train_s} s (Q-learning ${learn_s} s, then the search), whole job ${SECONDS} s"
