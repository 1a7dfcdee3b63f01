#!/usr/bin/env bash
# deploy/run_many.sh: one qserver and N sim_agent processes of K robots each, on one machine.
#   deploy/run_many.sh [N=4] [K=4] [EPISODES per process=1000] [STORE=runs/many.sqlite]
# The server keeps running after the agents finish (Ctrl-C stops it and saves the table),
# so you can query it with build/bin/qctl --domain $VBRL_DOMAIN status.
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-4}
k=${2:-4}
episodes=${3:-1000}
store=${4:-runs/many.sqlite}
domain=${VBRL_DOMAIN:-43}
mkdir -p "$(dirname "$store")" runs
test -x build/bin/qserver || deploy/setup.sh

build/bin/qserver --store "$store" --domain "$domain" &
server=$!
trap 'kill -INT $server 2>/dev/null; wait $server' INT TERM
pids=()
for i in $(seq 1 "$n"); do
  build/bin/sim_agent --domain "$domain" --count "$k" --episodes "$episodes" --seed "$i" >"runs/many-agent-$i.log" 2>&1 &
  pids+=($!)
done
for p in "${pids[@]}"; do wait "$p"; done
echo "run_many: $n x $k robots finished; agent summaries in runs/many-agent-*.log"
echo "run_many: qserver still running on domain $domain (Ctrl-C stops it and checkpoints $store)"
wait $server
