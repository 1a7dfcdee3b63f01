#!/usr/bin/env bash
# deploy/reproduce.sh [--quick] [--out DIR] [--render RUN]: re-runs the paper's experiments
# through the real qserver and sim_agent processes over DDS (loopback only), keeps every raw
# output in a run directory and has build/bin/results_report (report/results_report.cpp) compute
# the figures and write RESULTS.md whole, the PNG figures beside it in figures/. Where they go:
# a full run replaces docs/RESULTS.md and docs/figures/exp*.png; --quick writes them into its run
# directory (build/reproduce/<time>/RESULTS.md and figures/) and leaves docs/ alone; --out DIR
# writes them to DIR/RESULTS.md and DIR/figures/ in either mode. --render RUN runs no experiment:
# it draws section 1's figures and writes RESULTS.md again from the run directory RUN (its
# manifest.txt gives the mode, hence where they go). Every success rate is docs/EVALUATION.md's
# evaluation protocol: the greedy policy (sim_agent --eval), seeded starts (--seed 2026) at
# d = 0, 0.3, 0.6 and 1.
#   1. LEM against uniform random starts: greedy success against learning episodes and wall time
#   2. discount factor (Fig. 4): accumulated goals against learning episodes, gamma 0.6/0.8/0.999
#   3. behaviours (Fig. 5): top-down paths of greedy episodes, gamma 0.999 against 0.6
#   4. noisy vision (Table 1): misdetection ratio and greedy success against the noise level,
#      and a Table-1-like log of one successful noisy episode
#   5. learning speed: episodes and wall time to 80% greedy success at d = 0
#   6. presets side by side (qserver --preset)
#   7. the two beyond-the-paper tracks (presets beyond and rich) trained for longer, then searched
#   8. state layouts (LAYOUTS) side by side under the beyond preset's learning
#   9. the evaluation rules (chatter, loop): experiment 7's final tables evaluated with each off
#  10. seeds: the presets' learning over SEEDS10 in one process per run (learn_in_process)
#  11. a true-geometry expert copied into tables (research/expert_copy)
#  12. the policy search on each preset's learned table over SEEDS10 (learn_in_process)
#  13. a hand-written table of camera states, searched (research/orbit_table), over SEEDS13
#  14. several robots: shooters against scripted keepers, and a learning goalkeeper (learn_keeper)
# --quick (or VBRL_REPRO_QUICK=1): one or two seeds, few episodes and starts; every section
# runs end to end in a few minutes, for checking the pipeline, not the figures.
#
# Knobs (environment): PRESETS (default "paper beyond rich"), UNIFORM_PRESETS (presets that also
# get a uniform-start curve, default: the first), SEEDS, LAYOUTS, VBRL_DOMAIN_BASE (first DDS
# domain id, default 160; one id per server, 40 ids from it in turn: 160..199), VBRL_REPRO_RUN (the run directory,
# default build/reproduce/<time>), VBRL_REPRO_OUT (as --out), VBRL_REPRO_BIN (a directory of
# already built binaries to use instead of building; the render test's), VBRL_REPRO_REUSE (an
# earlier run directory whose sections 10 to 14, the in-process ones, are copied instead of
# run, but for the outputs it lacks (a preset added since), which run here: only where their
# code has not changed since, which tests/test_determinism.cpp's pins show; RESULTS.md says so).
# Layout of the run directory: manifest.txt (the configuration below, one KEY=value a line),
# bin/ (the binaries used), figures/, one folder per section (exp1/ ... exp14/) holding the
# stores, logs, JSON lines, traces and CSVs the binaries wrote (results_report reads only these),
# and a quick run's RESULTS.md. Everything the script writes is there, in DIR of --out, in
# build/ (the build) or, for a full run without --out, in docs/.
set -euo pipefail
started=$EPOCHSECONDS

usage() { sed -n '2,40p' "$0" | sed 's/^# \{0,1\}//'; }
mode=full
[[ ${VBRL_REPRO_QUICK:-0} == 1 ]] && mode=quick
out_dir=${VBRL_REPRO_OUT:-}
render_run=""
while (($#)); do
  case $1 in
    --quick) mode=quick ;;
    --out) [[ -n ${2:-} ]] || { echo "reproduce: --out needs a directory" >&2; exit 2; }; out_dir=$2; shift ;;
    --render) [[ -n ${2:-} ]] || { echo "reproduce: --render needs a run directory" >&2; exit 2; }; render_run=$2; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "reproduce: unknown argument '$1' (expected --quick, --out DIR, --render RUN)" >&2; exit 2 ;;
  esac
  shift
done
# Directories named on the command line are the caller's; the script then works from the checkout.
[[ -n $out_dir ]] && out_dir=$(realpath -m "$out_dir")
prebuilt_bin=""
[[ -n ${VBRL_REPRO_BIN:-} ]] && prebuilt_bin=$(realpath "$VBRL_REPRO_BIN")
if [[ -n $render_run ]]; then
  render_run=$(realpath -m "$render_run")
  [[ -f $render_run/manifest.txt ]] || { echo "reproduce: --render $render_run: no manifest.txt there" >&2; exit 2; }
  mode=$(sed -n 's/^mode=//p' "$render_run/manifest.txt")  # the mode the run was made in
fi
cd "$(dirname "$0")/.."

