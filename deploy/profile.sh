#!/usr/bin/env bash
# deploy/profile.sh: where vbrl's time goes, measured with Linux perf (sampling). Three
# profiles, each printed as its CPU seconds and the largest shares by library (DSO) and by
# function, and kept in build/profile/ (perf.data files and the full reports):
#   train     the main job's shape through DDS: qserver and two sim_agent processes of 4
#             robots, 3000 learning episodes each (the real processes, loopback only); for
#             qserver also the share inside send, receive, futex and the Learner, callees
#             included (its recording keeps call graphs)
#   inprocess the same learning with no DDS: learn_in_process, 15000 episodes, 8 robots
#   detect    the vision kernel: bench_vision detect at 320x240 (its benchmark loop)
#   batch     256 robots in 4 scale_client --batch processes of 64 against one qserver for 10 s
#             (bench.sh's batch point, issue 31): qserver with call graphs (the share inside
#             send, receive, futex, the Learner and the batch handler, callees included) and
#             one client; each recording's robot-steps and CPU per robot-step
# `deploy/profile.sh [train] [inprocess] [detect] [batch]` records only the named profiles
# (default: all four).
# Installs linux-perf (Debian) through deploy/setup.sh if perf is missing. Every DDS process
# runs on domain VBRL_PROFILE_DOMAIN (default 140) with the loopback-only configuration.
# Takes about 3 minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
domain=${VBRL_PROFILE_DOMAIN:-140}
VBRL_SETUP_EXTRA=linux-perf deploy/setup.sh qserver sim_agent learn_in_process bench_vision scale_client
unset CYCLONEDDS_URI  # the binaries then use deploy/cyclonedds-loopback.xml: nothing leaves the host
out=$root/build/profile
all_profiles=(train inprocess detect batch)
profiles=("$@")
((${#profiles[@]})) || profiles=("${all_profiles[@]}")
for p in "${profiles[@]}"; do
  [[ " ${all_profiles[*]} " == *" $p "* ]] || { echo "profile: unknown profile '$p' (known: ${all_profiles[*]})" >&2; exit 2; }
done
want() { [[ " ${profiles[*]} " == *" $1 "* ]]; }
rm -rf "$out" && mkdir -p "$out"
bin=$root/build/bin
rate=499  # samples per second per thread

# perf's CPU seconds in a recording: the sum of cpu-clock sample periods (ns).
cpu_s() { perf script -i "$1" -F period 2>/dev/null | awk '{s += $1} END {printf "%.2f", s / 1e9}'; }
# The N largest rows of a perf report file, without perf's padding (awk reads to the end, so
# no stage of the pipe dies of SIGPIPE under pipefail).
top() { grep '%' "$1" | sed -E 's/ {3,}-? *-? *$//; s/ +$//' | awk -v n="$2" 'NR <= n {print "    " $0}'; }
show() {  # show NAME DATAFILE: CPU seconds, shares by library and by function
  local name=$1 data=$2
  perf report -i "$data" --no-children --sort dso --stdio -g none >"$out/$name.by-library.txt" 2>/dev/null
  perf report -i "$data" --no-children --sort symbol --stdio -g none >"$out/$name.by-function.txt" 2>/dev/null
  echo "  $name: $(cpu_s "$data") CPU s sampled"
  echo "    by library:"
  top "$out/$name.by-library.txt" 6
  echo "    by function:"
  top "$out/$name.by-function.txt" 10
}

# inclusive DATA FUNCTION...: the share of DATA's samples inside each function, callees included.
inclusive() {
  local data=$1 f
  shift
  perf report -i "$data" --children --sort symbol --stdio -g none >"$data.inclusive.txt" 2>/dev/null
  echo "    including callees:"
  for f in "$@"; do
    awk -v f="$f" '$0 ~ "] " f "( |$|\\()" {printf "    %8s  %s\n", $1, f; exit}' "$data.inclusive.txt"
  done
}

if want train; then
echo "profile: train (qserver + 2 sim_agent x 4 robots x 3000 episodes over DDS, domain $domain)"
perf record -q -F "$rate" -g -o "$out/qserver.data" "$bin/qserver" --store "$out/profile.sqlite" --domain "$domain" \
  --seed 1 >"$out/qserver.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
sleep 1
start=$SECONDS
agents=()
for i in 1 2; do
  perf record -q -F "$rate" -o "$out/sim_agent$i.data" "$bin/sim_agent" --domain "$domain" --count 4 \
    --episodes 3000 --seed "$((100 + i))" --json >"$out/sim_agent$i.json" 2>"$out/sim_agent$i.log" &
  agents+=($!)
done
for pid in "${agents[@]}"; do wait "$pid"; done
echo "  wall time of training: $((SECONDS - start)) s"
kill -INT "$server"
wait "$server" || true
trap - EXIT
show qserver "$out/qserver.data"
# qserver's samples inside each of these, callees included (its recording has call graphs).
inclusive "$out/qserver.data" __libc_sendmsg __libc_recvmsg __x64_sys_futex 'vbrl::Learner::on_state'
show sim_agent1 "$out/sim_agent1.data"
fi

if want inprocess; then
echo "profile: inprocess (learn_in_process, 15000 episodes, no DDS)"
perf record -q -F "$rate" -o "$out/inprocess.data" "$bin/learn_in_process" --seed 1 >"$out/inprocess.json" 2>/dev/null
show inprocess "$out/inprocess.data"
fi

if want detect; then
echo "profile: detect (bench_vision detect/320/240)"
perf record -q -F 2999 -o "$out/detect.data" "$bin/bench_vision" --benchmark_filter='^detect/320/240$' \
  --benchmark_min_time=2 >"$out/detect.txt" 2>&1
show detect "$out/detect.data"
fi

if want batch; then
batch_domain=$((domain + 1))
echo "profile: batch (qserver + 4 scale_client --batch x 64 robots for 10 s, domain $batch_domain)"
perf record -q -F "$rate" -g -o "$out/batch-qserver.data" "$bin/qserver" --store "$out/batch.sqlite" --domain "$batch_domain" \
  >"$out/batch-qserver.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
sleep 1
start_at=$(($(date +%s%3N) + 3000))
clients=()
for p in 1 2 3 4; do
  recorder=()
  ((p == 1)) && recorder=(perf record -q -F "$rate" -o "$out/batch-client.data")
  "${recorder[@]}" "$bin/scale_client" --domain "$batch_domain" --agents 64 --seconds 10 --start-at "$start_at" \
    --id-prefix "profile-$p" --batch >"$out/batch-client$p.txt" 2>&1 &
  clients+=($!)
done
for pid in "${clients[@]}"; do wait "$pid"; done
kill -INT "$server"
wait "$server" || true
trap - EXIT
# The clients' robot-steps in their measured window (their key=value lines: exchanges, window_s,
# window_cpu_s), as bench.sh reads them.
jq -R -c '[splits(" +") | select(contains("=")) | capture("^(?<key>[^=]+)=(?<value>.*)$")
          | .value as $text | .value = (($text | tonumber?) // $text)] | select(length > 0) | from_entries' \
  "$out"/batch-client?.txt | jq -s -r 'map(select(has("agents"))) | "  robot-steps/s: \((map(.exchanges) | add) / .[0].window_s | floor) (4 clients, their window); clients CPU per robot-step: \((map(.window_cpu_s) | add) * 1e6 / (map(.exchanges) | add) | . * 100 | round / 100) us"' 
show batch-qserver "$out/batch-qserver.data"
inclusive "$out/batch-qserver.data" __libc_sendmsg __libc_recvmsg __x64_sys_futex 'vbrl::Learner::on_state' 'vbrl::AnswerPath::answer_batch_locked'
show batch-client "$out/batch-client.data"
fi
echo "profile: reports and perf.data files in build/profile/"
