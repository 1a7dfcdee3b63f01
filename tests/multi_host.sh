#!/usr/bin/env bash
# tests/multi_host.sh: qserver on one "host" and sim_agent + qctl on another, each in a
# network namespace this test creates and joins with a veth pair; DDS configured from
# deploy/cyclonedds-hosts.xml exactly as README "Many hosts" says. Exit 77 (skipped) when
# network namespaces cannot be made here (not root, no iproute2).
set -u
bin=${1:?usage: multi_host.sh BIN_DIR SOURCE_DIR}
src=${2:?usage: multi_host.sh BIN_DIR SOURCE_DIR}
tag=vbrl$$
srv=$tag-srv agt=$tag-agt
dir=$(mktemp -d)
cleanup() {
  [[ -n ${server:-} ]] && kill -INT "$server" 2>/dev/null && wait "$server" 2>/dev/null
  ip netns del "$srv" 2>/dev/null
  ip netns del "$agt" 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
command -v ip >/dev/null && [[ $(id -u) -eq 0 ]] || { echo "skipped: needs root and iproute2"; exit 77; }
ip netns add "$srv" && ip netns add "$agt" || { echo "skipped: cannot create network namespaces"; exit 77; }
ip link add "$tag-s" type veth peer name "$tag-a" || exit 77
ip link set "$tag-s" netns "$srv" && ip link set "$tag-a" netns "$agt"
ip -n "$srv" addr add 10.231.7.1/24 dev "$tag-s" && ip -n "$srv" link set "$tag-s" up && ip -n "$srv" link set lo up
ip -n "$agt" addr add 10.231.7.2/24 dev "$tag-a" && ip -n "$agt" link set "$tag-a" up && ip -n "$agt" link set lo up

config() {  # interface -> a copy of the template for that host
  sed -e "s/@INTERFACE@/$1/" -e "s/@SERVER_ADDRESS@/10.231.7.1/" -e "s/@AGENT_ADDRESS@/10.231.7.2/" \
    "$src/deploy/cyclonedds-hosts.xml" >"$dir/$1.xml"
  echo "file://$dir/$1.xml"
}
srv_uri=$(config "$tag-s")
agt_uri=$(config "$tag-a")

ip netns exec "$srv" env CYCLONEDDS_URI="$srv_uri" "$bin/qserver" --domain 110 --store "$dir/vbrl.sqlite" >"$dir/qserver.log" 2>&1 &
server=$!
out=$(ip netns exec "$agt" env CYCLONEDDS_URI="$agt_uri" "$bin/sim_agent" --domain 110 --count 2 --episodes 100 --json | tail -n 1)
echo "sim_agent on the agent host: $out"
status=$(ip netns exec "$agt" env CYCLONEDDS_URI="$agt_uri" "$bin/qctl" --domain 110 status --json)
echo "qctl status from the agent host: ${status:0:200}"
grep -q '"episodes":100' <<<"$out" || { echo "FAIL: the agent did not finish 100 episodes"; cat "$dir/qserver.log"; exit 1; }
grep -q '"learn_episodes":100' <<<"$status" || { echo "FAIL: the server did not count 100 learning episodes"; exit 1; }
grep -q "CYCLONEDDS_URI" "$dir/qserver.log" || { echo "FAIL: the server did not use the given configuration"; exit 1; }
echo "multi-host run over veth between two namespaces: ok"
