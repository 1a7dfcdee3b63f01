#!/usr/bin/env bash
# deploy/reproduce.sh [--quick]: re-runs the paper's experiments through the real qserver and
# sim_agent processes over DDS (loopback only) and writes docs/RESULTS.md and docs/figures/*.png
# from what it measured. Every success rate is the SPEC evaluation protocol: the greedy policy
# (sim_agent --eval), seeded starts (--seed 2026) at d = 0, 0.3, 0.6 and 1.
#   1. LEM against uniform random starts: greedy success against learning episodes and wall time
#   2. discount factor (Fig. 4): accumulated goals against learning episodes, gamma 0.6/0.8/0.999
#   3. behaviours (Fig. 5): top-down paths of greedy episodes, gamma 0.999 against 0.6
#   4. noisy vision (Table 1): misdetection ratio and greedy success against the noise level,
#      and a Table-1-like log of one successful noisy episode
#   5. learning speed: episodes and wall time to 80% greedy success at d = 0
#   6. presets side by side (qserver --preset, when it has one)
#   7. the two beyond-the-paper tracks (presets beyond and rich) trained for longer, within the
#      issue's 2-minute training budget, against the targets
#   8. state layouts (LAYOUTS) side by side under the beyond preset's learning
#   9. the evaluation rules (chatter, loop): experiment 7's final tables evaluated with each off
#  10. seeds: the beyond and rich presets' learning over SEEDS10, in one process per run
#      (trainer/learn_in_process: the same Learner and SimRobot code without DDS, so many seeds
#      fit the time), with and without the loop rule: the spread the single-seed runs hide
#  11. what a table can hold: a true-geometry expert's actions copied into tables of camera
#      states (EXPERT_LAYOUTS) and of full-circle true geometry (EXPERT_SECTORS), each copy
#      evaluated (research/expert_copy, in one process)
#  12. the policy search (trainer/policy_search.h): each preset's learned table over SEEDS10, in
#      one process per run (learn_in_process --search-tries), before and after the search; and
#      in experiment 7, the last tables refined by qrefine and evaluated through qserver again
#  13. what a table of camera states can hold: a hand-written policy over them (report/
#      orbit_policy.h, layout ORBIT_LAYOUT) searched as 12 searches rich's tables, against the
#      same layout's tables learned by beyond's Watkins Q(lambda) and searched the same way,
#      over SEEDS13 (orbit_table and learn_in_process, in one process)
# --quick: fewer seeds, episodes and starts (the full run took 56 minutes here; --quick, before the rich preset's larger search, 11).
#
# Knobs (environment): PRESETS (default "paper beyond rich"; used when qserver --help lists
# --preset), UNIFORM_PRESETS (presets that also get a uniform-start curve, default: the first),
# SEEDS, VBRL_DOMAIN_BASE (first DDS domain id, default 160; one id per server, 160..199).
# Stores, traces, agent logs and the raw CSVs land in runs/reproduce-<time>/.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS=0

usage() { sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; }
mode=full
case "${1:-}" in
  "") ;;
  --quick) mode=quick ;;
  -h | --help) usage; exit 0 ;;
  *) echo "reproduce: unknown argument '$1' (expected --quick or nothing)" >&2; exit 2 ;;
esac

# ---- configuration: everything below is written into RESULTS.md -------------------------------
D_LIST="0 0.3 0.6 1"
ROBOTS=4            # simulated robots per sim_agent process (learning and evaluation)
BUDGET_ROBOTS=32    # exp. 7: robots of its one learning sim_agent process, as in deploy/train.sh
EVAL_SEED=2026      # SPEC evaluation starts
GAMMAS="0.6 0.8 0.999"
if [[ $mode == full ]]; then
  SEEDS=${SEEDS:-"1 2 3"}
  CHECKPOINTS="250 500 1000 2000 3000"       # learning episodes at which exp. 1 evaluates
  EVAL_N=100                                 # evaluation starts per d at intermediate checkpoints
  FINAL_EVAL_N=200                           # ... and at the last one (the tables' numbers)
  GAMMA_EPISODES=3000
  BEHAVIOUR_D=0.3 BEHAVIOUR_N=100            # starts traced for the path pictures
  NOISE_LEVELS="0 0.1 0.2 0.3 0.4 0.5"
  NOISE_N=200 NOISE_N_D03=50                 # render mode is ~20x slower than geometric
  SPEED_CHUNK=250 SPEED_MAX=5000             # exp. 5: evaluate every SPEED_CHUNK episodes
  BUDGET_CHECKPOINTS="5000 10000 15000"      # exp. 7: learning episodes, about 2 min of training
  LAYOUT_EPISODES=15000                      # exp. 8: learning episodes per state layout
  SEEDS10="1 2 3 4 5 6" EPISODES10=15000 STARTS10=300  # exp. 10: seeds, episodes, starts per d
  EXPERT_EPISODES=20000                      # exp. 11: expert episodes copied into each table
  SEARCH_TRIES=600                           # exp. 7 and 12: the policy search's candidate changes
  SEARCH_STARTS=600                          # ... and its training starts N at d = 1
  RICH_SEARCH="1500 1200 110000000"          # ... for the rich preset: tries, N, work budget (primitives)
  SEEDS13="1 2 3"                            # exp. 13: search seeds (and learning seeds)
else
  SEEDS=${SEEDS:-"1 2"}
  CHECKPOINTS="250 500 1000"
  EVAL_N=100
  FINAL_EVAL_N=100
  GAMMA_EPISODES=1500
  BEHAVIOUR_D=0.3 BEHAVIOUR_N=60
  NOISE_LEVELS="0 0.2 0.5"
  NOISE_N=100 NOISE_N_D03=20
  SPEED_CHUNK=250 SPEED_MAX=2000
  BUDGET_CHECKPOINTS="3000 6000"
  LAYOUT_EPISODES=3000
  SEEDS10="1 2" EPISODES10=3000 STARTS10=100
  EXPERT_EPISODES=4000
  SEARCH_TRIES=150
  SEARCH_STARTS=150
  RICH_SEARCH="300 300 20000000"
  SEEDS13="1"
fi
# exp. 8: state layouts compared under the beyond preset's learning (common/state_layout.h)
LAYOUTS=${LAYOUTS:-"paper relative=1 memory=2 relative=1,memory=2 bearing=3 rich"}
# exp. 11: the camera layouts and the true-geometry bearing sectors the expert is copied into
EXPERT_LAYOUTS="paper relative=1 memory=2 bearing=3 rich"
EXPERT_SECTORS="12 24 36"
EXPERT_TRACKER_SECTORS="12 24"
BUDGET_PRESETS="beyond rich"
ORBIT_LAYOUT="bearing=6"  # exp. 13: the layout the hand-written orbit policy is written in
PRESETS=${PRESETS:-"paper beyond rich"}
domain_base=${VBRL_DOMAIN_BASE:-160}

run=runs/reproduce-$(date +%Y%m%d-%H%M%S)
figures=$run/figures  # copied to docs/figures/ with RESULTS.md at the end, so the two always match
mkdir -p "$run" "$figures"
unset CYCLONEDDS_URI  # the binaries then use deploy/cyclonedds-loopback.xml: nothing leaves the host
log() { printf '[reproduce %4ds] %s\n' "$SECONDS" "$*"; }

# ---- build ---------------------------------------------------------------------------------
[[ -x build/bin/qserver && -x build/bin/sim_agent ]] || deploy/setup.sh
cmake -S . -B build >"$run/build.log" 2>&1
if ! cmake --build build -j2 --target qserver sim_agent plot_series store_curve draw_paths table1_log learn_in_process expert_copy \
  orbit_table qrefine >>"$run/build.log" 2>&1; then
  tail -n 40 "$run/build.log" >&2
  echo "reproduce: build failed (log: $run/build.log)" >&2
  exit 1
fi
# A private copy of the binaries: others may rebuild build/bin while this runs.
mkdir -p "$run/bin"
for tool in qserver sim_agent plot_series store_curve draw_paths table1_log learn_in_process expert_copy orbit_table qrefine; do cp build/bin/$tool "$run/bin/"; done
bin=$run/bin
build_s=$SECONDS
log "built in ${build_s} s"

if "$bin/qserver" --help | grep -q -- '--preset'; then
  have_presets=1
  read -r -a presets <<<"$PRESETS"
else
  have_presets=0
  presets=(default)
fi
read -r -a uniform_presets <<<"${UNIFORM_PRESETS:-${presets[0]}}"
read -r -a seeds <<<"$SEEDS"

# ---- processes: one qserver at a time, each on its own domain; agents waited for ---------------
server_pid="" agent_pid="" domain=""
next_domain=$domain_base
cleanup() {
  [[ -n $agent_pid ]] && kill -TERM "$agent_pid" 2>/dev/null && wait "$agent_pid" 2>/dev/null
  [[ -n $server_pid ]] && kill -TERM "$server_pid" 2>/dev/null && wait "$server_pid" 2>/dev/null
  return 0
}
trap cleanup EXIT
trap 'echo "reproduce: interrupted" >&2; exit 130' INT TERM

