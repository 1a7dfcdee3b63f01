#!/usr/bin/env bash
# tests/browser/dashboard_test.sh BIN_DIR SOURCE_DIR SCREENSHOT: the dashboard in a real browser.
# Starts a real qserver, a sim_agent of 4 robots and vbrl_dashboard on DDS domain 121 and port
# 4101 (loopback only), runs dashboard.mjs (chromium through playwright-core) against the page,
# and stops every process it started, whatever happens. Exit 77 (skipped) when chromium or the
# test's npm packages are not installed (deploy/setup.sh installs both).
set -euo pipefail
bin=$1 src=$2 screenshot=$3
domain=121 port=4101
here="$src/tests/browser"
[[ -x /usr/bin/chromium ]] || { echo "skipped: /usr/bin/chromium not installed (deploy/setup.sh)"; exit 77; }
[[ -d $here/node_modules/playwright-core ]] || { echo "skipped: run npm ci in $here (deploy/setup.sh does)"; exit 77; }
unset CYCLONEDDS_URI VBRL_SECURITY  # vbrl's loopback-only configuration

work=$(mktemp -d /tmp/vbrl-dashboard-test.XXXXXX)
pids=()
# Newest first (the dashboard, the agents, then the server, which checkpoints): SIGTERM, then
# SIGKILL to one still there 5 s later.
stop() {
  kill "$1" 2>/dev/null || return 0
  for _ in $(seq 50); do
    kill -0 "$1" 2>/dev/null || break
    sleep 0.1
  done
  kill -9 "$1" 2>/dev/null || true
  wait "$1" 2>/dev/null || true
}
cleanup() {
  for ((i = ${#pids[@]} - 1; i >= 0; --i)); do stop "${pids[i]}"; done
  rm -rf "$work"
}
trap cleanup EXIT
show_logs() { for f in "$work"/*.log; do echo "--- $f"; tail -n 20 "$f"; done; }

# Status samples twice a second, so the curve has points soon.
"$bin/qserver" --domain $domain --store "$work/store.sqlite" --progress 0.5 >"$work/qserver.log" 2>&1 &
pids+=($!)
"$bin/sim_agent" --domain $domain --count 4 --episodes 100000000 >"$work/sim_agent.log" 2>&1 &
pids+=($!)
"$bin/vbrl_dashboard" --domain $domain --port $port >"$work/dashboard.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do
  (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null && break
  sleep 0.1
done
if ! node "$here/dashboard.mjs" "http://127.0.0.1:$port/" "$screenshot"; then
  show_logs
  exit 1
fi