# ---- configuration: everything below is written to manifest.txt and into RESULTS.md ------------
D_LIST="0 0.3 0.6 1"
ROBOTS=4            # simulated robots per sim_agent process (learning and evaluation)
BUDGET_ROBOTS=32    # exp. 7: robots of its one learning sim_agent process, as in deploy/train.sh
EVAL_SEED=2026      # evaluation starts (docs/EVALUATION.md)
GAMMAS="0.6 0.8 0.999"
TABLE1_STARTS=40    # exp. 4: traced starts for the Table-1 log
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
  LAYOUTS=${LAYOUTS:-"paper relative=1 memory=2 relative=1,memory=2 bearing=3 rich"}
  SEEDS10="1 2 3 4 5 6" EPISODES10=15000 STARTS10=300  # exp. 10: seeds, episodes, starts per d
  EPISODES10_OF="rich-far:45000 rich-far-gate:45000 rich-far-hold:45000 rich-far-wary:45000"  # exp. 10 and 12: presets that learn longer than EPISODES10
  EXPERT_EPISODES=20000                      # exp. 11: expert episodes copied into each table
  EXPERT_LAYOUTS="paper relative=1 memory=2 bearing=3 rich"
  EXPERT_SECTORS="12 24 36"
  EXPERT_TRACKER_SECTORS="12 24"
  SEARCH_TRIES=600                           # exp. 7 and 12: the policy search's candidate changes
  SEARCH_STARTS=600                          # ... and its training starts N at d = 1
  RICH_SEARCH="1500 1200 110000000"          # ... for the rich preset: tries, N, work budget (primitives)
  SEEDS13="1 2 3"                            # exp. 13: search seeds (and learning seeds)
  SEEDS14="1 2 3 4" STARTS14=500             # exp. 14: learning seeds, evaluation starts per d and keeper
  BLIND_EPISODES=45000 AWARE_EPISODES=90000 GOALIE_EPISODES=20000  # exp. 14: learning episodes
  SEEDS14X="1 2"                             # exp. 14: seeds of the co-learning and the two-shooter runs
  COLEARN_EPISODES=20000 COLEARN_STARTS=200 COLEARN_CURVE="1000 100"  # ... co-learning episodes, starts per cell, curve every / starts
  TEAM_EPISODES=10000                        # ... learning episodes of one and of two shooters against v = 0.25
else
  SEEDS=${SEEDS:-"1 2"}
  CHECKPOINTS="100 200"
  EVAL_N=20
  FINAL_EVAL_N=20
  GAMMA_EPISODES=200
  BEHAVIOUR_D=0.3 BEHAVIOUR_N=20
  NOISE_LEVELS="0 0.2"
  NOISE_N=20 NOISE_N_D03=10
  SPEED_CHUNK=100 SPEED_MAX=200
  BUDGET_CHECKPOINTS="200 400"
  LAYOUT_EPISODES=200
  LAYOUTS=${LAYOUTS:-"paper bearing=3"}
  SEEDS10="1 2" EPISODES10=300 STARTS10=20
  EPISODES10_OF="rich-far:900 rich-far-gate:900 rich-far-hold:900 rich-far-wary:900"
  EXPERT_EPISODES=200
  EXPERT_LAYOUTS="paper bearing=3"
  EXPERT_SECTORS="12"
  EXPERT_TRACKER_SECTORS="12"
  SEARCH_TRIES=10
  SEARCH_STARTS=30
  RICH_SEARCH="10 30 1000000"
  SEEDS13="1"
  SEEDS14="1" STARTS14=20
  BLIND_EPISODES=900 AWARE_EPISODES=1800 GOALIE_EPISODES=300
  SEEDS14X="1"
  COLEARN_EPISODES=300 COLEARN_STARTS=20 COLEARN_CURVE="100 10"
  TEAM_EPISODES=300
fi
BUDGET_PRESETS="beyond rich"
EXP10_PRESETS="beyond:paper rich:bearing=6,walls=1 rich-optimistic:bearing=6,walls=1 rich-far:bearing=6,walls=1 rich-far-gate:bearing=6,walls=1,gate=2 rich-far-hold:bearing=6,walls=1,gate=3 rich-far-wary:bearing=6,walls=1,gate=3,wary=1 rich-319:paper"  # preset:states, as the presets set them (server/preset.cpp)
EXP10_DECAYS="0.9 0.98 1"  # exp. 10: loop-rule decays each table is evaluated with (beyond 0.9, rich 0.98, off)
ORBIT_LAYOUT="bearing=6"   # exp. 13: the layout the hand-written orbit policy is written in
KEEPER_LEVELS="none still 0.25 0.5 1"  # exp. 14: scripted keepers: none, standing, following the ball at v of the top speed
KEEPER_D="0 0.3 1"                     # exp. 14: the d of the shooters' table
BLIND_STATES="bearing=6,walls=1"          # exp. 14: rich-far's layout (server/preset.cpp), keeper-blind
AWARE_STATES="bearing=6,walls=1,keeper=1" # ... and with the keeper against the ball's line (keeper=1)
COLEARN_SCHEMES="simultaneous alternating"  # exp. 14: co-learning schemes, each from the same solo shooter (co_learn)
TEAM_KEEPER=0.25                           # exp. 14: the keeper one and two shooters learn and score against (team_play)
PRESETS=${PRESETS:-"paper beyond rich"}
REUSED=""  # VBRL_REPRO_REUSE's run and commit, once sections 10 to 14 are copied from it
REUSE_RAN=""  # with VBRL_REPRO_REUSE: the in-process outputs run here, the reused run lacking them
domain_base=${VBRL_DOMAIN_BASE:-160}

