#!/usr/bin/env bash
# deploy/train_keeper.sh: the main job's keeper setting (VBRL_KEEPER=1 deploy/train.sh, which
# sets up and then runs this): one qserver learns a shooter (preset rich-far in the
# keeper-aware layout bearing=6,walls=1,keeper=1) and a goalkeeper (role keeper, layout
# goalie) from empty tables, then prints issue 29's table. Everything lands in
# runs/train-keeper-<time>/.
#
# The learning, in the order LEM's two axes give it (docs/DESIGN.md, "Co-learning"):
#   1. the shooter alone on the empty field, from the start curriculum (VBRL_EPISODES, 45000);
#   2. the shooter against scripted keepers of growing speed, still then v = 0.25
#      (VBRL_SCRIPTED_EPISODES each, 10000; sim_agent --keeper);
#   3. shooter and keeper learning against each other, both every episode (the simultaneous
#      scheme), VBRL_KEEPER_EPISODES (20000) on VBRL_FIELDS fields (8) of sim_agent --field keeper.
# Then both greedy from 500 seeded starts per cell (VBRL_EVAL_EPISODES; seed 2026) at d = 0,
# 0.3 and 1: the shooter against no keeper, the scripted keepers (still, v = 0.25, 0.5, 1) and
# the learned keeper, and the learned keeper's saves. Knobs as train.sh's: VBRL_DOMAIN,
# VBRL_SEED, VBRL_ROBOTS (32).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS=0
domain=${VBRL_DOMAIN:-42}
seed=${VBRL_SEED:-1}
robots=${VBRL_ROBOTS:-32}
fields=${VBRL_FIELDS:-8}
solo_episodes=${VBRL_EPISODES:-45000}
scripted_episodes=${VBRL_SCRIPTED_EPISODES:-10000}
keeper_episodes=${VBRL_KEEPER_EPISODES:-20000}
eval_episodes=${VBRL_EVAL_EPISODES:-500}
for n in "$robots" "$fields" "$solo_episodes" "$scripted_episodes" "$keeper_episodes" "$eval_episodes"; do
  [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "train_keeper.sh: robots, fields and episode counts must be positive integers (got '$n')" >&2; exit 2; }
done
states="bearing=6,walls=1,keeper=1"
run=runs/train-keeper-$(date +%Y%m%d-%H%M%S)
mkdir -p "$run"
unset CYCLONEDDS_URI  # the binaries then use deploy/cyclonedds-loopback.xml: nothing leaves the host

echo "vbrl: training a shooter ($states) and a keeper (goalie) on one server: $solo_episodes episodes alone," \
  "$scripted_episodes against each scripted keeper (still, 0.25), $keeper_episodes learning against each other; seed $seed, DDS domain $domain"
build/bin/qserver --store "$run/vbrl.sqlite" --domain "$domain" --seed "$seed" --preset rich-far --states "$states" \
  --role keeper:goalie --progress 5 >"$run/qserver.log" 2>&1 &
server_pid=$!
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT
agent=(build/bin/sim_agent --domain "$domain" --json)
"${agent[@]}" --count "$robots" --episodes "$solo_episodes" --seed "$((seed * 100 + 1))" >"$run/train-alone.json"
echo "vbrl: the shooter alone: done (${SECONDS} s)"
for level in still 0.25; do
  "${agent[@]}" --count "$robots" --episodes "$scripted_episodes" --seed "$((seed * 100 + 2))" --keeper "$level" >"$run/train-keeper-$level.json"
  echo "vbrl: the shooter against the scripted keeper $level: done (${SECONDS} s)"
done
"${agent[@]}" --field keeper --count "$fields" --episodes "$keeper_episodes" --seed "$((seed * 100 + 3))" >"$run/train-together.json"
echo "vbrl: shooter and keeper learning against each other: done (${SECONDS} s)"
train_s=$SECONDS

rate() { sed -E "s/.*\"$1\":([-0-9.e+]+).*/\1/" <<<"$2"; }
percent() { awk -v r="$1" 'BEGIN{printf "%5.1f", 100*r}'; }
declare -A shooter saves
for d in 0 0.3 1; do
  for level in none still 0.25 0.5 1; do
    keeper_flag=()
    [[ $level != none ]] && keeper_flag=(--keeper "$level")
    line=$("${agent[@]}" --eval --difficulty "$d" --episodes "$eval_episodes" --count 8 --seed 2026 "${keeper_flag[@]}" | tail -n 1)
    echo "$line" >"$run/eval-$level-d$d.json"
    shooter[$level,$d]=$(percent "$(rate success_rate "$line")")
    saves[$level,$d]=$(awk -v s="${shooter[$level,$d]}" 'BEGIN{printf "%5.1f", 100-s}')
  done
  line=$("${agent[@]}" --field keeper --eval --difficulty "$d" --episodes "$eval_episodes" --count 8 --seed 2026 | tail -n 1)
  echo "$line" >"$run/eval-learned-d$d.json"
  shooter[learned,$d]=$(percent "$(rate success_rate "$line")")
  saves[learned,$d]=$(percent "$(rate keeper_save_rate "$line")")
done
kill -INT "$server_pid"
wait "$server_pid" || true
trap - EXIT

echo
echo "vbrl results ($run): greedy, $eval_episodes seeded starts per cell (seed 2026), d = 0 / 0.3 / 1"
printf '  %-34s %s\n' "" "shooter's goals %                 keeper's saves %"
for level in none still 0.25 0.5 1 learned; do
  name="keeper v = $level"
  [[ $level == still ]] && name="keeper still"
  [[ $level == none ]] && name="no keeper"
  [[ $level == learned ]] && name="learned keeper"
  printf '  %-34s %s / %s / %s' "shooter against $name" "${shooter[$level,0]}" "${shooter[$level,0.3]}" "${shooter[$level,1]}"
  [[ $level == none ]] && { echo; continue; }
  printf '     %s / %s / %s\n' "${saves[$level,0]}" "${saves[$level,0.3]}" "${saves[$level,1]}"
done
echo "  store (both roles' tables, curricula, episode logs): $run/vbrl.sqlite"
echo "  wall time: training ${train_s} s, whole job ${SECONDS} s"