# start_server STORE LOG [qserver options...]; stop_server sends SIGTERM, which qserver treats
# like SIGINT (checkpoint, then exit), and waits for it.
start_server() {
  local store=$1 server_log=$2
  shift 2
  domain=$next_domain
  next_domain=$((next_domain >= 199 ? 160 : next_domain + 1))
  "$bin/qserver" --store "$store" --domain "$domain" --progress 30 "$@" >"$server_log" 2>&1 &
  server_pid=$!
}
stop_server() {
  kill -TERM "$server_pid"
  wait "$server_pid" || true
  server_pid=""
}
# run_agent OUT [sim_agent options...]: runs on the current server's domain, output to OUT.
run_agent() {
  local out=$1
  shift
  "$bin/sim_agent" --domain "$domain" --count "${AGENT_COUNT:-$ROBOTS}" --json "$@" >"$out" 2>&1 &
  agent_pid=$!
  if ! wait "$agent_pid"; then
    agent_pid=""
    tail -n 5 "$out" >&2
    echo "reproduce: sim_agent failed (log: $out)" >&2
    exit 1
  fi
  agent_pid=""
}
# evaluate D N OUT [sim_agent options...]: greedy evaluation; OUT gets the JSON summary line.
evaluate() {
  local d=$1 n=$2 out=$3
  shift 3
  run_agent "$out.log" --eval --difficulty "$d" --episodes "$n" --seed "$EVAL_SEED" "$@"
  tail -n 1 "$out.log" >"$out"
}
# train_to DIR TARGET SEED: learn on the current server from `trained` up to TARGET episodes;
# adds the training wall time to `train_s` (the caller's variables, dynamically scoped).
train_to() {
  local dir=$1 target=$2 seed=$3 t0 t1
  t0=$(now)
  run_agent "$dir/train-$target.json" --episodes "$((target - trained))" --seed "$((seed * 100000 + target))"
  t1=$(now)
  train_s=$(add "$train_s" "$t0" "$t1")
  trained=$target
}
json_num() { sed -nE "s/.*\"$1\":([-0-9.eE+]+).*/\1/p" "$2"; }
json_at_d() { sed -nE "s/.*\"$1\":\{[^}]*\"$2\":([-0-9.eE+]+).*/\1/p" "$3"; }  # KEY D FILE: KEY's value at d = D
now() { date +%s.%N; }
add() { awk -v a="$1" -v b="$2" -v c="$3" 'BEGIN { printf "%.3f", a + c - b }'; }  # a + (c - b)
preset_args() { [[ $1 == default ]] || echo "--preset $1"; }
# The policy search's options for a preset's tables, with prefix "--" (qrefine) or "--search-"
# (learn_in_process): rich's 2640 rows get more tries and training starts, within a work budget
# that keeps learning plus search near 2 minutes on this machine (RICH_SEARCH).
search_args() {  # preset prefix
  if [[ $1 == rich ]]; then
    read -r tries starts budget <<<"$RICH_SEARCH"
    echo "${2}tries $tries ${2}starts $starts ${2}max-primitives $budget"
  else
    echo "${2}tries $SEARCH_TRIES ${2}starts $SEARCH_STARTS"
  fi
}
series_name() {  # preset curriculum
  if [[ $2 == uniform ]]; then echo "$1 uniform starts"; elif [[ $1 == paper || $1 == default ]]; then
    echo "$1 LEM"; else echo "$1"; fi
}

# ---- 1 and 6. greedy success against learning, per preset and curriculum -----------------------
exp1_csv=$run/exp1.csv
echo "preset,curriculum,seed,episodes,train_s,d,success" >"$exp1_csv"
exp1_run() {  # preset curriculum seed
  local preset=$1 curriculum=$2 seed=$3 name=$1-$2-s$3 trained=0 train_s=0
  local dir=$run/exp1/$name
  mkdir -p "$dir"
  local args=(--seed "$seed")
  read -r -a extra <<<"$(preset_args "$preset")"
  args+=("${extra[@]}")
  [[ $curriculum == uniform ]] && args+=(--curriculum uniform)
  start_server "$dir/store.sqlite" "$dir/qserver.log" "${args[@]}"
  for target in $CHECKPOINTS; do
    local n=$EVAL_N
    [[ $target == "${CHECKPOINTS##* }" ]] && n=$FINAL_EVAL_N
    train_to "$dir" "$target" "$seed"
    for d in $D_LIST; do
      evaluate "$d" "$n" "$dir/eval-$target-d$d.json"
      echo "$preset,$curriculum,$seed,$trained,$train_s,$d,$(json_num success_rate "$dir/eval-$target-d$d.json")" >>"$exp1_csv"
    done
    log "exp 1: $name: $trained episodes, training $train_s s, d=0 success $(json_num success_rate "$dir/eval-$target-d0.json")"
  done
  stop_server
}
for preset in "${presets[@]}"; do
  curricula=(lem)
  for p in "${uniform_presets[@]}"; do [[ $p == "$preset" ]] && curricula+=(uniform); done
  for curriculum in "${curricula[@]}"; do
    for seed in "${seeds[@]}"; do exp1_run "$preset" "$curriculum" "$seed"; done
  done
done
reference_store=$run/exp1/${presets[0]}-lem-s${seeds[0]}/store.sqlite  # policy trained without noise

for axis in episodes train_s; do
  plot_csv=$run/exp1-$axis.csv
  echo "x,series,seed,y,panel" >"$plot_csv"
  awk -F, -v axis="$axis" 'NR > 1 {
      name = ($2 == "uniform") ? $1 " uniform starts" : (($1 == "paper" || $1 == "default") ? $1 " LEM" : $1)
      print (axis == "episodes" ? $4 : $5) "," name "," $3 "," $7 "," $6 }' "$exp1_csv" >>"$plot_csv"
done
"$bin/plot_series" --csv "$run/exp1-episodes.csv" --out "$figures/exp1_success_vs_episodes.png" \
  --title "Greedy success against learning episodes (SPEC evaluation; $EVAL_N seeded starts per point, $FINAL_EVAL_N at the last)" \
  --xlabel "learning episodes" --ylabel "greedy success" --panel-prefix "d = " --ymin 0 --ymax 1 \
  --hline 0.5,0.8 --width 1400 --height 900 >/dev/null
"$bin/plot_series" --csv "$run/exp1-train_s.csv" --out "$figures/exp1_success_vs_walltime.png" \
  --title "Greedy success against training wall time (evaluation time excluded)" \
  --xlabel "training wall time, s" --ylabel "greedy success" --panel-prefix "d = " --ymin 0 --ymax 1 \
  --hline 0.5,0.8 --width 1400 --height 900 >/dev/null

read -r -a ref_args <<<"$(preset_args "${presets[0]}")"  # experiments 2-4 use the first preset

# ---- 2. discount factor: accumulated goals against learning episodes ----------------------------
exp2_csv=$run/exp2.csv
echo "x,series,seed,y" >"$exp2_csv"
exp2_summary=$run/exp2-summary.csv
echo "gamma,seed,episodes,goals,train_s" >"$exp2_summary"
for gamma in $GAMMAS; do
  for seed in "${seeds[@]}"; do
    dir=$run/exp2/gamma$gamma-s$seed
    mkdir -p "$dir"
    start_server "$dir/store.sqlite" "$dir/qserver.log" --gamma "$gamma" --seed "$seed" "${ref_args[@]}"
    t0=$(now)
    run_agent "$dir/train.json" --episodes "$GAMMA_EPISODES" --seed "$((seed * 100000 + 7))"
    t1=$(now)
    stop_server
    "$bin/store_curve" --store "$dir/store.sqlite" --series "gamma $gamma" --seed "$seed" --every 20 >"$dir/goals.csv"
    cat "$dir/goals.csv" >>"$exp2_csv"
    goals=$(tail -n 1 "$dir/goals.csv" | cut -d, -f4)
    echo "$gamma,$seed,$(tail -n 1 "$dir/goals.csv" | cut -d, -f1),$goals,$(add 0 "$t0" "$t1")" >>"$exp2_summary"
    log "exp 2: gamma $gamma seed $seed: $goals goals in $GAMMA_EPISODES learning episodes"
  done
done
"$bin/plot_series" --csv "$exp2_csv" --out "$figures/exp2_goals_vs_gamma.png" \
  --title "Accumulated goals during LEM learning against the discount factor (paper Fig. 4)" \
  --xlabel "learning episodes" --ylabel "accumulated goals" >/dev/null

# ---- 3. behaviours: paths of greedy episodes, gamma 0.999 against 0.6 ---------------------------
for gamma in 0.999 0.6; do
  dir=$run/exp2/gamma$gamma-s${seeds[0]}
  start_server "$dir/store.sqlite" "$dir/qserver-trace.log" --gamma "$gamma" --seed "${seeds[0]}" "${ref_args[@]}"
  evaluate "$BEHAVIOUR_D" "$BEHAVIOUR_N" "$run/exp3-gamma$gamma.json" --trace "$run/exp3-gamma$gamma-trace.csv"
  stop_server
  "$bin/draw_paths" --trace "$run/exp3-gamma$gamma-trace.csv" --list >"$run/exp3-gamma$gamma-episodes.csv"
done
# The same starts for both: episodes both policies score from a start with the ball out of view.
common=$(awk -F, 'FNR > 1 && $5 == 1 && $6 == 1 { n[$1]++ } END { for (k in n) if (n[k] == 2) print k }' \
  "$run/exp3-gamma0.999-episodes.csv" "$run/exp3-gamma0.6-episodes.csv" | sort -n | head -n 3 | paste -sd, -)
for gamma in 0.999 0.6; do
  pick=(--pick 3)
  [[ -n $common ]] && pick=(--episodes "$common")
  chosen=$("$bin/draw_paths" --trace "$run/exp3-gamma$gamma-trace.csv" "${pick[@]}" \
    --out "$figures/exp3_paths_gamma$gamma.png" \
    --title "Greedy policy after $GAMMA_EPISODES LEM episodes, gamma $gamma, seed ${seeds[0]}: starts at d = $BEHAVIOUR_D (seed $EVAL_SEED)")
  echo "${chosen#episodes }" >"$run/exp3-gamma$gamma-chosen.txt"
done

# ---- 4. noisy vision: misdetection ratio and greedy success in render mode ----------------------
exp4_csv=$run/exp4.csv
echo "noise,d,episodes,success,misdetection_ratio,frames" >"$exp4_csv"
start_server "$reference_store" "$run/exp4-qserver.log" --seed "${seeds[0]}" "${ref_args[@]}"
for p in $NOISE_LEVELS; do
  for d in 0 0.3; do
    n=$NOISE_N
    [[ $d == 0.3 ]] && n=$NOISE_N_D03
    out=$run/exp4-noise$p-d$d.json
    trace=()
    [[ $p == 0 ]] && trace=(--trace "$run/exp4-noise0-d$d-trace.csv")  # where render and geometric disagree
    evaluate "$d" "$n" "$out" --vision render --noise "$p" "${trace[@]}"
    echo "$p,$d,$n,$(json_num success_rate "$out"),$(json_num misdetection_ratio "$out"),$(json_num frames "$out")" >>"$exp4_csv"
  done
  log "exp 4: noise $p: d=0 success $(json_num success_rate "$run/exp4-noise$p-d0.json"), misdetection $(json_num misdetection_ratio "$run/exp4-noise$p-d0.json")"