run=${render_run:-${VBRL_REPRO_RUN:-build/reproduce/$(date +%Y%m%d-%H%M%S)}}
# Where RESULTS.md and figures/ go unless named: only a full run replaces the committed docs/ ones.
if [[ -z $out_dir ]]; then
  out_dir=$run
  [[ $mode == full ]] && out_dir=docs
fi
figures=$run/figures  # copied to $out_dir/figures/ with RESULTS.md at the end, so the two always match
mkdir -p "$run" "$figures"
unset CYCLONEDDS_URI  # the binaries then use deploy/cyclonedds-loopback.xml: nothing leaves the host
# log MESSAGE: the progress line (build/bin/progress_step, common/progress_line.h): sections done
# of the 14 (a message "exp N: ..." starts section N), their rate and the time left at it, and
# the message; rewritten in place on a terminal, a plain line each call elsewhere. Before the
# build, and if progress_step is missing, a plain line.
sections=14 section=0
log() {
  [[ $* =~ ^exp\ ([0-9]+): ]] && section=${BASH_REMATCH[1]}
  [[ $* == done:* ]] && section=$((sections + 1))
  local message
  message="$* ($((EPOCHSECONDS - started)) s)"
  if [[ -x ${bin:-}/progress_step ]]; then
    "$bin/progress_step" --what "reproduce sections" --done "$((section > 0 ? section - 1 : 0))" --total "$sections" \
      --started "$started" --detail "$message"
  else
    printf '[reproduce %4ds] %s\n' "$((EPOCHSECONDS - started))" "$*"
  fi
}

# ---- build ---------------------------------------------------------------------------------
tools=(qserver sim_agent store_curve draw_paths table1_log learn_in_process expert_copy orbit_table qrefine
  learn_keeper co_learn team_play results_report progress_step)
build_log=$run/build.log
if [[ -n $render_run ]]; then
  tools=(results_report progress_step)
  build_log=$run/render-build.log
fi
if [[ -n $prebuilt_bin ]]; then
  bin=$prebuilt_bin
else
  [[ -x build/bin/qserver && -x build/bin/sim_agent ]] || deploy/setup.sh
  cmake -S . -B build >"$build_log" 2>&1
  if ! cmake --build build -j2 --target "${tools[@]}" >>"$build_log" 2>&1; then
    tail -n 40 "$build_log" >&2
    echo "reproduce: build failed (log: $build_log)" >&2
    exit 1
  fi
  # A private copy of the binaries: others may rebuild build/bin while this runs.
  mkdir -p "$run/bin"
  for tool in "${tools[@]}"; do cp "build/bin/$tool" "$run/bin/"; done
  bin=$run/bin
fi
for tool in "${tools[@]}"; do
  [[ -x $bin/$tool ]] || { echo "reproduce: $bin/$tool missing" >&2; exit 1; }
done
# plots.py draws the figures, run by Debian's /usr/bin/python3 (python3-matplotlib); the tools
# find it in ../share/vbrl beside their bin/, where the build puts it and where the private copy
# of the binaries gets its own.
if [[ -n $prebuilt_bin ]]; then
  plots=$bin/../share/vbrl/plots.py
else
  mkdir -p "$run/share/vbrl" && cp report/plots.py "$run/share/vbrl/"
  plots=$run/share/vbrl/plots.py
fi
[[ -f $plots ]] || { echo "reproduce: $plots missing (a build puts it beside bin/)" >&2; exit 1; }
built=$EPOCHSECONDS
if [[ -n $prebuilt_bin ]]; then log "binaries: $bin"; else log "built in $((built - started)) s"; fi

# ---- sections 1 to 14; --render skips to the figures of section 1 and RESULTS.md -------------
if [[ -z $render_run ]]; then
read -r -a presets <<<"$PRESETS"
UNIFORM_PRESETS=${UNIFORM_PRESETS:-${presets[0]}}
read -r -a seeds <<<"$SEEDS"
exp4_track=""  # the 319-state track's noise target is the beyond preset's (section 4)
[[ " ${presets[*]} " == *" beyond "* && ${presets[0]} != beyond ]] && exp4_track=beyond
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
git diff --quiet HEAD 2>/dev/null || commit+=" (with uncommitted changes)"
command=deploy/reproduce.sh
[[ $mode == quick ]] && command+=" --quick"

# manifest.txt: what results_report needs to know of the run besides the files themselves.
manifest_keys=(mode command commit started built D_LIST ROBOTS BUDGET_ROBOTS EVAL_SEED GAMMAS TABLE1_STARTS SEEDS
  CHECKPOINTS EVAL_N FINAL_EVAL_N GAMMA_EPISODES BEHAVIOUR_D BEHAVIOUR_N NOISE_LEVELS NOISE_N NOISE_N_D03 SPEED_CHUNK
  SPEED_MAX BUDGET_CHECKPOINTS LAYOUT_EPISODES LAYOUTS SEEDS10 EPISODES10 EPISODES10_OF STARTS10 EXPERT_EPISODES EXPERT_LAYOUTS
  EXPERT_SECTORS EXPERT_TRACKER_SECTORS SEARCH_TRIES SEARCH_STARTS RICH_SEARCH SEEDS13 BUDGET_PRESETS EXP10_PRESETS
  EXP10_DECAYS SEEDS14 STARTS14 KEEPER_LEVELS KEEPER_D BLIND_STATES AWARE_STATES BLIND_EPISODES AWARE_EPISODES
  REUSED REUSE_RAN GOALIE_EPISODES SEEDS14X COLEARN_SCHEMES COLEARN_EPISODES COLEARN_STARTS COLEARN_CURVE TEAM_KEEPER TEAM_EPISODES
  ORBIT_LAYOUT PRESETS UNIFORM_PRESETS exp4_track domain_base)
