#!/usr/bin/env bash
# tests/package.sh: the .deb (cmake/vbrl_package.cmake) built by CPack from this build, installed
# on this machine with apt-get (every dependency is already here, so no network), used from its
# installed paths and removed again:
#   - the package holds the binaries in /usr/bin, the DDS configurations and systemd units in
#     /usr/share/vbrl (units starting /usr/bin's binaries), the docs in /usr/share/doc/vbrl, and
#     its Depends name Debian 12's runtime libraries (libddsc0debian, libopencv-*, libspdlog1.10-fmt9,
#     libsqlite3-0);
#   - /usr/bin/qserver and /usr/bin/sim_agent, started outside the source tree with
#     CYCLONEDDS_URI unset (so on the compiled-in loopback configuration), learn on DDS domain
#     130: /usr/bin/qctl status counts the agent's episodes, /usr/bin/qexport exports the store,
#     and /usr/bin/vbrl_dashboard (when built) serves its page from /usr/share/vbrl/dashboard
#     on port 4300;
#   - after `apt-get remove` the package and its files are gone.
# The package is removed on every exit path once installed (trap). Runs one at a time on a
# machine (a lock file). Exit 77 (skipped) without root, apt-get or cpack, or when a vbrl
# package is already installed here (this test would remove it).
set -u
build=${1:?usage: package.sh BUILD_DIR SOURCE_DIR}
src=${2:?usage: package.sh BUILD_DIR SOURCE_DIR}
domain=130
episodes=120
[[ $(id -u) -eq 0 ]] || { echo "skipped: installing a package needs root"; exit 77; }
for tool in cpack apt-get dpkg dpkg-deb dpkg-shlibdeps flock curl; do
  command -v "$tool" >/dev/null || { echo "skipped: no $tool"; exit 77; }
done
exec 9>/run/lock/vbrl-package-test.lock
flock -w 300 9 || { echo "FAIL: another package test held /run/lock/vbrl-package-test.lock for 300 s"; exit 1; }

installed() { [[ $(dpkg-query -W -f='${db:Status-Status}' vbrl 2>/dev/null) == installed ]]; }
if installed; then
  echo "skipped: a vbrl package is installed on this machine; this test would replace and remove it"
  exit 77
fi

