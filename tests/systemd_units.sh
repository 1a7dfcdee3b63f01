#!/usr/bin/env bash
# tests/systemd_units.sh: deploy/systemd's units pass `systemd-analyze verify` (directives,
# specifiers, the executables they start), with the installed paths (/usr/local/bin,
# /etc/vbrl/vbrl.env) pointed at this build and the source tree's environment file.
# Exit 77 (skipped) where systemd-analyze is not installed.
set -u
bin=${1:?usage: systemd_units.sh BIN_DIR SOURCE_DIR}
src=${2:?usage: systemd_units.sh BIN_DIR SOURCE_DIR}
command -v systemd-analyze >/dev/null || { echo "skipped: no systemd-analyze"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for unit in vbrl-qserver.service vbrl-sim-agent@.service; do
  sed -e "s#/usr/local/bin/#$bin/#" -e "s#/etc/vbrl/vbrl.env#$src/deploy/systemd/vbrl.env#" \
    "$src/deploy/systemd/$unit" >"$dir/$unit"
done
ln -s vbrl-sim-agent@.service "$dir/vbrl-sim-agent@1.service"  # a template is verified as an instance
if ! out=$(systemd-analyze verify "$dir/vbrl-qserver.service" "$dir/vbrl-sim-agent@1.service" 2>&1); then
  echo "FAIL: systemd-analyze verify:"
  echo "$out"
  exit 1
fi
echo "deploy/systemd units verified: ok"