for key in "${manifest_keys[@]}"; do printf '%s=%s\n' "$key" "${!key}"; done >"$run/manifest.txt"
grep -m 1 '^model name' /proc/cpuinfo | cut -d: -f2- | { read -r cpu; printf 'cpu=%s\ncores=%s\n' "$cpu" "$(nproc)"; } \
  >>"$run/manifest.txt"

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
  next_domain=$((next_domain >= domain_base + 39 ? domain_base : next_domain + 1))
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
# timed NAME command...: runs the command with its start and end times (s since the epoch)
# written to NAME.time, one a line; results_report sums them into training wall times.
timed() {
  local name=$1
  shift
  date +%s.%N >"$name.time"
  "$@"
  date +%s.%N >>"$name.time"
}
# train_to DIR TARGET SEED: learn on the current server from `trained` up to TARGET episodes
# (the caller's variable, dynamically scoped) into DIR/train-TARGET.{json,time}.
train_to() {
  local dir=$1 target=$2 seed=$3
  timed "$dir/train-$target" run_agent "$dir/train-$target.json" --episodes "$((target - trained))" \
    --seed "$((seed * 100000 + target))"
  trained=$target
}
# The policy search's options for a preset's tables, with prefix "--" (qrefine) or "--search-"
# (learn_in_process): rich's 2640 rows get more tries and training starts, within a work budget
# that keeps learning plus search near 2 minutes on this machine (RICH_SEARCH).
search_args() {  # preset prefix
  if [[ $1 == rich* ]]; then  # rich's search for every rich-* preset (rich-319: on 319 rows)
    read -r tries starts budget <<<"$RICH_SEARCH"
    echo "${2}tries $tries ${2}starts $starts ${2}max-primitives $budget"
  else
    echo "${2}tries $SEARCH_TRIES ${2}starts $SEARCH_STARTS"
  fi
}
# The learning episodes of exp. 10 and 12 for a preset: its EPISODES10_OF entry, else EPISODES10.
episodes10() {  # preset
  local entry
  for entry in $EPISODES10_OF; do [[ ${entry%%:*} == "$1" ]] && { echo "${entry#*:}"; return; }; done
  echo "$EPISODES10"
}
# Two runs at a time: run_pairs FUNCTION ARG...: FUNCTION ARG for every ARG, two at once.
run_pairs() {
  local fn=$1 i
  shift
  local args=("$@")
  for ((i = 0; i < ${#args[@]}; i += 2)); do
    $fn ${args[i]} &
    if ((i + 1 < ${#args[@]})); then $fn ${args[i + 1]} & fi
    wait
  done
}

# ---- 1 and 6. greedy success against learning, per preset and curriculum -----------------------
# exp1/PRESET-CURRICULUM-sSEED/: train-E.{json,time} and eval-E-dD.json at each checkpoint E.
exp1_run() {  # preset curriculum seed
  local preset=$1 curriculum=$2 seed=$3 trained=0 target d n
  local dir=$run/exp1/$1-$2-s$3
  mkdir -p "$dir"
  local args=(--seed "$seed" --preset "$preset")
  [[ $curriculum == uniform ]] && args+=(--curriculum uniform)
  start_server "$dir/store.sqlite" "$dir/qserver.log" "${args[@]}"
  for target in $CHECKPOINTS; do
    n=$EVAL_N
    [[ $target == "${CHECKPOINTS##* }" ]] && n=$FINAL_EVAL_N
    train_to "$dir" "$target" "$seed"
    for d in $D_LIST; do evaluate "$d" "$n" "$dir/eval-$target-d$d.json"; done
    log "exp 1: $1-$2-s$3: $trained episodes"
  done
  stop_server
}
for preset in "${presets[@]}"; do
  curricula=(lem)
  [[ " $UNIFORM_PRESETS " == *" $preset "* ]] && curricula+=(uniform)
  for curriculum in "${curricula[@]}"; do
    for seed in "${seeds[@]}"; do exp1_run "$preset" "$curriculum" "$seed"; done
  done
done
reference_store=$run/exp1/${presets[0]}-lem-s${seeds[0]}/store.sqlite  # policy trained without noise
ref_args=(--preset "${presets[0]}")                                 # experiments 2-4 use the first preset

# ---- 2. discount factor: accumulated goals against learning episodes ----------------------------
# exp2/gammaG-sSEED/: train.{json,time}, goals.csv (store_curve: x,series,seed,y, no header);
# exp2/goals.csv: all of them under one header, for the plot.
for gamma in $GAMMAS; do
  for seed in "${seeds[@]}"; do
    dir=$run/exp2/gamma$gamma-s$seed
    mkdir -p "$dir"
    start_server "$dir/store.sqlite" "$dir/qserver.log" --gamma "$gamma" --seed "$seed" "${ref_args[@]}"
    timed "$dir/train" run_agent "$dir/train.json" --episodes "$GAMMA_EPISODES" --seed "$((seed * 100000 + 7))"
    stop_server
    "$bin/store_curve" --store "$dir/store.sqlite" --series "gamma $gamma" --seed "$seed" --every 20 >"$dir/goals.csv"
    log "exp 2: gamma $gamma seed $seed"
  done
done
for gamma in $GAMMAS; do
  for seed in "${seeds[@]}"; do cat "$run/exp2/gamma$gamma-s$seed/goals.csv"; done
done | { echo "x,series,seed,y"; cat; } >"$run/exp2/goals.csv"
/usr/bin/python3 "$plots" series --csv "$run/exp2/goals.csv" --out "$figures/exp2_goals_vs_gamma.png" \
  --title "Accumulated goals during LEM learning against the discount factor (paper Fig. 4)" \
  --xlabel "learning episodes" --ylabel "accumulated goals" >/dev/null

# ---- 3. behaviours: paths of greedy episodes, gamma 0.999 against 0.6 ---------------------------
# exp3/gammaG.json, gammaG-trace.csv, gammaG-episodes.csv (draw_paths --list), gammaG-chosen.txt,
# gammaG-paths.csv (the drawn episodes, from which plots.py drew the figure).
mkdir -p "$run/exp3"
for gamma in 0.999 0.6; do
  dir=$run/exp2/gamma$gamma-s${seeds[0]}
  start_server "$dir/store.sqlite" "$dir/qserver-trace.log" --gamma "$gamma" --seed "${seeds[0]}" "${ref_args[@]}"
  evaluate "$BEHAVIOUR_D" "$BEHAVIOUR_N" "$run/exp3/gamma$gamma.json" --trace "$run/exp3/gamma$gamma-trace.csv"
  stop_server
  "$bin/draw_paths" --trace "$run/exp3/gamma$gamma-trace.csv" --list >"$run/exp3/gamma$gamma-episodes.csv"
done
# The same starts for both: episodes both policies score from a start with the ball out of view.
"$bin/results_report" common-goals "$run/exp3/gamma0.999-episodes.csv" "$run/exp3/gamma0.6-episodes.csv" 3 \
  >"$run/exp3/common.txt"
common=$(<"$run/exp3/common.txt")
for gamma in 0.999 0.6; do
  pick=(--pick 3)
  [[ -n $common ]] && pick=(--episodes "$common")
  "$bin/draw_paths" --trace "$run/exp3/gamma$gamma-trace.csv" "${pick[@]}" --out "$figures/exp3_paths_gamma$gamma.png" \
    --csv "$run/exp3/gamma$gamma-paths.csv" \
    --title "Greedy policy after $GAMMA_EPISODES LEM episodes, gamma $gamma, seed ${seeds[0]}: starts at d = $BEHAVIOUR_D (seed $EVAL_SEED)" \
    >"$run/exp3/gamma$gamma-chosen.txt"
done

# ---- 4. noisy vision: misdetection ratio and greedy success in render mode ----------------------
# exp4/noiseP-dD.json (P = 0 also traced), table1.json + table1-trace.csv + table1.md at the level
# nearest 15% misdetection, and TRACK-noiseP-d0.json for the beyond preset's table.
mkdir -p "$run/exp4"
start_server "$reference_store" "$run/exp4/qserver.log" --seed "${seeds[0]}" "${ref_args[@]}"
nearest=()
for p in $NOISE_LEVELS; do
  for d in 0 0.3; do
    n=$NOISE_N
    [[ $d == 0.3 ]] && n=$NOISE_N_D03
    trace=()
    [[ $p == 0 ]] && trace=(--trace "$run/exp4/noise0-d$d-trace.csv")  # where render and geometric disagree
    evaluate "$d" "$n" "$run/exp4/noise$p-d$d.json" --vision render --noise "$p" "${trace[@]}"
  done
  nearest+=("$p=$run/exp4/noise$p-d0.json")
  log "exp 4: noise $p"
done
# The level whose measured ratio at d = 0 is nearest the paper's 15%, traced for the Table-1 log.
"$bin/results_report" nearest misdetection_ratio 0.15 "${nearest[@]}" >"$run/exp4/table1-noise.txt"
table1_noise=$(<"$run/exp4/table1-noise.txt")
evaluate 0 "$TABLE1_STARTS" "$run/exp4/table1.json" --vision render --noise "$table1_noise" \
  --trace "$run/exp4/table1-trace.csv"
stop_server
if [[ -n $exp4_track ]]; then
  start_server "$run/exp1/$exp4_track-lem-s${seeds[0]}/store.sqlite" "$run/exp4/$exp4_track-qserver.log" \
    --seed "${seeds[0]}" --preset "$exp4_track"
  for p in $NOISE_LEVELS; do
    evaluate 0 "$NOISE_N" "$run/exp4/$exp4_track-noise$p-d0.json" --vision render --noise "$p"
    log "exp 4: $exp4_track, noise $p"
  done
  stop_server
fi
# table1.md stays empty (and table1.err says why) when no traced episode scored.
"$bin/table1_log" --trace "$run/exp4/table1-trace.csv" --max-rows 60 >"$run/exp4/table1.md" 2>"$run/exp4/table1.err" ||
  "$bin/table1_log" --trace "$run/exp4/table1-trace.csv" --max-rows 400 >"$run/exp4/table1.md" 2>>"$run/exp4/table1.err" ||
  true

# ---- 5. learning speed: to 80% greedy success at d = 0, default configuration ------------------
# exp5/sSEED/: train-E.{json,time} and eval-E-d0.json every SPEED_CHUNK episodes up to the first
# evaluation at or above 80%, then eval-final-dD.json.
for seed in "${seeds[@]}"; do
  dir=$run/exp5/s$seed
  mkdir -p "$dir"
  start_server "$dir/store.sqlite" "$dir/qserver.log" --seed "$seed"
  trained=0
  while ((trained < SPEED_MAX)); do
    target=$((trained + SPEED_CHUNK))
    timed "$dir/train-$target" run_agent "$dir/train-$target.json" --episodes "$SPEED_CHUNK" \
      --seed "$((seed * 100000 + trained))"
    trained=$target
    evaluate 0 "$EVAL_N" "$dir/eval-$trained-d0.json"
    "$bin/results_report" reached "$dir/eval-$trained-d0.json" success_rate 0.8 && break
  done
  for d in 0.3 0.6 1; do evaluate "$d" "$FINAL_EVAL_N" "$dir/eval-final-d$d.json"; done
  stop_server
  log "exp 5: seed $seed: $trained episodes"
done

# evaluate_all FILE_PREFIX: evaluates at each d ($FINAL_EVAL_N starts) into FILE_PREFIX-dD.json.
evaluate_all() {
  local d
  for d in $D_LIST; do evaluate "$d" "$FINAL_EVAL_N" "$1-d$d.json"; done
}

# ---- 7. the beyond-the-paper tracks with a longer training budget --------------------------------
# exp7/PRESET/: train-E.{json,time} and eval-E-dD.json per checkpoint, qrefine.json and
# eval-searched-dD.json for the last table searched.
for preset in $BUDGET_PRESETS; do
  dir=$run/exp7/$preset
  mkdir -p "$dir"
  start_server "$dir/store.sqlite" "$dir/qserver.log" --seed "${seeds[0]}" --preset "$preset"
  trained=0
  for target in $BUDGET_CHECKPOINTS; do
    AGENT_COUNT=$BUDGET_ROBOTS train_to "$dir" "$target" "${seeds[0]}"
    evaluate_all "$dir/eval-$target"
    log "exp 7: $preset: $trained episodes"
  done
  stop_server
  # The last table, searched (qrefine; section 12) and evaluated through a server resumed
  # from the searched store.
  read -r -a search <<<"$(search_args "$preset" --)"
  "$bin/qrefine" --store "$dir/store.sqlite" --out "$dir/store-searched.sqlite" "${search[@]}" \
    --seed "${seeds[0]}" --json >"$dir/qrefine.json"
  start_server "$dir/store-searched.sqlite" "$dir/qserver-searched.log" --seed "${seeds[0]}" --preset "$preset"
  evaluate_all "$dir/eval-searched"
  stop_server
  log "exp 7: $preset + search"
done

# ---- 8. state layouts under one learning configuration --------------------------------------------
# exp8/LAYOUT (with = and , as _)/: qserver.log (its config line gives the table rows),
# train-E.{json,time}, eval-dD.json.
for layout in $LAYOUTS; do
  dir=$run/exp8/${layout//[=,]/_}
  mkdir -p "$dir"
  start_server "$dir/store.sqlite" "$dir/qserver.log" --seed "${seeds[0]}" --preset beyond --states "$layout"
  trained=0
  train_to "$dir" "$LAYOUT_EPISODES" "${seeds[0]}"
  evaluate_all "$dir/eval"
  stop_server
  log "exp 8: $layout"
done

# ---- 9. the evaluation rules, paired: the same final tables of experiment 7 with each rule off ----------
# exp7/PRESET/eval-RULES-dD.json, RULES naming the rules left on; both on is experiment 7's last.
# The rules are settings the store keeps, so each is overridden on resuming it (qserver --override).
EVAL_RULES=("chatter:--loop-decay 1 --override loop-decay" "loop:--chatter-rule false --override chatter-rule"
  "none:--chatter-rule false --loop-decay 1 --override chatter-rule --override loop-decay")
for preset in $BUDGET_PRESETS; do
  dir=$run/exp7/$preset
  for variant in "${EVAL_RULES[@]}"; do
    name=${variant%%:*}
    read -r -a rule_args <<<"${variant#*:}"
    cp "$dir/store.sqlite" "$dir/store-$name.sqlite"
    start_server "$dir/store-$name.sqlite" "$dir/qserver-$name.log" --seed "${seeds[0]}" --preset "$preset" "${rule_args[@]}"
    evaluate_all "$dir/eval-$name"
    stop_server
    log "exp 9: $preset with rules '$name'"
  done
done

# needed OUT: whether the in-process run writing OUT is to run: always, unless VBRL_REPRO_REUSE
# copied OUT in already.
needed() { [[ -z $REUSED || ! -s $1 ]]; }
if [[ -n ${VBRL_REPRO_REUSE:-} ]]; then  # sections 10 to 14 from an earlier run, but for what it lacks
  reuse=$(realpath "$VBRL_REPRO_REUSE")
  REUSED="$reuse (commit $(sed -n 's/^commit=//p' "$reuse/manifest.txt"))"
  sed -i "s|^REUSED=.*|REUSED=$REUSED|" "$run/manifest.txt"
  for section in exp10 exp11 exp12 exp13 exp14; do cp -r "$reuse/$section" "$run/"; done
  log "exp 10: sections 10 to 14 copied from $REUSED; what it lacks runs here"
fi
# ---- 10. seeds: the presets' learning in one process, with and without the loop rule -----------
# exp10/PRESET-sSEED.json: learn_in_process, each table evaluated at every decay of EXP10_DECAYS.
exp10_run() {  # preset:states seed
  local name=${1%%:*} states=${1#*:}
  needed "$run/exp10/$name-s$2.json" || return 0
  "$bin/learn_in_process" --preset "$name" --states "$states" --seed "$2" --episodes "$(episodes10 "$name")" \
    --eval-starts "$STARTS10" --eval-seed "$EVAL_SEED" --eval-loop-decays "${EXP10_DECAYS// /,}" >"$run/exp10/$name-s$2.json"
}
mkdir -p "$run/exp10"
jobs=()
for preset in $EXP10_PRESETS; do for seed in $SEEDS10; do jobs+=("$preset $seed"); done; done
run_pairs exp10_run "${jobs[@]}"
log "exp 10: ${#jobs[@]} in-process runs"

# ---- 11. what a table can hold: the true-geometry expert copied into tables -------------------
# exp11/KIND-ARG.json, one view per run: camera-LAYOUT, geometry-SECTORS or tracker-SECTORS.
exp11_run() {  # kind:arg
  local kind=${1%%:*} arg=${1#*:} option=--states
  [[ $kind == camera ]] || option=--$kind-sectors
  needed "$run/exp11/$kind-$arg.json" || return 0
  "$bin/expert_copy" "$option" "$arg" --episodes "$EXPERT_EPISODES" --eval-starts "$STARTS10" --eval-seed "$EVAL_SEED" \
    >"$run/exp11/$kind-$arg.json"
}
mkdir -p "$run/exp11"
views=()
for layout in $EXPERT_LAYOUTS; do views+=("camera:$layout"); done
for sectors in $EXPERT_SECTORS; do views+=("geometry:$sectors"); done
for sectors in $EXPERT_TRACKER_SECTORS; do views+=("tracker:$sectors"); done
run_pairs exp11_run "${views[@]}"
log "exp 11: the expert copied into ${#views[@]} tables"

# ---- 12. the policy search on each preset's learned table, over seeds -------------------------
# exp12/PRESET-sSEED.json. One run at a time: each learns and searches on both cores
# (--learn-threads 2 --search-threads 2: the same bits as one thread), so its wall time is the one a user sees.
mkdir -p "$run/exp12"
for preset in $EXP10_PRESETS; do
  name=${preset%%:*} states=${preset#*:}
  read -r -a search <<<"$(search_args "$name" --search-)"
  for seed in $SEEDS10; do
    needed "$run/exp12/$name-s$seed.json" || continue
    "$bin/learn_in_process" --preset "$name" --states "$states" --seed "$seed" --episodes "$(episodes10 "$name")" --learn-threads 2 \
      --eval-starts "$STARTS10" --eval-seed "$EVAL_SEED" "${search[@]}" --search-threads 2 >"$run/exp12/$name-s$seed.json"
    log "exp 12: $name seed $seed"
  done
done

# ---- 13. what a table of camera states can hold: a hand-written table, searched --------------
# exp13/orbit-sSEED.json (orbit_table) and exp13/learned-sSEED.json (learn_in_process, beyond's
# Watkins Q(lambda) on the same layout), both searched with the rich preset's search.
mkdir -p "$run/exp13"
read -r -a search <<<"$(search_args rich --search-)"
for seed in $SEEDS13; do
  needed "$run/exp13/orbit-s$seed.json" || continue
  "$bin/orbit_table" --states "$ORBIT_LAYOUT" --seed "$seed" --eval-starts "$STARTS10" --eval-seed "$EVAL_SEED" \
    "${search[@]}" --search-threads 2 >"$run/exp13/orbit-s$seed.json"
  "$bin/learn_in_process" --preset beyond --states "$ORBIT_LAYOUT" --seed "$seed" --episodes "$EPISODES10" \
    --eval-starts "$STARTS10" --eval-seed "$EVAL_SEED" "${search[@]}" --search-threads 2 >"$run/exp13/learned-s$seed.json"
  log "exp 13: seed $seed"
done

# ---- 14. several robots: shooters against scripted keepers, a learning goalkeeper -------------
# exp14/blind-sSEED.json and aware-sSEED.json (learn_in_process --eval-keepers: the keeper-blind
# rich-far shooter and the keeper-aware one, learned with LEM's keeper axis), goalie-sSEED.json
# (learn_keeper: the goalkeeper against the frozen rich-far shooter of that seed), over SEEDS14;
# over SEEDS14X: colearn-sSEED.json with its curves colearn-sSEED-SCHEME.csv (co_learn: shooter
# and keeper learning against each other, each scheme of COLEARN_SCHEMES) and team-sSEED.json
# (team_play: goals per minute of one and of two shooters sharing one table against TEAM_KEEPER).
exp14_run() {  # kind seed
  local levels=${KEEPER_LEVELS// /,}
  needed "$run/exp14/$1-s$2.json" || return 0
  local eval=(--eval-starts "$STARTS14" --eval-seed "$EVAL_SEED")
  case $1 in
    blind) "$bin/learn_in_process" --preset rich-far --states "$BLIND_STATES" --seed "$2" --episodes "$BLIND_EPISODES" \
      "${eval[@]}" --eval-keepers "$levels" ;;
    aware) "$bin/learn_in_process" --preset rich-far --states "$AWARE_STATES" --keeper-curriculum "$levels" --seed "$2" \
      --episodes "$AWARE_EPISODES" "${eval[@]}" --eval-keepers "$levels" ;;
    goalie) "$bin/learn_keeper" --shooter-episodes "$BLIND_EPISODES" --shooter-seed "$2" --episodes "$GOALIE_EPISODES" \
      --seed "$2" "${eval[@]}" ;;
    colearn) read -r every starts <<<"$COLEARN_CURVE"
      "$bin/co_learn" --shooter-seed "$2" --seed "$2" --shooter-episodes "$AWARE_EPISODES" --episodes "$COLEARN_EPISODES" \
        --schemes "${COLEARN_SCHEMES// /,}" --eval-starts "$COLEARN_STARTS" --eval-seed "$EVAL_SEED" \
        --curve-prefix "$run/exp14/colearn-s$2-" --curve-every "$every" --curve-starts "$starts" ;;
    team) "$bin/team_play" --seed "$2" --shooter-episodes "$BLIND_EPISODES" --team-episodes "$TEAM_EPISODES" \
      --keeper "$TEAM_KEEPER" --eval-keepers none,still "${eval[@]}" ;;
  esac >"$run/exp14/$1-s$2.json"
}
mkdir -p "$run/exp14"
jobs=()
# Two at a time, longest kind first (aware about 6 min a seed, goalie 4.5, blind 1): pairs of one kind end together;
# then co-learning (a keeper-aware solo shooter, then the schemes) and the two-shooter runs.
for kind in aware goalie blind; do for seed in $SEEDS14; do jobs+=("$kind $seed"); done; done
for kind in colearn team; do for seed in $SEEDS14X; do jobs+=("$kind $seed"); done; done
run_pairs exp14_run "${jobs[@]}"
log "exp 14: ${#jobs[@]} keeper runs"
if [[ -n $REUSED ]]; then  # the manifest names the outputs made here beside the copied ones
  REUSE_RAN=$(cd "$run" && for f in exp1[0-4]/*.json; do [[ -e $reuse/$f ]] || printf '%s ' "$f"; done)
  sed -i "s|^REUSE_RAN=.*|REUSE_RAN=${REUSE_RAN% }|" "$run/manifest.txt"
fi
fi  # sections 1 to 14

# ---- figures of section 1, then RESULTS.md ----------------------------------------------------
for axis in episodes train_s; do
  "$bin/results_report" exp1-curve "$run" "$axis" >"$run/exp1/curve-$axis.csv"
done
/usr/bin/python3 "$plots" series --csv "$run/exp1/curve-episodes.csv" --out "$figures/exp1_success_vs_episodes.png" \
  --title "Greedy success against learning episodes (the evaluation of docs/EVALUATION.md; $EVAL_N seeded starts per point, $FINAL_EVAL_N at the last)" \
  --xlabel "learning episodes" --ylabel "greedy success" --panel-prefix "d = " --ymin 0 --ymax 1 \
  --hline 0.5,0.8 --width 1400 --height 900 >/dev/null
/usr/bin/python3 "$plots" series --csv "$run/exp1/curve-train_s.csv" --out "$figures/exp1_success_vs_walltime.png" \
  --title "Greedy success against training wall time (evaluation time excluded)" \
  --xlabel "training wall time, s" --ylabel "greedy success" --panel-prefix "d = " --ymin 0 --ymax 1 \
  --hline 0.5,0.8 --width 1400 --height 900 >/dev/null

# Section 14's co-learning curve, where the run has one (the manifest's SEEDS14X: a run rendered
# again may predate it).
if [[ -n $(sed -n 's/^SEEDS14X=//p' "$run/manifest.txt") ]]; then
  "$bin/results_report" exp14-colearn-curve "$run" >"$run/exp14/colearning.csv"
  /usr/bin/python3 "$plots" series --csv "$run/exp14/colearning.csv" --out "$figures/exp14_colearning.png" \
    --title "Shooter and goalkeeper learning against each other (co_learn), per scheme" \
    --xlabel "co-learning episodes" --ylabel "share" --ymin 0 --ymax 1 --width 1400 --height 600 >/dev/null
fi
if [[ $(realpath -m "$out_dir/figures") != $(realpath -m "$figures") ]]; then  # else they are already there
  mkdir -p "$out_dir/figures"
  rm -f "$out_dir"/figures/exp*.png  # its own figures only: docs/figures/dashboard.png is the browser test's
  cp "$figures"/*.png "$out_dir/figures/"
fi
"$bin/results_report" render "$run" "$out_dir/RESULTS.md"
log "done: $out_dir/RESULTS.md, $out_dir/figures/ (raw data: $run/)"
echo "reproduce: $mode run: RESULTS.md and figures/ in $out_dir/, raw data in $run/"
