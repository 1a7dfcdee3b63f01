#!/usr/bin/env bash
# deploy/fuzz.sh [SECONDS]: builds the libFuzzer targets of tests/fuzz with clang (option
# VBRL_FUZZ: AddressSanitizer and UBSan, asserts on) in build-fuzz/, then runs each for SECONDS
# (default 60), one after the other, on its corpus build-fuzz/corpus/<target>/ (kept between
# runs, the store reader's seeded by store_seeds). Prints one line per target: runs, coverage
# (edges, features), corpus size, crashes; a crash's input is kept in build-fuzz/crashes/<target>/
# (replay it: build-fuzz/bin/<target> FILE). Exits 1 when any target crashed. deploy/test.sh
# runs it for 10 s each.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
[[ $seconds =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: SECONDS must be a positive integer, not '$seconds'" >&2; exit 2; }
targets=(fuzz_report_sequence fuzz_store_reader fuzz_control_request fuzz_motor_line)
declare -A max_len=([fuzz_motor_line]=64)  # the others: libFuzzer's default (4096, or the largest seed)

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DVBRL_FUZZ=ON -DVBRL_TESTS=OFF -DVBRL_TOOLS=OFF -DVBRL_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
build_targets=()
for t in "${targets[@]}" store_seeds; do build_targets+=(--target "$t"); done
if ! cmake --build build-fuzz -j"$(nproc)" "${build_targets[@]}" >build-fuzz/build.log 2>&1; then
  tail -n 60 build-fuzz/build.log >&2
  echo "fuzz.sh: build failed (full log: build-fuzz/build.log)" >&2
  exit 1
fi

store_corpus=build-fuzz/corpus/fuzz_store_reader
if [[ -z $(ls -A "$store_corpus" 2>/dev/null) ]]; then build-fuzz/bin/store_seeds "$store_corpus"; fi

# The store reader writes every input as a file: in memory when /dev/shm is there.
[[ -d /dev/shm && -w /dev/shm ]] && export TMPDIR=/dev/shm
failed=0
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/crashes/$t"
  log=build-fuzz/$t.log
  options=(-max_total_time="$seconds" -timeout=10 -print_final_stats=1 -artifact_prefix="build-fuzz/crashes/$t/")
  [[ -n ${max_len[$t]:-} ]] && options+=(-max_len="${max_len[$t]}")
  rc=0
  "build-fuzz/bin/$t" "${options[@]}" "build-fuzz/corpus/$t" >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -n 1 | cut -d' ' -f2)
  corpus=$(find "build-fuzz/corpus/$t" -type f | wc -l)
  crash=$(grep -o "build-fuzz/crashes/$t/[a-z]*-[0-9a-f]*" "$log" | tail -n 1 || true)
  crashes=0
  if ((rc != 0)); then crashes=1; failed=1; fi
  printf '%-22s %4s s  runs %-9s cov %-5s ft %-6s corpus %-5s crashes %s%s\n' "$t" "$seconds" "${runs:-?}" "${cov:-?}" \
    "${ft:-?}" "$corpus" "$crashes" "${crash:+ ($crash, log $log)}"
done
exit "$failed"