done
# The level whose measured ratio at d = 0 is nearest the paper's 15%, traced for the Table-1 log.
table1_noise=$(awk -F, 'NR > 1 && $2 == 0 { e = $5 - 0.15; e = e < 0 ? -e : e; if (best == "" || e < best) { best = e; p = $1 } }
  END { print p }' "$exp4_csv")
evaluate 0 40 "$run/exp4-table1.json" --vision render --noise "$table1_noise" --trace "$run/exp4-table1-trace.csv"
stop_server
# The 319-state track's noise target (issue 3: 80% at d = 0 at about 15% misdetection) is the
# `beyond` preset's: its experiment-1 table (first seed, last checkpoint) through the same noise
# levels at d = 0, evaluated with that preset's rules.
exp4_track=""
[[ " ${presets[*]} " == *" beyond "* && ${presets[0]} != beyond ]] && exp4_track=beyond
if [[ -n $exp4_track ]]; then
  start_server "$run/exp1/$exp4_track-lem-s${seeds[0]}/store.sqlite" "$run/exp4-$exp4_track-qserver.log" \
    --seed "${seeds[0]}" --preset "$exp4_track"
  for p in $NOISE_LEVELS; do
    out=$run/exp4-$exp4_track-noise$p-d0.json
    evaluate 0 "$NOISE_N" "$out" --vision render --noise "$p"
    echo "$p,$(json_num success_rate "$out"),$(json_num misdetection_ratio "$out")" >>"$run/exp4-$exp4_track.csv"
    log "exp 4: $exp4_track, noise $p: d=0 success $(json_num success_rate "$out"), misdetection $(json_num misdetection_ratio "$out")"
  done
  stop_server
  track_noise=$(awk -F, '{ e = $3 - 0.15; e = e < 0 ? -e : e; if (best == "" || e < best) { best = e; p = $1 } } END { print p }' \
    "$run/exp4-$exp4_track.csv")  # its level nearest 15% misdetection
fi
if ! "$bin/table1_log" --trace "$run/exp4-table1-trace.csv" --max-rows 60 >"$run/exp4-table1.md" 2>"$run/exp4-table1.err"; then
  "$bin/table1_log" --trace "$run/exp4-table1-trace.csv" --max-rows 400 >"$run/exp4-table1.md" 2>>"$run/exp4-table1.err" ||
    echo "(no successful episode among the 40 traced starts: $(cat "$run/exp4-table1.err"))" >"$run/exp4-table1.md"
fi

# ---- 5. learning speed: to 80% greedy success at d = 0, default configuration ------------------
exp5_csv=$run/exp5.csv
echo "seed,reached,episodes,train_s,d0,d0.3,d0.6,d1" >"$exp5_csv"
for seed in "${seeds[@]}"; do
  dir=$run/exp5/s$seed
  mkdir -p "$dir"
  start_server "$dir/store.sqlite" "$dir/qserver.log" --seed "$seed"
  trained=0 train_s=0 reached=0 rate=0
  while ((trained < SPEED_MAX)); do
    t0=$(now)
    run_agent "$dir/train-$trained.json" --episodes "$SPEED_CHUNK" --seed "$((seed * 100000 + trained))"
    t1=$(now)
    train_s=$(add "$train_s" "$t0" "$t1")
    trained=$((trained + SPEED_CHUNK))
    evaluate 0 "$EVAL_N" "$dir/eval-$trained-d0.json"
    rate=$(json_num success_rate "$dir/eval-$trained-d0.json")
    if awk -v r="$rate" 'BEGIN { exit !(r >= 0.8) }'; then reached=1; break; fi
  done
  row="$seed,$reached,$trained,$train_s,$rate"
  for d in 0.3 0.6 1; do
    evaluate "$d" "$FINAL_EVAL_N" "$dir/eval-final-d$d.json"
    row+=",$(json_num success_rate "$dir/eval-final-d$d.json")"
  done
  stop_server
  echo "$row" >>"$exp5_csv"
  log "exp 5: seed $seed: $( ((reached)) && echo "80% at d = 0 after $trained episodes, $train_s s" || echo "80% not reached in $trained episodes")"
done

# evaluate_outcomes ROW_PREFIX FILE_PREFIX: evaluates at each d ($FINAL_EVAL_N starts, into
# FILE_PREFIX-dD.json) and prints one CSV row per d: prefix, d, success and the episode outcomes.
evaluate_outcomes() {
  local prefix=$1 files=$2 d f
  for d in $D_LIST; do
    f=$files-d$d.json
    evaluate "$d" "$FINAL_EVAL_N" "$f"
    echo "$prefix,$d,$(json_num success_rate "$f"),$(json_num goals "$f"),$(json_num ball_out "$f"),$(json_num robot_out "$f"),$(json_num truncated "$f")"
  done
}

# ---- 7. the beyond-the-paper tracks with a longer training budget --------------------------------
exp7_csv=$run/exp7.csv
echo "preset,seed,episodes,train_s,d,success,goals,ball_out,robot_out,truncated" >"$exp7_csv"
if ((have_presets)); then
  for preset in $BUDGET_PRESETS; do
    dir=$run/exp7/$preset
    mkdir -p "$dir"
    start_server "$dir/store.sqlite" "$dir/qserver.log" --seed "${seeds[0]}" --preset "$preset"
    trained=0 train_s=0
    for target in $BUDGET_CHECKPOINTS; do
      AGENT_COUNT=$BUDGET_ROBOTS train_to "$dir" "$target" "${seeds[0]}"
      evaluate_outcomes "$preset,${seeds[0]},$trained,$train_s" "$dir/eval-$target" >>"$exp7_csv"
      log "exp 7: $preset: $trained episodes, training $train_s s, d=1 success $(json_num success_rate "$dir/eval-$target-d1.json")"
    done
    stop_server
    # The last table, searched (qrefine; section 12) and evaluated through a server resumed
    # from the searched store; its training time adds the search's.
    read -r -a search <<<"$(search_args "$preset" --)"
    "$bin/qrefine" --store "$dir/store.sqlite" --out "$dir/store-searched.sqlite" "${search[@]}" \
      --seed "${seeds[0]}" --json >"$dir/qrefine.json"
    train_s=$(awk -v a="$train_s" -v b="$(json_num search_s "$dir/qrefine.json")" 'BEGIN { printf "%.3f", a + b }')
    start_server "$dir/store-searched.sqlite" "$dir/qserver-searched.log" --seed "${seeds[0]}" --preset "$preset"
    evaluate_outcomes "$preset + search,${seeds[0]},$trained,$train_s" "$dir/eval-searched" >>"$exp7_csv"
    stop_server
    log "exp 7: $preset + search: training $train_s s, d=1 success $(json_num success_rate "$dir/eval-searched-d1.json")"
  done
fi

# ---- 8. state layouts under one learning configuration --------------------------------------------
exp8_csv=$run/exp8.csv
echo "layout,states,seed,episodes,train_s,d,success,goals,ball_out,robot_out,truncated" >"$exp8_csv"
if ((have_presets)); then
  for layout in $LAYOUTS; do
    dir=$run/exp8/${layout//[=,]/_}
    mkdir -p "$dir"
    start_server "$dir/store.sqlite" "$dir/qserver.log" --seed "${seeds[0]}" --preset beyond --states "$layout"
    trained=0 train_s=0
    train_to "$dir" "$LAYOUT_EPISODES" "${seeds[0]}"
    states=$(grep -o '"state_count":[0-9]*' "$dir/qserver.log" | head -n 1 | cut -d: -f2)
    evaluate_outcomes "${layout//,/+},$states,${seeds[0]},$trained,$train_s" "$dir/eval" >>"$exp8_csv"
    stop_server
    log "exp 8: $layout ($states table rows): training $train_s s, d=1 success $(json_num success_rate "$dir/eval-d1.json")"
  done
fi

# ---- 9. the evaluation rules, paired: the same final tables of experiment 7 with each rule off ----------
exp9_csv=$run/exp9.csv
echo "preset,rules,d,success" >"$exp9_csv"
# name:qserver options; the presets' own (both rules on) is experiment 7's last evaluation.
EVAL_RULES=("chatter:--loop-decay 1" "loop:--chatter-rule false" "none:--chatter-rule false --loop-decay 1")
if ((have_presets)); then
  for preset in $BUDGET_PRESETS; do
    dir=$run/exp7/$preset
    last=${BUDGET_CHECKPOINTS##* }
    for d in $D_LIST; do echo "$preset,chatter+loop,$d,$(json_num success_rate "$dir/eval-$last-d$d.json")" >>"$exp9_csv"; done
    for variant in "${EVAL_RULES[@]}"; do
      name=${variant%%:*}
      read -r -a rule_args <<<"${variant#*:}"
      cp "$dir/store.sqlite" "$dir/store-$name.sqlite"
      start_server "$dir/store-$name.sqlite" "$dir/qserver-$name.log" --seed "${seeds[0]}" --preset "$preset" "${rule_args[@]}"
      evaluate_outcomes "$preset,$name" "$dir/eval-$name" | cut -d, -f1-4 >>"$exp9_csv"
      stop_server
      log "exp 9: $preset with rules '$name': d=1 success $(json_num success_rate "$dir/eval-$name-d1.json")"
    done
  done
fi

# ---- 10. seeds: the presets' learning in one process, with and without the loop rule -----------
exp10_csv=$run/exp10.csv
echo "preset,states,loop_decay,seed,train_s,d,success" >"$exp10_csv"
# The d = 1 evaluation at the preset's own decay, split by whether the episode saw an aligned
# view (ball and goal in view, the ball in the goal's image position bin) at least once.
exp10_aligned_csv=$run/exp10-aligned.csv
echo "preset,states,seed,starts,goals,aligned,aligned_goals" >"$exp10_aligned_csv"
# name:states, as the presets set them (server/preset.cpp); each table is learned once and
# evaluated with the loop rule at each preset's decay (beyond 0.9, rich 0.98) and off; two runs
# at a time.
EXP10_PRESETS=("beyond:paper" "rich:bearing=6,walls=1")
EXP10_DECAYS="0.9 0.98 1"
EXP10_CONFIGS=()
for preset in "${EXP10_PRESETS[@]}"; do for decay in $EXP10_DECAYS; do EXP10_CONFIGS+=("$preset:$decay"); done; done
in_process() {  # preset seed -> CSV rows, one per loop-rule decay and d
  local name=${1%%:*} states=${1#*:} f=$run/exp10/$1-$2.json d decay
  "$bin/learn_in_process" --preset "$name" --states "$states" --seed "$2" --episodes "$EPISODES10" \
    --eval-starts "$STARTS10" --eval-seed "$EVAL_SEED" --eval-loop-decays "${EXP10_DECAYS// /,}" >"$f"
  for decay in $EXP10_DECAYS; do
    for d in $D_LIST; do
      echo "$name,${states//,/+},$decay,$2,$(json_num train_s "$f"),$d,$(sed -nE "s/.*\"success_loop_decay_$decay\":\{[^}]*\"$d\":([-0-9.eE+]+).*/\1/p" "$f")"
    done
  done >"$f.csv"
  local aligned goals
  aligned=$(sed -nE 's/.*"aligned_d1":\{"episodes":([0-9]+),"goals":([0-9]+)\}.*/\1,\2/p' "$f")
  goals=$(awk -v s="$(sed -nE 's/.*"success":\{[^}]*"1":([-0-9.eE+]+).*/\1/p' "$f")" -v n="$STARTS10" 'BEGIN { printf "%.0f", s * n }')
  echo "$name,${states//,/+},$2,$STARTS10,$goals,$aligned" >"$f.aligned"
}
mkdir -p "$run/exp10"
jobs10=()
for preset in "${EXP10_PRESETS[@]}"; do for seed in $SEEDS10; do jobs10+=("$preset $seed"); done; done
for ((i = 0; i < ${#jobs10[@]}; i += 2)); do
  in_process ${jobs10[i]} &
  if ((i + 1 < ${#jobs10[@]})); then in_process ${jobs10[i + 1]} & fi
  wait
done
for job in "${jobs10[@]}"; do
  read -r config seed <<<"$job"
  cat "$run/exp10/$config-$seed.json.csv" >>"$exp10_csv"
  cat "$run/exp10/$config-$seed.json.aligned" >>"$exp10_aligned_csv"
done
log "exp 10: ${#jobs10[@]} in-process runs of $EPISODES10 episodes"
aligned_col() {  # preset share|after|without -> one fraction per seed
  awk -F, -v n="$1" -v c="$2" 'NR > 1 && $1 == n {
    a = $6; g = $7; if (c == "share") print a / $4; else if (c == "after") print (a ? g / a : 0); else print ($4 > a ? ($5 - g) / ($4 - a) : 0) }' \
    "$exp10_aligned_csv"
}

# ---- 11. what a table can hold: the true-geometry expert copied into tables -------------------
# One view per run: camera:LAYOUT or geometry:SECTORS; two runs at a time.
expert_views=()
for layout in $EXPERT_LAYOUTS; do expert_views+=("camera:$layout"); done
for sectors in $EXPERT_SECTORS; do expert_views+=("geometry:$sectors"); done
for sectors in $EXPERT_TRACKER_SECTORS; do expert_views+=("tracker:$sectors"); done
expert_copy() {  # view -> $run/exp11/<view>.json
  local kind=${1%%:*} arg=${1#*:} option=--states
  [[ $kind == camera ]] || option=--$kind-sectors
  "$bin/expert_copy" "$option" "$arg" \
    --episodes "$EXPERT_EPISODES" --eval-starts "$STARTS10" --eval-seed "$EVAL_SEED" >"$run/exp11/$1.json"
}
mkdir -p "$run/exp11"
for ((i = 0; i < ${#expert_views[@]}; i += 2)); do
  expert_copy "${expert_views[i]}" &
  if ((i + 1 < ${#expert_views[@]})); then expert_copy "${expert_views[i + 1]}" & fi
  wait
done
log "exp 11: the expert copied into ${#expert_views[@]} tables"
per_d() {  # key file -> "a / b / c / d": that object's success per d, as percentages
  local out="" d v
  for d in $D_LIST; do
    v=$(json_at_d "$1" "$d" "$2")
    out+="${out:+ / }$([[ -n $v ]] && pct "$v" || echo "-")"
  done
  echo "$out"
}

# ---- 12. the policy search on each preset's learned table, over seeds -------------------------
# One run at a time: each search replays on both cores (--search-threads 2), so its wall time
# is the one a user sees. The same presets and seeds as section 10.
exp12_csv=$run/exp12.csv
echo "preset,states,seed,train_s,search_s,accepted,tries,d,learned,searched" >"$exp12_csv"
mkdir -p "$run/exp12"
for preset in "${EXP10_PRESETS[@]}"; do
  for seed in $SEEDS10; do
    name=${preset%%:*} states=${preset#*:} f=$run/exp12/$preset-$seed.json
    read -r -a search <<<"$(search_args "$name" --search-)"
    "$bin/learn_in_process" --preset "$name" --states "$states" --seed "$seed" --episodes "$EPISODES10" --eval-starts "$STARTS10" \
      --eval-seed "$EVAL_SEED" "${search[@]}" --search-threads 2 >"$f"
    for d in $D_LIST; do
      echo "$name,${states//,/+},$seed,$(json_num train_s "$f"),$(json_num search_s "$f"),$(json_num accepted "$f"),$(json_num tries "$f"),$d,$(json_at_d learned_success "$d" "$f"),$(json_at_d success "$d" "$f")"
    done >>"$exp12_csv"
    log "exp 12: $name seed $seed: d=1 $(json_at_d learned_success 1 "$f") -> $(json_at_d success 1 "$f")"
  done
done
exp12_col() {  # preset d column -> one value per seed (column: learned, searched, train_s, search_s, total_s)
  awk -F, -v n="$1" -v d="$2" -v c="$3" 'NR > 1 && $1 == n && $8 == d {
    print c == "learned" ? $9 : c == "searched" ? $10 : c == "train_s" ? $4 : c == "search_s" ? $5 : $4 + $5 }' "$exp12_csv"
}

# ---- 13. what a table of camera states can hold: a hand-written table, searched --------------
# Per seed: the orbit policy's table searched with that search seed (orbit_table), and the
# same layout learned with that seed by beyond's Watkins Q(lambda) and searched
# (learn_in_process); both with the rich preset's search, one run at a time, as 12. Section
# 12's rich rows are the same layout learned by SARSA(lambda) and searched the same way.
exp13_csv=$run/exp13.csv
echo "start,seed,search_s,accepted,d,before,after" >"$exp13_csv"
mkdir -p "$run/exp13"
for seed in $SEEDS13; do
  f=$run/exp13/orbit-$seed.json g=$run/exp13/learned-$seed.json
  read -r -a search <<<"$(search_args rich --search-)"
  "$bin/orbit_table" --states "$ORBIT_LAYOUT" --seed "$seed" --eval-starts "$STARTS10" --eval-seed "$EVAL_SEED" \
    "${search[@]}" --search-threads 2 >"$f"
  "$bin/learn_in_process" --preset beyond --states "$ORBIT_LAYOUT" --seed "$seed" --episodes "$EPISODES10" --eval-starts "$STARTS10" \
    --eval-seed "$EVAL_SEED" "${search[@]}" --search-threads 2 >"$g"
  for d in $D_LIST; do
    echo "orbit,$seed,$(json_num search_s "$f"),$(json_num accepted "$f"),$d,$(json_at_d hand_success "$d" "$f"),$(json_at_d success "$d" "$f")"
    echo "learned,$seed,$(json_num search_s "$g"),$(json_num accepted "$g"),$d,$(json_at_d learned_success "$d" "$g"),$(json_at_d success "$d" "$g")"
  done >>"$exp13_csv"
  log "exp 13: seed $seed: d=1 orbit $(json_at_d hand_success 1 "$f") -> $(json_at_d success 1 "$f"), learned $(json_at_d learned_success 1 "$g") -> $(json_at_d success 1 "$g")"
done
exp13_col() {  # start d column -> one value per seed (column: before, after, search_s)
  awk -F, -v n="$1" -v d="$2" -v c="$3" 'NR > 1 && $1 == n && $5 == d { print c == "before" ? $6 : c == "after" ? $7 : $3 }' "$exp13_csv"
}

# disagreement TRACE d: where the render and geometric states differ in a P = 0 trace: the
# commonest (seen, true) pair, its share of the disagreeing frames, and the episodes holding it.
disagreement() {  # states are quoted in the trace (they hold commas): split on the quotes
  awk -F'"' -v d="$2" 'NR > 1 { split($5, f, ","); if (f[2] != 1) next; split($1, e, ","); n++; k = $2 " | " $4
      c[k]++; if (!((k, e[1]) in ep)) { ep[k, e[1]] = 1; eps[k]++ } }
    END { if (!n) { printf "At d = %s no frame disagreed.\n", d; exit }
          for (k in c) if (c[k] > best) { best = c[k]; top = k }
          split(top, st, " [|] ")
          printf "At d = %s, %d of the %d disagreeing frames (%.0f%%) are one pair, `%s` seen where the geometric state is `%s`, in %d episode%s", d, best, n, 100 * best / n, st[1], st[2], eps[top], eps[top] == 1 ? "" : "s"
          if (best >= n / 2) printf ": robots that stall on that threshold multiply one boundary case (tests/test_vision_agreement.cpp checks the agreement over its own episodes)"
          printf ".\n" }' "$1"
}

# ---- RESULTS.md -----------------------------------------------------------------------------
pct() { awk -v r="$1" 'BEGIN { printf "%.1f%%", 100 * r }'; }
pct2() { awk -v r="$1" 'BEGIN { printf "%.2f%%", 100 * r }'; }  # misdetection ratios
# stats: "mean (min-max)" of the numbers on stdin (one a line); FMT=pct (default: as
# percentages), sec (one decimal) or int.
stats() {
  awk -v fmt="${FMT:-pct}" 'NF { v = $1 + 0; s += v; n++; if (n == 1 || v < lo) lo = v; if (n == 1 || v > hi) hi = v }
    END { if (!n) { print "n/a"; exit } f = fmt == "pct" ? 100 : 1; v = fmt == "int" ? "%.0f" : "%.1f"; u = fmt == "pct" ? "%%" : ""
          if (n == 1) printf v u, f * s / n; else printf v u " (" v "-" v ")", f * s / n, f * lo, f * hi }'
}
# first_reach CSV-of-exp1 preset curriculum threshold: per seed and for the mean curve, the first
# checkpoint with greedy success at d = 0 >= threshold.
first_reach() {  # (plain POSIX awk: Debian's default awk is mawk)
  awk -F, -v p="$1" -v c="$2" -v t="$3" -v checkpoints="$CHECKPOINTS" -v seed_list="${seeds[*]}" '
    NR > 1 && $1 == p && $2 == c && $6 == 0 {
      if (!($3 in hit) && $7 >= t) hit[$3] = $4; sum[$4] += $7; cnt[$4]++ }
    END {
      mean = "not reached"
      n = split(checkpoints, order, " ")
      for (i = 1; i <= n; i++) { e = order[i]; if (cnt[e] && sum[e] / cnt[e] >= t) { mean = e " episodes"; break } }
      m = split(seed_list, ss, " "); line = ""
      for (i = 1; i <= m; i++) line = line (i > 1 ? ", " : "") "seed " ss[i] ": " ((ss[i] in hit) ? hit[ss[i]] : "not reached")
      printf "mean curve: %s; %s", mean, line }' "$exp1_csv"
}
final_col() {  # preset curriculum d -> one success per seed at the last checkpoint
  local last=${CHECKPOINTS##* }
  awk -F, -v p="$1" -v c="$2" -v d="$3" -v e="$last" 'NR > 1 && $1 == p && $2 == c && $6 == d && $4 == e { print $7 }' "$exp1_csv"
}
final_time() {
  local last=${CHECKPOINTS##* }
  awk -F, -v p="$1" -v c="$2" -v e="$last" 'NR > 1 && $1 == p && $2 == c && $6 == 0 && $4 == e { print $5 }' "$exp1_csv"
}

commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
git diff --quiet HEAD 2>/dev/null || commit+=" (with uncommitted changes)"
command=deploy/reproduce.sh
[[ $mode == quick ]] && command+=" --quick"
last_checkpoint=${CHECKPOINTS##* }
results=docs/RESULTS.md
mkdir -p docs/figures
rm -f docs/figures/*.png
cp "$figures"/*.png docs/figures/
{
  echo "# vbrl results: a reproduction of Asada et al.'s experiments"
  echo
  echo "Written by \`$command\` on $(date -u '+%Y-%m-%d %H:%M UTC'), commit $commit, in ${SECONDS} s (build ${build_s} s) on"
  echo "$(nproc) cores ($(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -n 1)). Every number below was measured by"
  echo "that run; regenerate this file and \`docs/figures/\` with \`$command\` (\`--quick\`: fewer seeds,"
  echo "episodes and starts). Raw data (stores, traces, CSVs, logs): \`$run/\`."
  echo
  echo "## Summary (numbers from the sections below)"
  echo
  lem_series=$(series_name "${presets[0]}" lem)
  summary_row() {  # preset curriculum -> "d = 0 a, d = 0.3 b, d = 0.6 c, d = 1 e"
    local out="" d
    for d in $D_LIST; do out+="${out:+, }d = $d $(final_col "$1" "$2" "$d" | stats)"; done
    echo "$out"
  }
  echo "- Final greedy success after $last_checkpoint learning episodes, mean (min-max) over seeds ${seeds[*]}:"
  for preset in "${presets[@]}"; do
    for curriculum in lem uniform; do
      [[ -d $run/exp1/$preset-$curriculum-s${seeds[0]} ]] || continue
      echo "  $(series_name "$preset" "$curriculum"): $(summary_row "$preset" "$curriculum")."
    done
  done
  echo "- $lem_series reaches 80% greedy success at d = 0 after: $(first_reach "${presets[0]}" lem 0.8)"
  [[ -d $run/exp1/${presets[0]}-uniform-s${seeds[0]} ]] &&
    echo "  (uniform starts: $(first_reach "${presets[0]}" uniform 0.8))."
  echo "- Discount factor: see section 2 for whether gamma 0.999 scores fewer goals than 0.6 and 0.8."
  echo "- Noisy vision: misdetection ratio at d = 0 from $(pct2 "$(json_num misdetection_ratio "$run/exp4-noise${NOISE_LEVELS%% *}-d0.json")")" \
    "(P = ${NOISE_LEVELS%% *}) to $(pct2 "$(json_num misdetection_ratio "$run/exp4-noise${NOISE_LEVELS##* }-d0.json")") (P = ${NOISE_LEVELS##* });" \
    "greedy success at d = 0 from $(pct "$(json_num success_rate "$run/exp4-noise${NOISE_LEVELS%% *}-d0.json")")" \
    "to $(pct "$(json_num success_rate "$run/exp4-noise${NOISE_LEVELS##* }-d0.json")")."
  if [[ -n $exp4_track ]]; then
    echo "  $exp4_track's table at d = 0: $(pct "$(json_num success_rate "$run/exp4-$exp4_track-noise$track_noise-d0.json")")" \
      "at P = $track_noise ($(pct2 "$(json_num misdetection_ratio "$run/exp4-$exp4_track-noise$track_noise-d0.json")") misdetection, its level nearest 15%)."
  fi
  echo "- Learning speed (default configuration): 80% at d = 0 in $(awk -F, 'NR > 1 { s += $2; n++ } END { printf "%d of %d", s, n }' "$exp5_csv") seeds," \
    "after $(awk -F, 'NR > 1 && $2 { print $3 }' "$exp5_csv" | FMT=int stats) learning episodes and" \
    "$(awk -F, 'NR > 1 && $2 { print $4 }' "$exp5_csv" | FMT=sec stats) s of training (mean (min-max) over the seeds that reached it)."
  echo "- Where d = 1 fails (section 10, beyond, 319 states, 15000 episodes in one process): $(aligned_col beyond share | stats) of the"
  echo "  d = 1 episodes saw an aligned view (ball and goal in view, the ball in the goal's position bin); $(aligned_col beyond after | stats)"
  echo "  of those scored, $(aligned_col beyond without | stats) of the rest."
  copies_d1() {  # kind key -> that key's d = 1 success in each copy of that view kind, one a line
    local view
    for view in "${expert_views[@]}"; do
      [[ $view == "$1":* ]] && sed -nE "s/.*\"$2\":\{[^}]*\"1\":([-0-9.eE+]+).*/\1/p" "$run/exp11/$view.json"
    done
  }
  echo "- What a table can hold (section 11): a true-geometry expert scores $(per_d expert_success "$run/exp11/${expert_views[0]}.json")"
  echo "  at d = ${D_LIST// /, }; copied into tables of camera states it scores $(copies_d1 camera success | stats) at d = 1"
  echo "  (mean (min-max) over the layouts $EXPERT_LAYOUTS); into tables of true full-circle geometry,"
  polar_d1() {  # kind sectors... -> "K sectors x%, ..." (the copies' d = 1 success, per primitive)
    local kind=$1 sep="" k
    shift
    for k in "$@"; do
      printf '%s%s sectors %s' "$sep" "$k" "$(pct "$(sed -nE 's/.*"per_primitive_success":\{[^}]*"1":([-0-9.eE+]+).*/\1/p' "$run/exp11/$kind:$k.json")")"
      sep=", "
    done
  }
  echo "  $(polar_d1 geometry $EXPERT_SECTORS); into the same bins of the robot's own dead-reckoned memory,"
  echo "  $(polar_d1 tracker $EXPERT_TRACKER_SECTORS)."
  echo "- The policy search (section 12, in one process, seeds \`$SEEDS10\`), learned -> searched, mean (min-max):"
  for preset in "${EXP10_PRESETS[@]}"; do
    name=${preset%%:*}
    row=""
    for d in $D_LIST; do row+="${row:+, }d = $d $(exp12_col "$name" "$d" learned | stats) -> $(exp12_col "$name" "$d" searched | stats)"; done
    echo "  $name: $row; training $(exp12_col "$name" 0 total_s | FMT=sec stats) s in all."
  done
  if ((have_presets)); then
    echo "  Through qserver (section 7, seed ${seeds[0]}), d = 1 after ${BUDGET_CHECKPOINTS##* } episodes, learned -> searched:"
    row=""
    for preset in $BUDGET_PRESETS; do
      row+="${row:+; }$(awk -F, -v p="$preset" -v e="${BUDGET_CHECKPOINTS##* }" 'NR > 1 && $5 == 1 && $3 == e {
          if ($1 == p) before = $6; else if ($1 == p " + search") { after = $6; t = $4 } }
        END { printf "%s %.1f%% -> %.1f%% (%.0f s of training)", p, 100 * before, 100 * after, t }' "$exp7_csv")"
    done
    echo "  $row."
  fi
  orbit_row() {  # start -> "d = 0 a -> b, ..." over SEEDS13
    local out="" d
    for d in $D_LIST; do out+="${out:+, }d = $d $(exp13_col "$1" "$d" before | stats) -> $(exp13_col "$1" "$d" after | stats)"; done
    echo "$out"
  }
  echo "- What a table of camera states can hold (section 13, \`$ORBIT_LAYOUT\`, seeds \`$SEEDS13\`), before -> after the search:"
  echo "  a hand-written orbit table: $(orbit_row orbit); the layout learned by Watkins' Q(lambda) (beyond's learning): $(orbit_row learned)."
  echo
  echo "## How it was measured"
  echo
  echo "- Mode: **$mode**. Seeds (qserver \`--seed\`): ${seeds[*]}. Learning with $ROBOTS simulated robots in one"
  echo "  \`sim_agent\` process (experiment 7: $BUDGET_ROBOTS, as the main job), geometric vision, one \`qserver\` at a time"
  echo "  on a loopback-only DDS domain ($domain_base..)."
  echo "- Success rate: SPEC protocol, greedy (\`sim_agent --eval\`), starts drawn with \`--seed $EVAL_SEED\` at"
  echo "  \`--difficulty\` d, goals / episodes. $EVAL_N starts per d at intermediate checkpoints, $FINAL_EVAL_N at the last checkpoint"
  echo "  of experiment 1 and for the final numbers of experiment 5, unless a table says otherwise."
  echo "- Wall time: training only (the learning \`sim_agent\` runs), evaluation excluded; the server keeps"
  echo "  running (and learning) between chunks. Measured on a machine shared with other jobs, so take"
  echo "  times as indicative."
  if ((have_presets)); then
    echo "- Presets compared (\`qserver --preset\`): ${presets[*]}; uniform-start curves for: ${uniform_presets[*]}."
  else
    echo "- \`qserver --help\` lists no \`--preset\` in this build: only the default configuration was run"
    echo "  (PRESETS=\"$PRESETS\" was not used); its configuration, as logged, is listed below."
  fi
  echo "- Server configuration of each experiment-1 series, as qserver logged it at start-up (seed ${seeds[0]}):"
  echo
  for preset in "${presets[@]}"; do
    for curriculum in lem uniform; do
      f=$run/exp1/$preset-$curriculum-s${seeds[0]}/qserver.log
      [[ -f $f ]] && echo "  - $(series_name "$preset" "$curriculum"): \`$(grep -o 'config {.*}' "$f" | head -n 1 | cut -c8-)\`"
    done
  done
  echo
  echo "## 1. Learning from easy missions against uniform random starts"
  echo
  echo "Greedy success after $CHECKPOINTS learning episodes (evaluated at each of d = ${D_LIST// /, })."
  echo "Line: mean over seeds ${seeds[*]}; band: min-max over them; dashed: 50% and 80%."
  echo
  echo "![greedy success against learning episodes](figures/exp1_success_vs_episodes.png)"
  echo
  echo "![greedy success against training wall time](figures/exp1_success_vs_walltime.png)"
  echo
  echo "Learning episodes until the greedy success at d = 0 first reaches a threshold (first checkpoint at"
  echo "or above it; checkpoints at $CHECKPOINTS episodes):"
  echo
  echo "| series | 50% at d = 0 | 80% at d = 0 |"
  echo "|---|---|---|"
  for preset in "${presets[@]}"; do
    for curriculum in lem uniform; do
      [[ -d $run/exp1/$preset-$curriculum-s${seeds[0]} ]] || continue
      echo "| $(series_name "$preset" "$curriculum") | $(first_reach "$preset" "$curriculum" 0.5) | $(first_reach "$preset" "$curriculum" 0.8) |"
    done
  done
  echo
  echo "Greedy success at every checkpoint, mean (min-max) over the seeds:"
  echo
  echo "| series | episodes | training s | d = 0 | d = 0.3 | d = 0.6 | d = 1 |"
  echo "|---|---:|---:|---:|---:|---:|---:|"
  for preset in "${presets[@]}"; do
    for curriculum in lem uniform; do
      [[ -d $run/exp1/$preset-$curriculum-s${seeds[0]} ]] || continue
      for e in $CHECKPOINTS; do
        row="| $(series_name "$preset" "$curriculum") | $e | $(awk -F, -v p="$preset" -v c="$curriculum" -v e="$e" \
          'NR > 1 && $1 == p && $2 == c && $4 == e && $6 == 0 { print $5 }' "$exp1_csv" | FMT=sec stats) |"
        for d in $D_LIST; do
          row+=" $(awk -F, -v p="$preset" -v c="$curriculum" -v e="$e" -v d="$d" \
            'NR > 1 && $1 == p && $2 == c && $4 == e && $6 == d { print $7 }' "$exp1_csv" | stats) |"
        done
        echo "$row"
      done
    done
  done
  echo
  echo "## 2. Discount factor (paper Fig. 4)"
  echo
  echo "Accumulated goals in the learning episodes (the store's episode log, learning rows), configuration"
  echo "${presets[0]} (LEM) with \`--gamma\` set; $GAMMA_EPISODES learning episodes per run, seeds ${seeds[*]}."
  echo
  echo "![accumulated goals against learning episodes for three discount factors](figures/exp2_goals_vs_gamma.png)"
  echo
  echo "| gamma | goals in $GAMMA_EPISODES learning episodes, mean (min-max) | per seed | training s, mean |"
  echo "|---|---:|---|---:|"
  for gamma in $GAMMAS; do
    echo "| $gamma | $(awk -F, -v g="$gamma" 'NR > 1 && $1 == g { print $4 }' "$exp2_summary" | FMT=int stats) |" \
      "$(awk -F, -v g="$gamma" 'NR > 1 && $1 == g { printf "%s%s: %s", (n++ ? ", " : ""), $2, $4 }' "$exp2_summary") |" \
      "$(awk -F, -v g="$gamma" 'NR > 1 && $1 == g { s += $5; n++ } END { printf "%.1f", s / n }' "$exp2_summary") |"
  done
  echo
  mean_goals() { awk -F, -v g="$1" 'NR > 1 && $1 == g { s += $4; n++ } END { print s / n }' "$exp2_summary"; }
  g06=$(mean_goals 0.6) g08=$(mean_goals 0.8) g0999=$(mean_goals 0.999)
  if awk -v a="$g0999" -v b="$g06" -v c="$g08" 'BEGIN { exit !(a < b && a < c) }'; then
    verdict="**holds**: gamma 0.999 scored fewer goals on average than both 0.6 and 0.8"
  else
    verdict="**does not hold**: gamma 0.999 did not score fewer goals on average than both 0.6 and 0.8"
  fi
  min_others() { awk -F, 'NR > 1 && $1 != "0.999" { if (m == "" || $4 < m) m = $4 } END { print m }' "$exp2_summary"; }
  max_0999=$(awk -F, 'NR > 1 && $1 == "0.999" { if (m == "" || $4 > m) m = $4 } END { print m }' "$exp2_summary")
  if awk -v a="$max_0999" -v b="$(min_others)" 'BEGIN { exit !(a < b) }'; then
    spread="and every 0.999 seed scored fewer than every 0.6 and 0.8 seed"
  else
    spread="but the seed ranges overlap (best 0.999 seed $max_0999 goals, worst 0.6/0.8 seed $(min_others))"
  fi
  echo "The paper's ordering (0.999 scores fewer than 0.6 and 0.8) $verdict ($(printf '%.0f' "$g0999") against"
  echo "$(printf '%.0f' "$g06") and $(printf '%.0f' "$g08") goals), $spread."
  echo
  echo "## 3. Behaviours (paper Fig. 5)"
  echo
  echo "Greedy episodes of the policies of experiment 2 (seed ${seeds[0]}, after $GAMMA_EPISODES LEM episodes), from"
  echo "$BEHAVIOUR_N seeded starts at d = $BEHAVIOUR_D traced with \`sim_agent --eval --trace\`. Shown: $(
    [[ -n $common ]] && echo "the same starts for both discount factors, chosen as the first starts both policies score from with the ball out of view in the first frame (finding, then dribbling and shooting)" ||
      echo "for each policy, its first episodes that start with the ball out of view and end in a goal (then other goals, then any; no start was scored by both)")."
  echo "Robot path dark blue while the ball is in view and orange while it is lost; grey outlines every 0.5 s."
  echo
  for gamma in 0.999 0.6; do
    echo "- gamma $gamma: greedy success at d = $BEHAVIOUR_D over the $BEHAVIOUR_N traced starts" \
      "$(pct "$(json_num success_rate "$run/exp3-gamma$gamma.json")"); episodes drawn: $(cat "$run/exp3-gamma$gamma-chosen.txt");" \
      "$(awk -F, 'NR > 1 && $5 == 1 && $6 == 1' "$run/exp3-gamma$gamma-episodes.csv" | wc -l) goals from a lost-ball start," \
      "mean length of the goal episodes $(awk -F, 'NR > 1 && $5 == 1 { s += $4; n++ } END { printf (n ? "%.1f s" : "n/a"), (n ? s / n : 0) }' "$run/exp3-gamma$gamma-episodes.csv")."
  done
  echo
  echo "![paths, gamma 0.999](figures/exp3_paths_gamma0.999.png)"
  echo
  echo "![paths, gamma 0.6](figures/exp3_paths_gamma0.6.png)"
  echo
  echo "## 4. Noisy vision (paper Table 1)"
  echo
  echo "The policy of experiment 1 (${presets[0]} LEM, seed ${seeds[0]}, $last_checkpoint episodes, trained without noise and with"
  echo "geometric vision), evaluated greedily in render mode (\`--vision render --noise P\`: the camera image is"
  echo "drawn and segmented). Misdetection ratio: frames whose state differs from the noise-free geometric"
  echo "state, over all frames of the evaluation (sim_agent's \`misdetection_ratio\`)."
  echo
  echo "| noise P | misdetection ratio, d = 0 | greedy success, d = 0 ($NOISE_N starts) | misdetection ratio, d = 0.3 | greedy success, d = 0.3 ($NOISE_N_D03 starts) |"
  echo "|---:|---:|---:|---:|---:|"
  for p in $NOISE_LEVELS; do
    a=$run/exp4-noise$p-d0.json b=$run/exp4-noise$p-d0.3.json
    echo "| $p | $(pct2 "$(json_num misdetection_ratio "$a")") | $(pct "$(json_num success_rate "$a")") | $(pct2 "$(json_num misdetection_ratio "$b")") | $(pct "$(json_num success_rate "$b")") |"
  done
  echo
  if [[ -n $exp4_track ]]; then
    echo "The \`$exp4_track\` preset's table of experiment 1 (seed ${seeds[0]}, $last_checkpoint episodes), the track whose"
    echo "target is 80% at d = 0 at about 15% misdetection, through the same noise levels (its own rules in evaluation):"
    echo
    echo "| noise P | misdetection ratio, d = 0 | greedy success, d = 0 ($NOISE_N starts) |"
    echo "|---:|---:|---:|"
    for p in $NOISE_LEVELS; do
      a=$run/exp4-$exp4_track-noise$p-d0.json
      echo "| $p | $(pct2 "$(json_num misdetection_ratio "$a")") | $(pct "$(json_num success_rate "$a")") |"
    done
    echo
  fi
  if [[ " $NOISE_LEVELS " == *" 0 "* ]]; then
    echo "At P = 0 the render pipeline's state differs from the geometric one in" \
      "$(pct2 "$(json_num misdetection_ratio "$run/exp4-noise0-d0.json")") of the frames at d = 0 and" \
      "$(pct2 "$(json_num misdetection_ratio "$run/exp4-noise0-d0.3.json")") at d = 0.3 (SPEC asks for agreement in at least 99% of frames)."
    for d in 0 0.3; do disagreement "$run/exp4-noise0-d$d-trace.csv" "$d"; done
    echo
  fi
  echo "One successful episode at P = $table1_noise (the level whose measured ratio at d = 0 is nearest the paper's"
  echo "15%), from 40 traced starts at d = 0. Row t: the state the camera gave after primitive t and the"
  echo "motor command (L, R) of primitive t + 1; state step counts changes of the seen state; * marks a"
  echo "sub-state that differs from the noise-free one, errors counts them."
  echo
  cat "$run/exp4-table1.md"
  echo
  echo "## 5. Learning speed (default configuration)"
  echo
  echo "\`qserver\` with its defaults (no \`--preset\`), $ROBOTS robots; greedy success at d = 0 ($EVAL_N starts) after every"
  echo "$SPEED_CHUNK learning episodes, stopping at the first evaluation at or above 80% (at most $SPEED_MAX"
  echo "episodes); then the same policy at d = 0.3, 0.6 and 1 ($FINAL_EVAL_N starts each; the d = 0 column is the"
  echo "stopping evaluation). Configuration as logged: \`$(grep -o 'config {.*}' "$run/exp5/s${seeds[0]}/qserver.log" | head -n 1 | cut -c8-)\`"
  echo
  echo "| seed | 80% at d = 0 reached | learning episodes | training wall time, s | d = 0 | d = 0.3 | d = 0.6 | d = 1 |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|"
  awk -F, 'NR > 1 { printf "| %s | %s | %s | %.1f | %.1f%% | %.1f%% | %.1f%% | %.1f%% |\n", $1, ($2 ? "yes" : "no"), $3, $4, 100*$5, 100*$6, 100*$7, 100*$8 }' "$exp5_csv"
  echo "| mean (min-max) | $(awk -F, 'NR > 1 { s += $2; n++ } END { printf "%d of %d", s, n }' "$exp5_csv") |" \
    "$(awk -F, 'NR > 1 { print $3 }' "$exp5_csv" | FMT=int stats) | $(awk -F, 'NR > 1 { print $4 }' "$exp5_csv" | FMT=sec stats) |" \
    "$(for c in 5 6 7 8; do printf '%s | ' "$(awk -F, -v c="$c" 'NR > 1 { print $c }' "$exp5_csv" | stats)"; done)"
  echo
  echo "## 6. Presets side by side"
  echo
  ((have_presets)) || echo "No \`--preset\` in this qserver: only the default configuration is shown."
  ((have_presets)) || echo
  echo "Final greedy success after $last_checkpoint learning episodes (experiment 1), mean (min-max) over seeds ${seeds[*]}:"
  echo
  echo "| series | d = 0 | d = 0.3 | d = 0.6 | d = 1 | training wall time, s |"
  echo "|---|---:|---:|---:|---:|---:|"
  for preset in "${presets[@]}"; do
    for curriculum in lem uniform; do
      [[ -d $run/exp1/$preset-$curriculum-s${seeds[0]} ]] || continue
      row="| $(series_name "$preset" "$curriculum") |"
      for d in $D_LIST; do row+=" $(final_col "$preset" "$curriculum" "$d" | stats) |"; done
      echo "$row $(final_time "$preset" "$curriculum" | FMT=sec stats) |"
    done
  done
  echo
  echo "## 7. Beyond the paper: the two tracks with a longer training budget"
  echo
  if ((have_presets)); then
    echo "Presets $BUDGET_PRESETS, seed ${seeds[0]}, trained by $BUDGET_ROBOTS robots in one \`sim_agent\` (as in the main job) to"
    echo "$BUDGET_CHECKPOINTS learning episodes on one server each;"
    echo "greedy success ($FINAL_EVAL_N starts per d) after each. Targets (issue 3): same 319 states (\`beyond\`):"
    echo "95% at d = 0, 70% at d = 0.3, 30% at d = 1; richer states (\`rich\`): 70% at d = 1; each within 2 minutes"
    echo "of training wall time. The outcome columns count the d = 1 evaluation's episodes that ended with the"
    echo "ball out, the robot out, or the 60 s limit. Rows \"+ search\": the last table after the policy search"
    echo "(\`qrefine $(search_args beyond --) --seed ${seeds[0]}\`; for rich \`qrefine $(search_args rich --) --seed ${seeds[0]}\`; section 12), evaluated through a qserver resumed from the"
    echo "searched store; their training time is the Q-learning's plus the search's."
    echo
    echo "| preset | learning episodes | training wall time, s | d = 0 | d = 0.3 | d = 0.6 | d = 1 | d = 1: ball out / robot out / 60 s |"
    echo "|---|---:|---:|---:|---:|---:|---:|---|"
    awk -F, 'NR > 1 { key = $1 "," $3; if (!(key in t)) { order[++n] = key; t[key] = $4 }
                      s[key, $5] = $6; if ($5 == 1) out[key] = $8 " / " $9 " / " $10 }
      END { for (i = 1; i <= n; i++) { k = order[i]; split(k, kk, ",")
              printf "| %s | %s | %.1f | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %s |\n", kk[1], kk[2], t[k],
                100 * s[k, 0], 100 * s[k, 0.3], 100 * s[k, 0.6], 100 * s[k, 1], out[k] } }' "$exp7_csv"
  else
    echo "No \`--preset\` in this qserver: nothing to compare."
  fi
  echo
  echo "## 8. State layouts side by side"
  echo
  if ((have_presets)); then
    echo "The \`beyond\` preset's learning (seed ${seeds[0]}, $LAYOUT_EPISODES learning episodes) on each state layout"
    echo "(\`qserver --preset beyond --states LAYOUT\`, \`common/state_layout.h\`); greedy success, $FINAL_EVAL_N starts per d."
    echo "\`rich\` is the layout of every finer bin (not the preset \`rich\`, which learns \`bearing=6,walls=1\` by SARSA(lambda)); \`memory=2\` keeps a lost"
    echo "object's last size and the goal's last orientation; \`bearing=3\` its bearing now, dead-reckoned from the"
    echo "robot's own wheel commands since it was last seen, in three sectors a side (\`common/last_seen_tracker.h\`)."
    echo
    echo "| layout | table rows | training wall time, s | d = 0 | d = 0.3 | d = 0.6 | d = 1 | d = 1: ball out / robot out / 60 s |"
    echo "|---|---:|---:|---:|---:|---:|---:|---|"
    awk -F, 'NR > 1 { key = $1; if (!(key in t)) { order[++n] = key; rows[key] = $2; t[key] = $5 }
                      s[key, $6] = $7; if ($6 == 1) out[key] = $9 " / " $10 " / " $11 }
      END { for (i = 1; i <= n; i++) { k = order[i]; name = k; gsub(/\+/, ",", name)
              printf "| `%s` | %s | %.1f | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %s |\n", name, rows[k], t[k],
                100 * s[k, 0], 100 * s[k, 0.3], 100 * s[k, 0.6], 100 * s[k, 1], out[k] } }' "$exp8_csv"
  else
    echo "No \`--preset\` in this qserver: nothing to compare."
  fi
  echo
  echo "## 9. The evaluation rules, paired"
  echo
  if ((have_presets)); then
    echo "The final tables of experiment 7 (${BUDGET_CHECKPOINTS##* } learning episodes) evaluated with both of the presets'"
    echo "evaluation rules (as in section 7: the chatter rule, and the loop rule with decay 0.9 in beyond, 0.98 in rich) and, on copies of the"
    echo "same store, with one or both off (\`--chatter-rule false\`, \`--loop-decay 1\`): the same table, the same"
    echo "$FINAL_EVAL_N starts per d; only the greedy answer in a state revisited within an episode differs."
    echo
    echo "| preset | rules on | d = 0 | d = 0.3 | d = 0.6 | d = 1 |"
    echo "|---|---|---:|---:|---:|---:|"
    awk -F, 'NR > 1 { key = $1 "," $2; if (!(key in seen)) { seen[key] = 1; order[++n] = key } s[key, $3] = $4 }
      END { for (i = 1; i <= n; i++) { k = order[i]; split(k, kk, ",")
              printf "| %s | %s | %.1f%% | %.1f%% | %.1f%% | %.1f%% |\n", kk[1], kk[2],
                100 * s[k, 0], 100 * s[k, 0.3], 100 * s[k, 0.6], 100 * s[k, 1] } }' "$exp9_csv"
  else
    echo "No \`--preset\` in this qserver: nothing to compare."
  fi
  echo
  echo "## 10. Seeds: the presets' learning in one process"
  echo
  echo "Sections 7 to 9 train one table per configuration. Here the presets' learning runs on seeds"
  echo "\`$SEEDS10\` ($EPISODES10 learning episodes, 8 simulated robots taking turns, then $STARTS10 SPEC starts per d from"
  echo "seed $EVAL_SEED) in one process each:"
  echo "\`build/bin/learn_in_process --preset P --states S --seed N --eval-loop-decays ${EXP10_DECAYS// /,}\`"
  echo "(trainer/learn_in_process.cpp: the server's Learner and sim_agent's SimRobot in one thread, no DDS;"
  echo "deterministic, so a row reruns exactly). The loop rule acts on evaluation only, so each table is"
  echo "learned once and evaluated with the rule at each decay: each preset's rows share its tables and"
  echo "its training time. Mean (min-max) over the seeds."
  echo
  echo "| preset | states | loop rule | training s | d = 0 | d = 0.3 | d = 0.6 | d = 1 |"
  echo "|---|---|---|---:|---:|---:|---:|---:|"
  for config in "${EXP10_CONFIGS[@]}"; do
    name=${config%%:*} rest=${config#*:}
    states=${rest%%:*} decay=${rest#*:}
    rows() { awk -F, -v n="$name" -v s="${states//,/+}" -v l="$decay" -v d="$1" -v c="$2" 'NR > 1 && $1 == n && $2 == s && $3 == l && $6 == d { print $c }' "$exp10_csv"; }
    rule=$([[ $decay == 1 ]] && echo off || echo "decay $decay")
    printf '| %s | `%s` | %s | %s | %s | %s | %s | %s |\n' "$name" "$states" "$rule" "$(rows 0 5 | FMT=sec stats)" \
      "$(rows 0 7 | stats)" "$(rows 0.3 7 | stats)" "$(rows 0.6 7 | stats)" "$(rows 1 7 | stats)"
  done
  echo
  echo "Where d = 1 fails. An episode *saw an aligned view* if at some state the ball and the goal were"
  echo "both in view with the ball in the goal's image position bin: the robot behind the ball as seen"
  echo "from the goal, the position the easy missions start from. The same d = 1 evaluations (loop rule"
  echo "at the preset's decay), split by that; mean (min-max) over the seeds:"
  echo
  echo "| preset | states | saw an aligned view | success after one | success without |"
  echo "|---|---|---:|---:|---:|"
  for preset in "${EXP10_PRESETS[@]}"; do
    name=${preset%%:*} states=${preset#*:}
    printf '| %s | `%s` | %s | %s | %s |\n' "$name" "$states" "$(aligned_col "$name" share | stats)" \
      "$(aligned_col "$name" after | stats)" "$(aligned_col "$name" without | stats)"
  done
  echo
  echo "## 11. What a table can hold: a true-geometry expert, copied"
  echo
  echo "A hand-coded shooter that sees the true geometry (research/expert_controller.h: go to the point"
  echo "behind the ball on the goal-ball line, circle the ball when close and not behind it, push when"
  echo "behind) drove $EXPERT_EPISODES episodes (starts at d = ${D_LIST// /, } in turn). Each primitive counted the"
  echo "expert's action in the state it was decided in; the copy is the table Q(s, a) = n(s, a) / n(s),"
  echo "whose greedy action is each state's most frequent expert action. *Majority share*: the share of"
  echo "the expert's primitives on which it did its state's most frequent action (1 would mean the state"
  echo "fixes the action). Camera views are the robot's own discretised image (the layouts of section 8);"
  echo "their copies are evaluated as a learned table is (the Learner, the \`beyond\` preset's rules,"
  echo "one action per state change) and also one primitive at a time. Geometry views are what no"
  echo "camera gives: the true bearing (K sectors of the full circle) and distance (4 bins for the"
  echo "ball, 3 for the goal) of both objects, in view or not. Tracker views are the same bins of the"
  echo "robot's own estimate (common/last_seen_tracker.h: from the image when in view, dead-reckoned"
  echo "from its own wheel commands when not, unknown until first seen): what a camera layout with"
  echo "that memory would see. Geometry and tracker copies are evaluated one primitive at a time."
  echo "$STARTS10 SPEC starts per d from seed $EVAL_SEED, as section 10."
  echo "Command: \`build/bin/expert_copy --states S\` or \`--geometry-sectors K\` or \`--tracker-sectors K\`, \`--episodes $EXPERT_EPISODES --eval-starts $STARTS10\`."
  echo
  f=$run/exp11/${expert_views[0]}.json
  echo "The expert itself, from the same starts: $(per_d expert_success "$f") at d = ${D_LIST// /, }."
  echo
  echo "| view | states | visited | majority share | copy, per state change: d = 0 / 0.3 / 0.6 / 1 | copy, per primitive: d = 0 / 0.3 / 0.6 / 1 |"
  echo "|---|---:|---:|---:|---|---|"
  for view in "${expert_views[@]}"; do
    f=$run/exp11/$view.json
    printf '| %s | %s | %s | %s | %s | %s |\n' "${view/:/ }" "$(json_num state_count "$f")" "$(json_num states_seen "$f")" \
      "$(awk -v r="$(json_num majority_share "$f")" 'BEGIN { printf "%.2f", r }')" "$(per_d success "$f")" "$(per_d per_primitive_success "$f")"
  done
  echo
  echo "## 12. The policy search: the learned greedy policy, searched by rollouts"
  echo
  echo "A second stage of learning (trainer/policy_search.h): from the learned table, $SEARCH_TRIES times (rich: ${RICH_SEARCH%% *}), a state"
  echo "visited by a failed episode gets another greedy action, and the change is kept only if the"
  echo "greedy policy then scores more goals on the search's own training starts (N / 6, N / 3, N / 3 and"
  echo "N at d = 0, 0.3, 0.6, 1, N = $SEARCH_STARTS, rich: $(echo "$RICH_SEARCH" | cut -d' ' -f2), not the evaluation's starts); only the episodes that visited the"
  echo "state are replayed. The same presets, seeds (\`$SEEDS10\`), learning ($EPISODES10 episodes) and SPEC"
  echo "evaluation ($STARTS10 starts per d from seed $EVAL_SEED, loop rule at the preset's decay) as section 10;"
  echo "rich's search stops early once its plays and replays have simulated $(echo "$RICH_SEARCH" | cut -d' ' -f3) primitives."
  echo "\`build/bin/learn_in_process --preset P --seed N $(search_args beyond --search-) --search-threads 2\`"
  echo "(rich: \`$(search_args rich --search-)\`)."
  echo "Mean (min-max) over the seeds; times are wall seconds on this machine, the search on both cores."
  echo
  echo "| preset | states | table | d = 0 | d = 0.3 | d = 0.6 | d = 1 | training s |"
  echo "|---|---|---|---:|---:|---:|---:|---:|"
  for preset in "${EXP10_PRESETS[@]}"; do
    name=${preset%%:*} states=${preset#*:}
    printf '| %s | `%s` | learned | %s | %s | %s | %s | %s |\n' "$name" "$states" "$(exp12_col "$name" 0 learned | stats)" \
      "$(exp12_col "$name" 0.3 learned | stats)" "$(exp12_col "$name" 0.6 learned | stats)" "$(exp12_col "$name" 1 learned | stats)" \
      "$(exp12_col "$name" 0 train_s | FMT=sec stats)"
    printf '| %s | `%s` | searched | %s | %s | %s | %s | %s |\n' "$name" "$states" "$(exp12_col "$name" 0 searched | stats)" \
      "$(exp12_col "$name" 0.3 searched | stats)" "$(exp12_col "$name" 0.6 searched | stats)" "$(exp12_col "$name" 1 searched | stats)" \
      "$(exp12_col "$name" 0 total_s | FMT=sec stats)"
  done
  echo
  echo "Per seed, d = 1, learned -> searched (changes kept, of the tries made):"
  echo
  for preset in "${EXP10_PRESETS[@]}"; do
    name=${preset%%:*}
    echo "- $name: $(awk -F, -v n="$name" 'NR > 1 && $1 == n && $8 == 1 { printf "%sseed %s %.1f%% -> %.1f%% (%d of %d)", sep, $3, 100 * $9, 100 * $10, $6, $7; sep = ", " }' "$exp12_csv")."
  done
  echo
  echo "## 13. What a table of camera states can hold: a hand-written policy, searched"
  echo
  echo "Section 11's copies measure what a table holds of a controller that decides by the true geometry."
  echo "This measures what a table of camera states can hold at all: a policy written for the states"
  echo "themselves (research/orbit_policy.h) in \`$ORBIT_LAYOUT\` (objects in view in the paper's bins, lost ones"
  echo "by the bearing the robot dead-reckons for them), so that its table is exactly the policy. It looks"
  echo "round until it has seen both objects, goes to the ball, circles a near ball with the ball's remembered"
  echo "bearing held at 60-90 degrees until the goal's remembered bearing comes round to the ball's, then"
  echo "faces the ball and pushes. The table is written by hand, not learned. It is then searched exactly as"
  echo "section 12 searches the rich preset's learned tables, with the search seed below; beside it, the same"
  echo "layout learned by the \`beyond\` preset's Watkins Q(lambda) ($EPISODES10 episodes, that seed) and searched the"
  echo "same way. Section 12's rich rows are this layout with \`walls=1\` learned by SARSA(lambda). SPEC evaluation, $STARTS10 starts"
  echo "per d from seed $EVAL_SEED, the \`beyond\` preset's rules. Commands:"
  echo "\`build/bin/orbit_table --states $ORBIT_LAYOUT --seed N --eval-starts $STARTS10 $(search_args rich --search-)\`"
  echo "and \`build/bin/learn_in_process --preset beyond --states $ORBIT_LAYOUT --seed N --eval-starts $STARTS10 $(search_args rich --search-)\`."
  echo
  echo "| start table | seed | d = 0 | d = 0.3 | d = 0.6 | d = 1 | search s |"
  echo "|---|---:|---|---|---|---|---:|"
  for start in orbit learned; do
    for seed in $SEEDS13; do
      row="| $([[ $start == orbit ]] && echo "hand-written orbit" || echo "learned by Watkins' Q(lambda)") | $seed |"
      for d in $D_LIST; do
        row+=" $(awk -F, -v n="$start" -v s="$seed" -v d="$d" 'NR > 1 && $1 == n && $2 == s && $5 == d { printf "%.1f%% -> %.1f%%", 100 * $6, 100 * $7 }' "$exp13_csv") |"
      done
      echo "$row $(awk -F, -v n="$start" -v s="$seed" 'NR > 1 && $1 == n && $2 == s && $5 == 0 { printf "%.1f", $3 }' "$exp13_csv") |"
    done
  done
} >"$results"

log "done in ${SECONDS} s: $results, docs/figures/"
