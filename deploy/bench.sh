#!/usr/bin/env bash
# deploy/bench.sh: vbrl's benchmarks in one command. Builds what it needs, then measures and
# prints one named figure per row, and writes the rows to build/bench.json as
# [{"name": ..., "value": ..., "unit": ..., "note": ...}, ...]:
#   vision.*    render / detect microseconds per frame at three image sizes, against a
#               straightforward OpenCV pipeline; geometric_features() per call (bench_vision)
#   sim.*       simulated action primitives per second, geometric and render, and the geometric
#               primitive's physics and camera apart (bench_sim)
#   loop.*      one eval agent's state -> action round trip against a real qserver
#               (loop_latency), and Cyclone's own `ddsperf ping`/`pong` on the same config
#   scale.*     exchanges per second and the server's memory with 1 .. 256 pipelined agents
#               in several client processes (scale_client)
#   batch.*     robot-steps per second through qserver with 64 and 256 agents in 4 client
#               processes, single reports (vbrl/state) beside batches (vbrl/state_batch, one per
#               pass, and pipelined halves) in the same run, CPU per step on the server and the
#               clients apart, and batch samples per second against ddsperf pub/sub of the same
#               sample size (scale_client --batch; domains VBRL_BENCH_DOMAIN + 14 .. +19, +24)
#   learning.*  training episodes and wall time until greedy success at d = 0 reaches 80%,
#               then success at d = 0.3, 0.6 and 1 (qserver + sim_agent)
#   security.*  the loop round trip (loop_latency), exchanges per second (scale_client) and
#               qserver CPU per exchange against an unsecured and a DDS Security qserver in
#               the same run, the loop alternating between them (VBRL_BENCH_SECURITY_ROUNDS
#               rounds, default 7), 256 batched robots in 4 processes against each, and their
#               ratios (identities from deploy/security.sh); ddsperf
#               ping/pong with and without the same governance, Cyclone's own price of it
# Every process it starts runs on its own DDS domain (VBRL_BENCH_DOMAIN .. +9, and +20 .. +23
# for security; default 150 .. 159, 170 .. 173) with the loopback-only configuration, and is
# stopped on exit. Takes ~5 minutes.
# Knobs (environment): VBRL_BENCH_DOMAIN, VBRL_BENCH_SCALE_S (seconds per scale point,
# default 5), VBRL_BENCH_LEARN_MAX_S (training time limit, default 180).
#   kill.*      qserver SIGKILLed 1000 times while robots learn: kills survived, learning lost per
#               kill (updates and seconds, median and max), and one checkpoint's cost (kill_bench,
#               domain VBRL_BENCH_DOMAIN + 10; ~6 more minutes). VBRL_BENCH_KILLS (default 1000),
#               VBRL_BENCH_KILL_PERIOD (qserver --checkpoint-period there, default 0.1: the servers
#               live 0.2-0.4 s, so the default 1 s would keep nothing).
#   flood.*     one eval agent's round trip, quiet and while one other participant floods the
#               server with state reports (flood_client: restarts, or one-step episodes), and
#               their ratios, quiet and flooded windows alternating (VBRL_BENCH_FLOOD_ROUNDS,
#               default 3); the flooder pinned to its own core (domain VBRL_BENCH_DOMAIN + 12);
#               then, against a server a 16-robot sim_agent learns with, floods of REQ_TABLE,
#               REQ_STATUS, view requests and agent ids (flood_client --kind): the learning rate
#               kept under each, and qserver's resident memory before, at the end and 10 s after,
#               also against a control run with no flood (attack "none": the memory the server
#               takes by itself meanwhile) (domain VBRL_BENCH_DOMAIN + 13)
# Sections: `deploy/bench.sh [vision] [sim] [loop] [scale] [batch] [learning] [security] [kill] [flood]`
# runs only the named sections (default: all nine); build/bench.json then holds only their rows.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
SECONDS=0
domain0=${VBRL_BENCH_DOMAIN:-150}
scale_s=${VBRL_BENCH_SCALE_S:-5}
learn_max_s=${VBRL_BENCH_LEARN_MAX_S:-180}
kills=${VBRL_BENCH_KILLS:-1000}
kill_period=${VBRL_BENCH_KILL_PERIOD:-0.1}
all_sections=(vision sim loop scale batch learning security kill flood)
sections=("$@")
((${#sections[@]})) || sections=("${all_sections[@]}")
for s in "${sections[@]}"; do
  [[ " ${all_sections[*]} " == *" $s "* ]] || { echo "bench: unknown section '$s' (sections: ${all_sections[*]})" >&2; exit 2; }
done
want() { [[ " ${sections[*]} " == *" $1 "* ]]; }
# vbrl binaries fall back to deploy/cyclonedds-loopback.xml when this is unset; ddsperf is
# given that file explicitly. Nothing leaves the host.
unset CYCLONEDDS_URI
loopback_uri="file://$root/deploy/cyclonedds-loopback.xml"

# ---- build -------------------------------------------------------------------------------
targets=(qserver qctl sim_agent bench_vision bench_sim loop_latency scale_client kill_bench flood_client)
if [[ ! -x build/bin/qserver ]]; then
  deploy/setup.sh
else
  # Configure again: picks up bench/ if the build tree predates it.
  cmake -S . -B build >/dev/null || { echo "bench: cmake configure failed" >&2; exit 1; }
  if ! cmake --build build -j"$(nproc)" --target "${targets[@]}" >build/bench-build.log 2>&1; then
    tail -n 40 build/bench-build.log >&2
    echo "bench: build failed (full log: build/bench-build.log)" >&2
    exit 1
  fi
fi
for t in "${targets[@]}"; do
  [[ -x build/bin/$t ]] || { echo "bench: build/bin/$t missing (is libbenchmark-dev installed?)" >&2; exit 1; }
done
bin=$root/build/bin

# ---- bookkeeping: temp dir, started processes, rows ----------------------------------------
work=$(mktemp -d -t vbrl-bench.XXXXXX)
cleanup() {  # stops this script's own background jobs that still run (qserver checkpoints on SIGINT)
  local live
  live=$(jobs -p)
  for pid in $live; do kill -INT "$pid" 2>/dev/null || true; done
  for pid in $live; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# The rows: name<TAB>value<TAB>unit<TAB>note a line (bench/bench_rows.h), the C++ programs' and
# the script's alike, in the order of the printed table; build/bench.json is made of them by jq.
# Numbers computed here are printed as the programs print theirs (%.6g).
rows=$work/rows.tsv
: >"$rows"
row() {  # name value unit note
  printf '%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$4" >>"$rows"
}
now_s() { date +%s.%N; }
calc() {  # calc EXPRESSION: jq arithmetic on numbers
  local value
  value=$(jq -n "($1)") || return 1
  printf '%.6g' "$value"
}
holds() { jq -en "($1)" >/dev/null; }  # holds COMPARISON: true when it does
# row_values NAME FILE...: the value of every row NAME in rows files, one a line.
row_values() { jq -R -r --arg name "$1" 'split("\t") | select(.[0] == $name) | .[1]' "${@:2}"; }
figure() { row_values "$1" "$rows"; }
# median: of the numbers on stdin (one a line), %.6g; nothing and an error when there are none.
median() {
  local m
  m=$(jq -s 'sort | if length == 0 then error("median of no values")
                   elif length % 2 == 1 then .[(length - 1) / 2] else (.[length / 2 - 1] + .[length / 2]) / 2 end') || return 1
  printf '%.6g' "$m"
}
json_field() { jq -r --arg field "$1" '.[$field]' <<<"$2"; }  # field json-line: one field of a --json line
# fields_json FILE...: the lines "key=value key=value ..." that scale_client and flood_client
# print, as one JSON object a line (values that are numbers as numbers).
fields_json() {
  jq -R -c '[splits(" +") | select(contains("=")) | capture("^(?<key>[^=]+)=(?<value>.*)$")
             | .value as $text | .value = (($text | tonumber?) // $text)]
            | select(length > 0) | from_entries' "$@"
}

# start_server DOMAIN NAME: a qserver on a fresh store; sets server_pid once it listens.
# With VBRL_SECURITY set (the security section) it runs secured.
start_server() {
  local domain=$1 name=$2
  "$bin/qserver" --domain "$domain" --store "$work/$name.sqlite" --progress 5 >"$work/$name.log" 2>&1 &
  server_pid=$!
  for _ in $(seq 100); do
    grep -q "listening on DDS domain" "$work/$name.log" && return 0
    kill -0 "$server_pid" 2>/dev/null || break
    sleep 0.1
  done
  cat "$work/$name.log" >&2
  echo "bench: qserver on domain $domain did not start" >&2
  exit 1
}
stop_server() {
  kill -INT "$server_pid" 2>/dev/null || true
  wait "$server_pid" 2>/dev/null || true
}
status_kb() {  # field pid: VmRSS / VmHWM of a live process, kB
  awk -v f="$1:" '$1 == f { print $2 }' "/proc/$2/status"
}
cpu_ticks() { awk '{ print $14 + $15 }' "/proc/$1/stat"; }  # user + system CPU of a live process, clock ticks

# ddsperf_rtt URI DOMAIN NAME: Cyclone's own `ddsperf ping`/`pong` for 10 s on the DDS config
# URI; prints "p50 p99 mean count" of the round trip, us (output in $work/NAME.txt).
# ddsperf ping without a rate sends the next ping as soon as the pong is in (one in flight,
# like loop_latency); it prints one line per second with mean, 50%, 90%, 99% of that second.
# ddsperf prints (t_received - t_sent) / 2, a one-way estimate (ddsperf.c update_roundtrip);
# doubled here into the round trip loop_latency measures. Per-second lines after the first
# (discovery, warm-up): median of the per-second medians and 99th percentiles, count-weighted
# mean of the means.
ddsperf_rtt() {
  local uri=$1 domain=$2 name=$3 pong_pid
  CYCLONEDDS_URI=$uri ddsperf -D 12 -i "$domain" pong >"$work/$name-pong.txt" 2>&1 &
  pong_pid=$!
  CYCLONEDDS_URI=$uri ddsperf -D 10 -i "$domain" ping >"$work/$name.txt" 2>&1 || true
  kill -INT "$pong_pid" 2>/dev/null || true
  wait "$pong_pid" 2>/dev/null || true
  local figures p50 p99 mean count
  figures=$(jq -R -s -r '
    def value($key): .[index($key) + 1] | rtrimstr("us") | tonumber;
    def median: sort | if length % 2 == 1 then .[(length - 1) / 2] else (.[length / 2 - 1] + .[length / 2]) / 2 end;
    [split("\n")[] | select(test(" size [0-9]+ mean ")) | [splits("[ \t]+")]
      | {p50: (2 * value("50%")), p99: (2 * value("99%")), mean: (2 * value("mean")), count: value("cnt")}]
    | .[1:]
    | if length == 0 then empty
      else "\(map(.p50) | median) \(map(.p99) | median) \((map(.mean * .count) | add) / (map(.count) | add)) \(map(.count) | add)" end' \
    "$work/$name.txt")
  [[ -n $figures ]] || return 1
  read -r p50 p99 mean count <<<"$figures"
  printf '%.3f %.3f %.3f %d\n' "$p50" "$p99" "$mean" "$count"
}

# ---- 1. vision, 2. simulator -----------------------------------------------------------------
if want vision; then
echo "bench: vision (render, detect, straightforward OpenCV, geometric)"
"$bin/bench_vision" --benchmark_min_time=0.5 --rows "$rows" >"$work/vision.txt" 2>&1 || { cat "$work/vision.txt" >&2; exit 1; }
fi
if want sim; then
echo "bench: simulator (primitives per second)"
"$bin/bench_sim" --benchmark_min_time=2 --rows "$rows" >"$work/sim.txt" 2>&1 || { cat "$work/sim.txt" >&2; exit 1; }
fi

# ---- 3. control-loop latency, against ddsperf ---------------------------------------------------
if want loop; then
echo "bench: control loop round trip (loop_latency vs ddsperf ping/pong)"
start_server "$domain0" loop
"$bin/loop_latency" --domain "$domain0" --samples 20000 --warmup 2000 --rows "$rows" >"$work/loop.txt" 2>&1 ||
  { cat "$work/loop.txt" >&2; exit 1; }
stop_server

ping_domain=$((domain0 + 1))
read -r dp_p50 dp_p99 dp_mean dp_n < <(ddsperf_rtt "$loopback_uri" "$ping_domain" ping) ||
  { echo "bench: no round trips in ddsperf ping output:" >&2; cat "$work/ping.txt" >&2; exit 1; }
ddsperf_note="ddsperf -D 10 ping / pong, same loopback config, KS 12 B, listener; 2 x its printed one-way figure; median of per-second values, $dp_n round trips"
row loop.ddsperf_rtt_p50_us "$dp_p50" us "$ddsperf_note"
row loop.ddsperf_rtt_p99_us "$dp_p99" us "same run"
row loop.ddsperf_rtt_mean_us "$dp_mean" us "same run"
vbrl_p50=$(figure loop.vbrl_rtt_p50_us)
row loop.vbrl_over_ddsperf_p50 "$(calc "$vbrl_p50 / $dp_p50")" ratio "target <= 1.5"
fi

# ---- 4. scale: agents x processes ------------------------------------------------------------
if want scale; then
# points "processes x agents per process", each on a fresh server and its own domain; the
# last one repeats 64 agents in one process. Each client process has its own reply partition
# (docs/PROTOCOL.md), so the server sends each action once, to the process that owns the
# agent, whatever the number of processes; before reply partitions every process read every
# action and the 4-process points paid a 4x fan-out (4 sendmsg per answer). The last point
# shows what remains of the difference between one process and several.
points=("1 1" "1 4" "2 8" "4 16" "4 64" "1 64")
rss_first="" agents_first=""
for i in "${!points[@]}"; do
  read -r procs per_proc <<<"${points[$i]}"
  n=$((procs * per_proc))
  domain=$((domain0 + 2 + i))
  label="${n}_agents"
  ((i == ${#points[@]} - 1)) && label="${n}_agents_in_1_process"
  echo "bench: scale $n agents ($procs processes x $per_proc), ${scale_s} s"
  start_server "$domain" "scale-$n"
  sleep 0.5
  rss_idle=$(status_kb VmRSS "$server_pid")
  start_at=$(($(date +%s%3N) + 3000))
  clients=()
  for p in $(seq 1 "$procs"); do
    "$bin/scale_client" --domain "$domain" --agents "$per_proc" --seconds "$scale_s" --start-at "$start_at" \
      --id-prefix "bench-$n-$p" >"$work/scale-$n-$p.txt" 2>&1 &
    clients+=($!)
  done
  for pid in "${clients[@]}"; do
    wait "$pid" || { cat "$work"/scale-"$n"-*.txt >&2; exit 1; }
  done
  rss=$(status_kb VmRSS "$server_pid")
  hwm=$(status_kb VmHWM "$server_pid")
  stop_server
  read -r rate mean_rtt < <(fields_json "$work"/scale-"$n"-*.txt | jq -s -r '
    map(select(has("agents"))) | (map(.exchanges) | add) as $exchanges
    | "\($exchanges / last.window_s) \(if $exchanges > 0 then (map(.mean_rtt_us * .exchanges) | add) / $exchanges else 0 end)"' |
    { read -r r m; printf '%.0f %.1f\n' "$r" "$m"; })
  row "scale.exchanges_per_s_$label" "$rate" exchanges/s \
    "$procs scale_client x $per_proc eval agents, 1 report in flight each, ${scale_s} s window; mean rtt $mean_rtt us"
  row "scale.server_rss_kb_$label" "$rss" kB "qserver VmRSS after the window; VmHWM $hwm kB; idle before clients $rss_idle kB"
  ((i == ${#points[@]} - 1)) && continue
  if [[ -z $rss_first ]]; then rss_first=$rss agents_first=$n; fi
  rss_last=$rss agents_last=$n
done
row scale.server_rss_delta_kb_per_agent "$(calc "($rss_last - $rss_first) / ($agents_last - $agents_first)")" kB/agent \
  "(VmRSS at $agents_last agents - at $agents_first) / $((agents_last - agents_first)), fresh server per point"
fi

# ---- 4b. batch: single reports beside batches, 64 and 256 agents in 4 processes --------------------
if want batch; then
ticks=$(getconf CLK_TCK)
batch_paths=("single" "batch --batch" "split2 --batch --batch-split 2")
point=0
for n in 64 256; do
  per_proc=$((n / 4))
  for path in "${batch_paths[@]}"; do
    read -r name flags <<<"$path"
    domain=$((domain0 + 14 + point))
    point=$((point + 1))
    echo "bench: batch $n agents (4 processes x $per_proc), $name, ${scale_s} s"
    start_server "$domain" "batch-$n-$name"
    start_at=$(($(date +%s%3N) + 3000))
    clients=()
    for p in 1 2 3 4; do
      # shellcheck disable=SC2086  # flags: the path's scale_client options, word-split on purpose
      "$bin/scale_client" --domain "$domain" --agents "$per_proc" --seconds "$scale_s" --start-at "$start_at" \
        --id-prefix "batch-$n-$p" $flags >"$work/batch-$n-$name-$p.txt" 2>&1 &
      clients+=($!)
    done
    sleep "$(jq -n "[($start_at - $(date +%s%3N)) / 1000, 0] | max")"
    cpu0=$(cpu_ticks "$server_pid")
    sleep "$scale_s"
    cpu1=$(cpu_ticks "$server_pid")
    for pid in "${clients[@]}"; do
      wait "$pid" || { cat "$work"/batch-"$n"-"$name"-*.txt >&2; exit 1; }
    done
    stop_server
    read -r rate steps client_cpu samples bytes < <(fields_json "$work"/batch-"$n"-"$name"-*.txt | jq -s -r '
      map(select(has("agents"))) | (map(.exchanges) | add) as $steps
      | "\($steps / last.window_s) \($steps) \(map(.window_cpu_s) | add) \(map(.window_samples) | add) \(map(.batch_bytes) | max)"')
    row "batch.steps_per_s_${n}_agents_$name" "$(calc "$rate")" robot-steps/s \
      "4 scale_client x $per_proc eval agents ($name), ${scale_s} s window; $samples report samples in it"
    row "batch.server_cpu_us_per_step_${n}_agents_$name" "$(calc "($cpu1 - $cpu0) * 1e6 / $ticks / $steps")" us \
      "qserver user + system CPU over the window / steps"
    row "batch.client_cpu_us_per_step_${n}_agents_$name" "$(calc "$client_cpu * 1e6 / $steps")" us \
      "the 4 clients' user + system CPU over the window / steps"
    if [[ $name == batch ]]; then
      eval "batch_samples_per_s_$n=$(calc "$samples / $scale_s")" "batch_bytes_$n=$bytes"
    fi
  done
  row "batch.batch_over_single_${n}_agents" \
    "$(calc "$(figure "batch.steps_per_s_${n}_agents_batch") / $(figure "batch.steps_per_s_${n}_agents_single")")" ratio "same run"
  row "batch.split2_over_single_${n}_agents" \
    "$(calc "$(figure "batch.steps_per_s_${n}_agents_split2") / $(figure "batch.steps_per_s_${n}_agents_single")")" ratio "same run"
done
# ddsperf pub/sub of the 256-agent batches' size: Cyclone's one-way stream of such samples,
# against the batches vbrl sent (each also answered) in the same config.
size=$batch_bytes_256
ddsperf_domain=$((domain0 + 24))
CYCLONEDDS_URI=$loopback_uri ddsperf -D 12 -i "$ddsperf_domain" sub >"$work/batch-sub.txt" 2>&1 &
sub_pid=$!
sleep 0.5
CYCLONEDDS_URI=$loopback_uri ddsperf -D 10 -i "$ddsperf_domain" pub size "$size" >"$work/batch-pub.txt" 2>&1 || true
wait "$sub_pid" || true
dp_rate=$(awk '/ rate [0-9.]+ kS\/s/ { for (i = 1; i < NF; ++i) if ($i == "rate") print $(i + 1) * 1000 }' "$work/batch-sub.txt" |
  tail -n +2 | median) || { echo "bench: no rate in ddsperf sub output:" >&2; cat "$work/batch-sub.txt" >&2; exit 1; }
row batch.ddsperf_samples_per_s "$dp_rate" samples/s "ddsperf -D 10 pub size $size / sub (KS, listener), same loopback config; median of per-second rates"
row batch.samples_per_s_256_agents "$batch_samples_per_s_256" samples/s "StateBatch samples of the 256-agent batch point (each answered by an ActionBatch), $size B each at most"
row batch.samples_over_ddsperf "$(calc "$batch_samples_per_s_256 / $dp_rate")" ratio "vbrl's request-answer rounds against ddsperf's one-way stream"
fi

# ---- 5. learning: episodes and wall time to 80% greedy success at d = 0 ---------------------------
if want learning; then
echo "bench: learning until greedy success at d = 0 reaches 80% (limit ${learn_max_s} s of training)"
learn_domain=$((domain0 + 9))
start_server "$learn_domain" learn
train_s=0 episodes=0 chunk=0 success0=0
agent=("$bin/sim_agent" --domain "$learn_domain" --json)
line=$("${agent[@]}" --eval --difficulty 0 --episodes 200 --count 8 --seed 2026 | tail -n 1)
row learning.success_d0_untrained "$(json_field success_rate "$line")" rate "greedy on the fresh all-zero table, 200 starts, seed 2026: the baseline"
while :; do
  chunk=$((chunk + 1))
  t0=$(now_s)
  line=$("${agent[@]}" --count 4 --episodes 250 --seed "$((1000 + chunk))" | tail -n 1)
  train_s=$(calc "$train_s + $(now_s) - $t0")
  episodes=$((episodes + $(json_field episodes "$line")))
  line=$("${agent[@]}" --eval --difficulty 0 --episodes 200 --count 8 --seed 2026 | tail -n 1)
  success0=$(json_field success_rate "$line")
  echo "bench:   $episodes episodes, ${train_s%.*} s: greedy success at d = 0 $(calc "100 * $success0")%"
  if holds "$success0 >= 0.8"; then reached=yes; break; fi
  if holds "$train_s >= $learn_max_s"; then reached=no; break; fi
done
how="qserver LEM defaults, chunks of sim_agent --count 4 --episodes 250 (geometric), eval after each chunk: a multiple of 250, an upper bound"
[[ $reached == yes ]] || how="NOT REACHED within ${learn_max_s} s; $how"
row learning.episodes_to_80pct_d0 "$episodes" episodes "$how"
row learning.train_wall_s "$train_s" s "sum of the training chunks' process wall time (start-up included, evaluations excluded)"
row learning.success_d0 "$success0" rate "greedy, 200 starts, seed 2026, after the last chunk"
for d in 0.3 0.6 1; do
  echo "bench:   evaluating at d = $d (500 starts)"
  line=$("${agent[@]}" --eval --difficulty "$d" --episodes 500 --count 8 --seed 2026 | tail -n 1)
  row "learning.success_d$d" "$(json_field success_rate "$line")" rate "greedy, 500 starts, seed 2026, same table"
done
stop_server
fi

# ---- 6. security: the same loop and exchanges, unsecured and with DDS Security ----------------------
if want security; then
echo "bench: security (loop round trip and exchanges per second, unsecured vs DDS Security)"
deploy/security.sh "$work/security" >/dev/null
# Both qservers (unsecured on +20, secured on +21, every process with the identity of its role)
# run at once, and loop_latency alternates between them for $sec_rounds rounds of 2000 round
# trips, so that the load of the machine falls on both alike: a row is the median of the
# rounds' figures, the CPU per exchange the total over the rounds. Then one scale_client run
# against each. An empty VBRL_SECURITY is unsecured.
sec_rounds=${VBRL_BENCH_SECURITY_ROUNDS:-7}
identity() { [[ $1 == secured ]] && echo "$work/security:$2" || true; }
ticks=$(getconf CLK_TCK)
declare -A sec_pid sec_domain sec_cpu
for kind in plain secured; do
  sec_domain[$kind]=$((domain0 + 20))
  [[ $kind == secured ]] && sec_domain[$kind]=$((domain0 + 21))
  VBRL_SECURITY=$(identity "$kind" server) start_server "${sec_domain[$kind]}" "security-$kind"
  sec_pid[$kind]=$server_pid sec_cpu[$kind]=0
done
samples=2000 warmup=200
for round in $(seq "$sec_rounds"); do
  for kind in plain secured; do
    cpu0=$(cpu_ticks "${sec_pid[$kind]}")
    VBRL_SECURITY=$(identity "$kind" agent) "$bin/loop_latency" --domain "${sec_domain[$kind]}" --samples "$samples" \
      --warmup "$warmup" --rows "$work/loop-$kind-$round.tsv" >"$work/loop-$kind.txt" 2>&1 || { cat "$work/loop-$kind.txt" >&2; exit 1; }
    sec_cpu[$kind]=$((sec_cpu[$kind] + $(cpu_ticks "${sec_pid[$kind]}") - cpu0))
  done
done
for kind in plain secured; do
  row "security.${kind}_server_cpu_us_per_exchange" \
    "$(calc "${sec_cpu[$kind]} * 1e6 / $ticks / ($sec_rounds * ($samples + $warmup))")" us \
    "qserver user + system CPU time over the loop rounds / their $((sec_rounds * (samples + warmup))) exchanges (warm-ups included)"
  for s in p50 p90 p99 mean; do
    row "security.${kind}_rtt_${s}_us" "$(row_values "loop.vbrl_rtt_${s}_us" "$work"/loop-"$kind"-*.tsv | median)" us \
      "StateReport -> ActionCommand, 1 eval agent, 1 in flight; median over $sec_rounds rounds of $samples (after $warmup warm-up), alternating with the other server"
  done
done
for kind in plain secured; do
  VBRL_SECURITY=$(identity "$kind" agent) "$bin/scale_client" --domain "${sec_domain[$kind]}" --agents 16 --seconds "$scale_s" \
    --start-at "$(($(date +%s%3N) + 2000))" --id-prefix "bench-sec-$kind" >"$work/scale-$kind.txt" 2>&1 ||
    { cat "$work/scale-$kind.txt" >&2; exit 1; }
  row "security.${kind}_exchanges_per_s_16_agents" \
    "$(printf '%.0f' "$(fields_json "$work/scale-$kind.txt" | jq -s 'map(select(has("agents"))) | last | .exchanges / .window_s')")" \
    exchanges/s "1 scale_client x 16 eval agents, 1 report in flight each, ${scale_s} s window"
done
# Batches (issue 31): 256 robots in 4 batching scale_client processes against each server.
for kind in plain secured; do
  start_at=$(($(date +%s%3N) + 3000))
  clients=()
  for p in 1 2 3 4; do
    VBRL_SECURITY=$(identity "$kind" agent) "$bin/scale_client" --domain "${sec_domain[$kind]}" --agents 64 --seconds "$scale_s" \
      --start-at "$start_at" --id-prefix "bench-secb-$kind-$p" --batch >"$work/scale-batch-$kind-$p.txt" 2>&1 &
    clients+=($!)
  done
  for pid in "${clients[@]}"; do
    wait "$pid" || { cat "$work"/scale-batch-"$kind"-*.txt >&2; exit 1; }
  done
  row "security.${kind}_steps_per_s_256_batched" \
    "$(printf '%.0f' "$(fields_json "$work"/scale-batch-"$kind"-*.txt | jq -s 'map(select(has("agents"))) | (map(.exchanges) | add) / last.window_s')")" \
    robot-steps/s "4 scale_client --batch x 64 eval agents, ${scale_s} s window"
done
for kind in plain secured; do server_pid=${sec_pid[$kind]} stop_server; done
row security.secured_over_plain_steps_per_s_256_batched \
  "$(calc "$(figure security.secured_steps_per_s_256_batched) / $(figure security.plain_steps_per_s_256_batched)")" ratio \
  "robot-steps per second, 256 batched robots in 4 processes, DDS Security / unsecured, same run; target >= 0.8"
for p in p50 p99; do
  row "security.secured_over_plain_rtt_$p" "$(calc "$(figure "security.secured_rtt_${p}_us") / $(figure "security.plain_rtt_${p}_us")")" \
    ratio "loop round trip $p, DDS Security (governance of deploy/security.sh) / unsecured, same run; target <= 1.5; load average $(cut -d' ' -f1 /proc/loadavg) on $(nproc) cores"
done
row security.secured_over_plain_server_cpu_per_exchange \
  "$(calc "$(figure security.secured_server_cpu_us_per_exchange) / $(figure security.plain_server_cpu_us_per_exchange)")" ratio \
  "qserver CPU per exchange, DDS Security / unsecured, same run"
row security.secured_over_plain_exchanges_per_s \
  "$(calc "$(figure security.secured_exchanges_per_s_16_agents) / $(figure security.plain_exchanges_per_s_16_agents)")" ratio \
  "exchanges per second with 16 agents, DDS Security / unsecured, same run"
# Cyclone's own cost of the same governance, without vbrl: ddsperf ping/pong with the
# security settings in its XML configuration and, for this run only, an identity allowed
# ddsperf's topics (signed by the run's CA, deleted with the run's directory).
sec=$work/security
awk '/<allow_rule>/ { print; getline; print; print "        <publish><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></publish>"
                     print "        <subscribe><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></subscribe>"; skip = 1; next }
     /<\/allow_rule>/ { skip = 0 } !skip' "$sec/server/permissions.xml" >"$sec/ddsperf-permissions.xml"
openssl smime -sign -in "$sec/ddsperf-permissions.xml" -text -out "$sec/ddsperf-permissions.p7s" -signer "$sec/ca.pem" -inkey "$sec/ca.key"
library() { echo "<Library path=\"dds_security_$1\" initFunction=\"init_$2\" finalizeFunction=\"finalize_$2\"/>"; }
security_xml="<Security><Authentication>$(library auth authentication)<IdentityCA>file:$sec/ca.pem</IdentityCA>"
security_xml+="<IdentityCertificate>file:$sec/server/cert.pem</IdentityCertificate><PrivateKey>file:$sec/server/key.pem</PrivateKey>"
security_xml+="</Authentication><AccessControl>$(library ac access_control)<PermissionsCA>file:$sec/ca.pem</PermissionsCA>"
security_xml+="<Governance>file:$sec/governance.p7s</Governance><Permissions>file:$sec/ddsperf-permissions.p7s</Permissions>"
security_xml+="</AccessControl><Cryptographic>$(library crypto crypto)</Cryptographic></Security>"
awk -v s="$security_xml" '/<Internal>/ { print "    " s } { print }' "$root/deploy/cyclonedds-loopback.xml" >"$sec/cyclonedds-secured.xml"
for kind in plain secured; do
  uri=$loopback_uri domain=$((domain0 + 22))
  [[ $kind == secured ]] && uri="file://$sec/cyclonedds-secured.xml" domain=$((domain0 + 23))
  read -r dp_p50 dp_p99 _ dp_n < <(ddsperf_rtt "$uri" "$domain" "ddsperf-$kind") ||
    { echo "bench: no round trips in ddsperf ping output ($kind):" >&2; cat "$work/ddsperf-$kind.txt" >&2; exit 1; }
  row "security.ddsperf_${kind}_rtt_p50_us" "$dp_p50" us "ddsperf -D 10 ping / pong, loopback config$([[ $kind == secured ]] && echo " + the same governance"), $dp_n round trips"
  row "security.ddsperf_${kind}_rtt_p99_us" "$dp_p99" us "same run"
done
row security.ddsperf_secured_over_plain_rtt_p50 \
  "$(calc "$(figure security.ddsperf_secured_rtt_p50_us) / $(figure security.ddsperf_plain_rtt_p50_us)")" ratio \
  "Cyclone DDS 0.10's own price of the governance, ddsperf round trip p50: the floor under security.secured_over_plain_rtt_p50"
fi

# ---- 7. kill: SIGKILL during learning ---------------------------------------------------------------
if want kill; then
echo "bench: kill qserver $kills times during learning (checkpoint period $kill_period s)"
"$bin/kill_bench" --domain "$((domain0 + 10))" --kills "$kills" --checkpoint-period "$kill_period" --dir "$work/kill" \
  --rows "$rows" >"$work/kill.txt" 2>&1 || { cat "$work/kill.txt" >&2; exit 1; }
fi

# ---- 8. flood: one hostile participant floods, one legitimate agent's round trip ------------------
# The flooder stands for another host: pinned to the last core, the server and the timed agent
# to the first (the same in the quiet run), so the figures are the server's own cost of the
# flood, not two processes fighting over one core. Patterns (bench/flood_client.cpp):
# restarts (off-protocol; the per-agent rate limit refuses most) and episodes (one-step
# episodes that follow the protocol: each is answered, as a fleet's would be).
if want flood; then
echo "bench: flood (loop round trip, quiet and under a flood of state reports from one participant)"
last_cpu=$(($(nproc) - 1))
flood_domain=$((domain0 + 12))
taskset -c 0 "$bin/qserver" --domain "$flood_domain" --store "$work/flood.sqlite" --progress 5 >"$work/flood.log" 2>&1 &
server_pid=$!
for _ in $(seq 100); do grep -q "listening on DDS domain" "$work/flood.log" && break; sleep 0.1; done
# Quiet and flooded windows alternate, $flood_rounds rounds of each (a fresh flooder per window),
# so the machine's load falls on both alike; a row is the median over the rounds.
flood_rounds=${VBRL_BENCH_FLOOD_ROUNDS:-3}
flood_loop() {  # NAME ROUND: loop_latency against the flood server, rows in $work/flood-NAME-ROUND.tsv
  taskset -c 0 "$bin/loop_latency" --domain "$flood_domain" --samples 4000 --warmup 400 --rows "$work/flood-$1-$2.tsv" \
    >"$work/flood-$1.txt" 2>&1 || { cat "$work/flood-$1.txt" >&2; exit 1; }
}
for round in $(seq "$flood_rounds"); do
  flood_loop quiet "$round"
  for pattern in restarts episodes; do
    taskset -c "$last_cpu" "$bin/flood_client" --domain "$flood_domain" --seconds 120 --pattern "$pattern" \
      >"$work/flood-$pattern-client-$round.txt" 2>&1 &
    flood_pid=$!
    sleep 1
    flood_loop "$pattern" "$round"
    kill -TERM "$flood_pid"
    wait "$flood_pid" || { cat "$work/flood-$pattern-client-$round.txt" >&2; exit 1; }
  done
done
for name in quiet restarts episodes; do
  for s in p50 p90 p99 mean; do
    row "flood.${name}_rtt_${s}_us" "$(row_values "loop.vbrl_rtt_${s}_us" "$work"/flood-"$name"-*.tsv | median)" us \
      "StateReport -> ActionCommand, 1 eval agent, 1 in flight; median over $flood_rounds windows of 4000 (after 400 warm-up), quiet and flooded windows alternating"
  done
done
for pattern in restarts episodes; do
  flood_clients=$(fields_json "$work"/flood-"$pattern"-client-*.txt | jq -c 'select(has("rate_per_s"))')
  row "flood.${pattern}_reports_per_s" "$(jq '.rate_per_s' <<<"$flood_clients" | median)" reports/s \
    "flood_client --pattern $pattern, unthrottled, on CPU $last_cpu, median over the windows; answers it read: $(jq -s -r 'map(.answers) | join(" ")' <<<"$flood_clients")"
  for s in p50 mean p99; do
    target=""
    [[ $s == p50 ]] && target="; target <= 2"
    row "flood.${pattern}_over_quiet_rtt_$s" "$(calc "$(figure "flood.${pattern}_rtt_${s}_us") / $(figure "flood.quiet_rtt_${s}_us")")" ratio \
      "loop round trip $s under the $pattern flood / quiet, same server, same run$target; load average $(cut -d' ' -f1 /proc/loadavg) on $(nproc) cores"
  done
done
"$bin/qctl" --domain "$flood_domain" status --json >"$work/flood-status.json" 2>"$work/flood-status.err" ||
  echo "bench: qctl status failed: $(cat "$work/flood-status.err")" >&2
row flood.refused_by_rate_limit "$(jq -s -r 'if length == 0 then "none" else last | .rejected."off-protocol reports of the agent beyond its rate" // 0 end' \
  "$work/flood-status.json")" reports \
  "qctl status after both floods: off-protocol reports refused by qserver's per-agent rate limit (--off-protocol-rate 10/s, burst 20)"
stop_server

# The attacks of issue 30: a fresh server and a learning victim for each flood, which lasts 6 s;
# the learning rate (vbrl/status) over 4 s before it and 4 s during it. As above, the flooder
# stands for another host: it has the last core, the server and the victim the others.
attack_domain=$((domain0 + 13))
victim_cpus=0-$((last_cpu > 0 ? last_cpu - 1 : 0))
# "none" is the control: the same server, victim and schedule with one status request a second
# (within every budget), so the memory a server takes by itself meanwhile (SQLite's page cache
# filling, the store's growth) is not charged to a flood: each flood's RSS 10 s after is also
# given against the control's at the same moment.
for attack in none control-table control-status view ids; do
  taskset -c "$victim_cpus" "$bin/qserver" --domain "$attack_domain" --store "$work/attack-$attack.sqlite" --progress 5 \
    >"$work/attack-$attack.log" 2>&1 &
  server_pid=$!
  for _ in $(seq 100); do grep -q "listening on DDS domain" "$work/attack-$attack.log" && break; sleep 0.1; done
  taskset -c "$victim_cpus" "$bin/sim_agent" --domain "$attack_domain" --id-prefix victim --count 16 --episodes 100000000 --seed 3 \
    >"$work/attack-$attack-victim.txt" 2>&1 &
  victim_pid=$!
  case $attack in
    none) args=(--kind control --request status --ids 1 --rate 1) ;;
    control-*) args=(--kind control --request "${attack#control-}" --ids 1000) ;;
    view) args=(--kind view --ids 500 --victim-prefix victim --victim-robots 16) ;;
    ids) args=(--kind ids --participants 10 --ids 4096) ;;
  esac
  sleep 3  # the victim attaches and learns
  taskset -c "$last_cpu" "$bin/flood_client" --domain "$attack_domain" --seconds 6 --measure-s 4 --settle 10 \
    --server-pid "$server_pid" "${args[@]}" \
    >"$work/attack-$attack.txt" 2>&1 || { cat "$work/attack-$attack.txt" >&2; exit 1; }
  "$bin/qctl" --domain "$attack_domain" status --json >"$work/attack-$attack-status.json" 2>&1 || true
  kill -INT "$victim_pid" 2>/dev/null || true
  wait "$victim_pid" 2>/dev/null || true
  stop_server
  fields=$(fields_json "$work/attack-$attack.txt" | jq -s -c 'add')
  row "flood.attack_${attack}_learn_kept" "$(calc "$(json_field learn_flood_per_s "$fields") / $(json_field learn_quiet_per_s "$fields")")" ratio \
    "learning episodes/s of a 16-robot sim_agent during a 6 s $attack flood / before it ($(json_field learn_quiet_per_s "$fields") quiet, $(json_field learn_flood_per_s "$fields") flooded; $(json_field messages "$fields") messages, $(json_field rate_per_s "$fields")/s); dropped by the control budget: $(jq -r '.control_rate_limited // "?"' "$work/attack-$attack-status.json" 2>/dev/null)"
  for when in before end after; do
    row "flood.attack_${attack}_rss_${when}_kb" "$(json_field "rss_${when}_kb" "$fields")" kB \
      "qserver resident memory $when the $attack flood (after: 10 s after its end)"
  done
  if [[ $attack == none ]]; then
    none_after=$(json_field rss_after_kb "$fields") none_kept=$(figure flood.attack_none_learn_kept)
  else
    row "flood.attack_${attack}_learn_kept_over_none" "$(calc "$(figure "flood.attack_${attack}_learn_kept") / $none_kept")" ratio \
      "the $attack flood's learn_kept / the control's (attack none: the same windows with no flood, what the machine's own noise gives); target >= 0.8"
    row "flood.attack_${attack}_rss_after_over_none" "$(calc "$(json_field rss_after_kb "$fields") / $none_after")" ratio \
      "qserver resident memory 10 s after the $attack flood / the control's (attack none, one status request a second) at the same moment of its run; target <= 1.2"
  fi
done
fi

# ---- table and build/bench.json ------------------------------------------------------------------
echo
printf '%-52s %14s  %-13s %s\n' figure value unit note
while IFS=$'\t' read -r name value unit note; do
  printf '%-52s %14s  %-13s %s\n' "$name" "$value" "$unit" "$note"
done <"$rows"
# A value that is not a number (a figure that could not be measured) is null, and named here.
jq -R -r 'split("\t") | select((.[1] | tonumber? // null) == null) | "bench: \(.[0]): no figure (value \"\(.[1])\"), null in build/bench.json"' \
  "$rows" >&2
jq -R -s 'split("\n") | map(select(length > 0) | split("\t")
  | {name: .[0], value: (.[1] | tonumber? // null), unit: .[2], note: .[3]})' "$rows" >build/bench.json
echo
echo "bench: wrote build/bench.json ($(wc -l <"$rows") figures) in ${SECONDS} s"