dir=$(mktemp -d)
pids=()
ours=0  # 1 once apt-get may have installed the package
cleanup() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null && wait "$pid" 2>/dev/null; done
  if ((ours)) && installed; then
    echo "removing the vbrl package this test installed"
    apt-get -o DPkg::Lock::Timeout=120 remove -y vbrl >"$dir/cleanup-remove.log" 2>&1 || dpkg -r vbrl
  fi
  rm -rf "$dir"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for f in "$dir"/*.log; do [[ -f $f ]] && { echo "--- $f"; tail -n 25 "$f"; }; done
  exit 1
}

# ---- build the package -------------------------------------------------------------------
cpack -G DEB -B "$dir/cpack" --config "$build/CPackConfig.cmake" >"$dir/cpack.log" 2>&1 ||
  fail "cpack -G DEB failed (is the whole build up to date? cmake --build $build)"
debs=("$dir"/cpack/vbrl_*.deb)
[[ ${#debs[@]} -eq 1 && -f ${debs[0]} ]] || fail "cpack wrote no single vbrl_*.deb: $(ls "$dir/cpack")"
deb=${debs[0]}
echo "package: $(basename "$deb"), $(stat -c %s "$deb") bytes"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for dep in libddsc0debian libopencv-core406 libopencv-imgproc406 libspdlog1.10 libsqlite3-0 libstdc++6; do
  [[ ", $depends" == *", $dep"* ]] || fail "Depends lacks $dep: $depends"  # shlibdeps names libspdlog1.10-fmt9, which libspdlog1.10 provides
done
dpkg-deb -c "$deb" | awk '{print $NF}' >"$dir/contents.txt"
binaries=(qserver qctl qexport qrefine sim_agent real_agent robot_emulator referee vbrl_calibrate learning_curve)
dashboard=0
[[ -x $build/bin/vbrl_dashboard ]] && dashboard=1 && binaries+=(vbrl_dashboard)
expected=(./usr/share/vbrl/cyclonedds-loopback.xml ./usr/share/vbrl/cyclonedds-hosts.xml
  ./usr/share/vbrl/systemd/vbrl-qserver.service ./usr/share/vbrl/systemd/vbrl-sim-agent@.service
  ./usr/share/vbrl/systemd/vbrl.env ./usr/share/doc/vbrl/README.md ./usr/share/doc/vbrl/PROTOCOL.md)
for b in "${binaries[@]}"; do expected+=("./usr/bin/$b"); done
((dashboard)) && expected+=(./usr/share/vbrl/dashboard/index.html)
for f in "${expected[@]}"; do grep -qxF "$f" "$dir/contents.txt" || fail "the package lacks $f"; done

# ---- install it ----------------------------------------------------------------------------
ours=1
apt-get -o DPkg::Lock::Timeout=120 install -y --no-install-recommends "$deb" >"$dir/install.log" 2>&1 ||
  fail "apt-get install $deb failed"
installed || fail "dpkg does not list vbrl as installed after apt-get install"
for b in "${binaries[@]}"; do
  [[ -x /usr/bin/$b ]] || fail "/usr/bin/$b is not installed"
  if grep -q "not found" <<<"$(ldd "/usr/bin/$b")"; then fail "/usr/bin/$b misses libraries: $(ldd "/usr/bin/$b" | grep 'not found')"; fi
done
grep -qx "ExecStart=/usr/bin/qserver .*" /usr/share/vbrl/systemd/vbrl-qserver.service ||
  fail "the installed qserver unit does not start /usr/bin/qserver: $(grep ExecStart /usr/share/vbrl/systemd/vbrl-qserver.service)"

# ---- learn with the installed binaries, away from the source tree -----------------------------
mkdir -p "$dir/run" && cd "$dir/run" || fail "cannot enter $dir/run"
unset CYCLONEDDS_URI  # the binaries' compiled-in loopback configuration
/usr/bin/qserver --domain "$domain" --store "$dir/run/vbrl.sqlite" --progress 1 >"$dir/qserver.log" 2>&1 &
pids+=($!)
/usr/bin/sim_agent --domain "$domain" --count 2 --episodes "$episodes" --seed 7 --json >"$dir/sim_agent.log" 2>&1 ||
  fail "/usr/bin/sim_agent failed"
/usr/bin/qctl --domain "$domain" status --json >"$dir/status.log" 2>&1 || fail "/usr/bin/qctl status failed"
# The top-level count: the last "learn_episodes" of the reply (keys in order; "bodies" holds per-body ones).
counted=$(grep -o '"learn_episodes":[0-9]*' "$dir/status.log" | tail -n 1 | cut -d: -f2)
[[ $counted == "$episodes" ]] || fail "the server counted ${counted:-no} learning episodes, not $episodes: $(cat "$dir/status.log")"
if ((dashboard)); then  # the installed dashboard serves the installed page (port 4300)
  /usr/bin/vbrl_dashboard --domain "$domain" --port 4300 >"$dir/dashboard.log" 2>&1 &
  pids+=($!)
  page=""
  for _ in $(seq 50); do page=$(curl -sf http://127.0.0.1:4300/ 2>/dev/null) && break; sleep 0.2; done
  [[ $page == *"<html"* ]] || fail "/usr/bin/vbrl_dashboard did not serve its page from /usr/share/vbrl/dashboard"
  grep -q "/usr/share/vbrl/dashboard" "$dir/dashboard.log" || fail "vbrl_dashboard did not take the installed page"
  kill -INT "${pids[1]}" && wait "${pids[1]}"
fi
kill -INT "${pids[0]}" && wait "${pids[0]}" || fail "/usr/bin/qserver did not stop cleanly on SIGINT"
pids=()
/usr/bin/qexport --store "$dir/run/vbrl.sqlite" --out "$dir/run/csv" >"$dir/qexport.log" 2>&1 || fail "/usr/bin/qexport failed"
[[ $(wc -l <"$dir/run/csv/curve.csv") -eq $((episodes + 1)) ]] || fail "curve.csv has not $episodes rows"
echo "installed binaries learned: the server counted $counted learning episodes on DDS domain $domain"
cd / || exit 1

# ---- remove it -----------------------------------------------------------------------------
apt-get -o DPkg::Lock::Timeout=120 remove -y vbrl >"$dir/remove.log" 2>&1 || fail "apt-get remove vbrl failed"
installed && fail "vbrl is still installed after apt-get remove"
ours=0
for f in "${expected[@]}"; do [[ ! -e ${f#.} ]] || fail "${f#.} is left after apt-get remove"; done
for d in /usr/share/vbrl /usr/share/doc/vbrl; do [[ ! -e $d ]] || fail "$d is left after apt-get remove: $(ls -A "$d")"; done
echo "package built, installed, used and removed: ok"
