#!/usr/bin/env bash
# research/failure_traces/run.sh [OUT_DIR] [--no-runs]: what each d = 1 failure class lacks,
# from traces (docs/DESIGN.md, "What limits success from d = 1", item 5). For seeds 1-3 it
# learns rich-far in one process (learn_in_process: 45000 episodes, train.sh's search), with
# and without the policy search, each time tracing the final d = 1 evaluation (300 starts,
# seed 2026), then reads the traces:
#   analyse.py     per-episode features of a trace (outcome, views, pushes, wall keys, the
#                  tail's stalls), cross-checked against the run's outcomes_d1 and aligned_d1
#   summarise.py   the figures per failure class (robot out, ball out, time limit), per seed
#   posts.py       whether the goal was ever seen whole (the posts, and so the wall key, need it)
#   stops.py       the stop-stop answer's share per outcome
#   wallcheck.py   the wall key and the ball memory against the true pose and bearing
#   tailwall.py, behindpoint.py   where the robot and the ball were in the stalled episodes
#   dump.py TRACE EPISODE         one episode's actions, for reading
# The true geometry in the traces is read here only, after the fact; none of it reaches the
# learner or the search. About 6 minutes on 2 cores; --no-runs redoes only the figures.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-$root/build/failure_traces}
mkdir -p "$out"
learn() {  # SEED NAME [search options...]
  local seed=$1 name=$2
  shift 2
  "$root/build/bin/learn_in_process" --preset rich-far --seed "$seed" --episodes 45000 --learn-threads 2 \
    --eval-starts 300 --eval-seed 2026 --trace "$out/trace-$name-s$seed.csv" "$@" >"$out/run-$name-s$seed.json"
}
if [[ ${2:-} != --no-runs ]]; then
  [[ -x $root/build/bin/learn_in_process ]] || "$root/deploy/setup.sh" learn_in_process
  for s in 1 2 3; do
    learn "$s" searched --search-tries 1500 --search-starts 1200 --search-max-primitives 110000000 --search-threads 2
    learn "$s" learned
  done
fi
for kind in searched learned; do
  feats=() pairs=()
  for s in 1 2 3; do
    python3 "$here/analyse.py" "$out/trace-$kind-s$s.csv" "$out/run-$kind-s$s.json" >"$out/feat-$kind-s$s.json"
    feats+=("$out/feat-$kind-s$s.json")
    pairs+=("$out/feat-$kind-s$s.json" "$out/trace-$kind-s$s.csv")
  done
  python3 "$here/summarise.py" "${feats[@]}" >"$out/summary-$kind.txt"
  python3 "$here/posts.py" "${pairs[@]}" >"$out/posts-$kind.txt"
  python3 "$here/stops.py" "${pairs[@]}" >"$out/stops-$kind.txt"
  python3 "$here/tailwall.py" "${pairs[@]}" >"$out/tailwall-$kind.txt"
  python3 "$here/behindpoint.py" "${feats[@]}" >"$out/behindpoint-$kind.txt"
done
python3 "$here/wallcheck.py" "$out"/trace-searched-s[123].csv >"$out/wallcheck-searched.txt"
echo "failure_traces: figures in $out (summary-*.txt, posts-*.txt, stops-*.txt, tailwall-*.txt, behindpoint-*.txt, wallcheck-searched.txt)"
