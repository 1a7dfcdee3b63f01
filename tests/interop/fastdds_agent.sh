#!/usr/bin/env bash
# tests/interop/fastdds_agent.sh BIN_DIR: qserver and the Fast DDS client fastdds_agent in a
# network namespace of their own (loopback only, so nothing leaves the machine). 15 fresh
# Fast DDS agents with Fast DDS's default writer heartbeat (3 s), then 15 with the 100 ms
# docs/PROTOCOL.md asks for; prints how long their first answers took. Passes when every
# agent of both runs is answered. Exit 77 (skipped) when namespaces cannot be made here.
set -u
bin=${1:?usage: fastdds_agent.sh BIN_DIR}
ns=vbrl$$-fastdds
dir=$(mktemp -d)
cleanup() {
  [[ -n ${server:-} ]] && kill -INT "$server" 2>/dev/null && wait "$server" 2>/dev/null
  ip netns del "$ns" 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
command -v ip >/dev/null && [[ $(id -u) -eq 0 ]] || { echo "skipped: needs root and iproute2"; exit 77; }
ip netns add "$ns" || { echo "skipped: cannot create a network namespace"; exit 77; }
ip -n "$ns" link set lo up
ip netns exec "$ns" env -u CYCLONEDDS_URI "$bin/qserver" --domain 111 --store "$dir/vbrl.sqlite" >"$dir/qserver.log" 2>&1 &
server=$!
rc=0
for heartbeat_ms in 3000 100; do
  ip netns exec "$ns" "$bin/fastdds_agent" --domain 111 --agents 15 --heartbeat-ms $heartbeat_ms || rc=1
done
((rc == 0)) || { echo "FAIL: a Fast DDS agent was not answered"; tail -n 20 "$dir/qserver.log"; exit 1; }
echo "Fast DDS agents against qserver: ok"
