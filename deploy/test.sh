#!/usr/bin/env bash
# deploy/test.sh: set up if needed, then run every test (ctest: unit tests, vision agreement,
# determinism, and the end-to-end tests that start real qserver/sim_agent processes, each on
# its own DDS domain with the loopback-only configuration), then a short run of every fuzz target.
set -euo pipefail
cd "$(dirname "$0")/.."
deploy/setup.sh
unset CYCLONEDDS_URI  # tests use the loopback-only default configuration
ctest --test-dir build --output-on-failure -j2 "$@"
deploy/fuzz.sh 10  # each libFuzzer target for 10 s (clang build in build-fuzz/)
