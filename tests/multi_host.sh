#!/usr/bin/env bash
# tests/multi_host.sh: qserver on a server "host" and sim_agent on two agent hosts, each a
# network namespace this test creates; each agent host is joined to a bridge in the server's
# namespace by a veth pair. DDS is configured from deploy/cyclonedds-hosts.xml exactly as
# README "Many hosts" says (this host's interface, one Peer per host). Both agent hosts learn;
# then agent host 2's link is cut for longer than the participant lease and restored:
#   - agent host 1 goes on: the server counts learning episodes during the cut, when only
#     host 1 can reach it;
#   - the server frees host 2's stale agent records: `qctl status` "agents" falls back to
#     host 1's robots before the cut ends;
#   - host 2 resumes by itself, with no restart: once host 1 has stopped, the server still
#     counts learning episodes, which only host 2 can finish.
# Exit 77 (skipped) when network namespaces cannot be made here (not root, no iproute2).
set -u
bin=${1:?usage: multi_host.sh BIN_DIR SOURCE_DIR}
src=${2:?usage: multi_host.sh BIN_DIR SOURCE_DIR}
domain=110
robots=2       # per agent host
lease_s=3      # deploy/cyclonedds-hosts.xml's Discovery/LeaseDuration
cut_s=9        # three leases: every host has declared the other side's participant gone
tag=vbrl$$
srv=$tag-srv
hosts=("$tag-a1" "$tag-a2")
dir=$(mktemp -d)
pids=()
cleanup() {
  for ((i = ${#pids[@]} - 1; i >= 0; --i)); do kill -INT "${pids[i]}" 2>/dev/null && wait "${pids[i]}" 2>/dev/null; done
  for ns in "$srv" "${hosts[@]}"; do ip netns del "$ns" 2>/dev/null; done
  rm -rf "$dir"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for f in "$dir"/*.log; do echo "--- $f"; tail -n 20 "$f"; done
  exit 1
}

command -v ip >/dev/null && [[ $(id -u) -eq 0 ]] || { echo "skipped: needs root and iproute2"; exit 77; }
for ns in "$srv" "${hosts[@]}"; do
  ip netns add "$ns" || { echo "skipped: cannot create network namespaces"; exit 77; }
  ip -n "$ns" link set lo up
done
# The server host: a bridge holding 10.231.7.1; agent host k gets 10.231.7.(k+1) on its end
# of a veth pair whose other end ($tag-s<k>) is a port of that bridge.
ip -n "$srv" link add "$tag-br" type bridge || { echo "skipped: cannot create a bridge"; exit 77; }
ip -n "$srv" addr add 10.231.7.1/24 dev "$tag-br" && ip -n "$srv" link set "$tag-br" up || fail "cannot set up the bridge"
for k in 1 2; do
  ns=${hosts[k - 1]}
  ip link add "$tag-s$k" netns "$srv" type veth peer name "$tag-h$k" netns "$ns" || fail "cannot create veth pair $k"
  ip -n "$srv" link set "$tag-s$k" master "$tag-br" && ip -n "$srv" link set "$tag-s$k" up || fail "cannot attach veth $k"
  ip -n "$ns" addr add "10.231.7.$((k + 1))/24" dev "$tag-h$k" && ip -n "$ns" link set "$tag-h$k" up || fail "cannot address host $k"
done

config() {  # interface -> a copy of the template for the host on that interface
  sed -e "s/@INTERFACE@/$1/" -e "s/@SERVER_ADDRESS@/10.231.7.1/" \
    -e "s/@AGENT_HOST_1_ADDRESS@/10.231.7.2/" -e "s/@AGENT_HOST_2_ADDRESS@/10.231.7.3/" \
    "$src/deploy/cyclonedds-hosts.xml" >"$dir/$1.xml"
  echo "file://$dir/$1.xml"
}
srv_uri=$(config "$tag-br")
status_field() {  # NAME -> that number in the server's status, asked on the server host
  ip netns exec "$srv" env CYCLONEDDS_URI="$srv_uri" "$bin/qctl" --domain $domain --timeout-ms 3000 status --json | jq -e ".$1"
}
wait_for() {  # SECONDS DESCRIPTION TEST... -> runs TEST every 0.5 s until it holds
  local until=$((SECONDS + $1)) what=$2
  shift 2
  until "$@"; do ((SECONDS < until)) || fail "$what"; sleep 0.5; done
}
agents_are() { [[ $(status_field agents) == "$1" ]]; }
episodes_at_least() { (($(status_field learn_episodes) >= $1)); }

ip netns exec "$srv" env CYCLONEDDS_URI="$srv_uri" "$bin/qserver" --domain $domain --store "$dir/vbrl.sqlite" >"$dir/qserver.log" 2>&1 &
pids+=($!)
for k in 1 2; do
  ns=${hosts[k - 1]}
  ip netns exec "$ns" env CYCLONEDDS_URI="$(config "$tag-h$k")" "$bin/sim_agent" --domain $domain \
    --count $robots --episodes 1000000 --id-prefix "host$k" --json >"$dir/host$k.out" 2>"$dir/host$k.log" &
  pids+=($!)
done
host_pid=("${pids[1]}" "${pids[2]}")

wait_for 30 "both agent hosts' robots did not reach the server" agents_are $((2 * robots))
wait_for 20 "the server counted no learning episodes" episodes_at_least $((2 * robots))
echo "both agent hosts learn: $(status_field agents) agents, $(status_field learn_episodes) learning episodes"

echo "cutting agent host 2's link for $cut_s s (lease $lease_s s)"
ip -n "$srv" link set "$tag-s2" down
sleep 1  # what was on the wire when the link went down has arrived
during=$(status_field learn_episodes)
sleep $((cut_s - 1))
after_cut=$(status_field learn_episodes)
agents_cut=$(status_field agents)
ip -n "$srv" link set "$tag-s2" up
echo "during the cut: learning episodes $during -> $after_cut, agents $agents_cut"
((after_cut >= during + robots)) || fail "agent host 1 did not go on while host 2 was cut off"
freed=yes
[[ $agents_cut == "$robots" ]] || freed=no

wait_for 30 "agent host 2's robots did not come back to the server" agents_are $((2 * robots))
kill -INT "${host_pid[0]}" && wait "${host_pid[0]}" || fail "agent host 1 did not stop cleanly"
sleep 0.5  # host 1's last reports have arrived
alone=$(status_field learn_episodes)
wait_for 30 "agent host 2 did not resume learning after the heal" episodes_at_least $((alone + robots))
echo "after the heal, host 2 alone: learning episodes $alone -> $(status_field learn_episodes)"
kill -INT "${host_pid[1]}" && wait "${host_pid[1]}" || fail "agent host 2 did not stop cleanly"
echo "agent host 1: $(tail -n 1 "$dir/host1.out" | cut -c1-120)"
echo "agent host 2: $(tail -n 1 "$dir/host2.out" | cut -c1-120)"
grep -q "CYCLONEDDS_URI" "$dir/qserver.log" || fail "the server did not use the given configuration"
[[ $freed == yes ]] || fail "the server kept agent host 2's stale agent records through the cut ($agents_cut agents, $robots expected)"
echo "three hosts over a bridge, one cut for $cut_s s and healed: ok"
