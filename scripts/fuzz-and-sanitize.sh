#!/usr/bin/env bash
# Second build (build-asan/, clang) with AddressSanitizer + UndefinedBehaviorSanitizer and
# libFuzzer coverage: runs the whole test suite under the sanitizers, then each fuzz target for
# FUZZ_SECONDS (default 60) from its kept corpus. A crashing input is written to
# tests/fuzz/corpus/NAME/ (commit it: it becomes a regression case replayed by ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
FUZZ_SECONDS="${FUZZ_SECONDS:-60}"
JOBS="$(nproc)"
SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -fsanitize=fuzzer-no-link"
CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DANNSPH_BUILD_TESTS=ON \
  -DANNSPH_BUILD_BENCH=OFF -DANNSPH_FUZZ=ON -DCMAKE_C_FLAGS="$SAN" -DCMAKE_CXX_FLAGS="$SAN" \
  -DCMAKE_EXE_LINKER_FLAGS="$SAN" ${CCACHE:+-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache}
cmake --build build-asan -j"$JOBS"

# MPI and LAMMPS keep allocations to process exit by design: leaks are not findings here.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-asan --output-on-failure -j"$JOBS" --timeout 3000

status=0
for exe in build-asan/bin/fuzz_*; do
  name="${exe##*/fuzz_}"
  [ "$name" = "${name#replay_}" ] || continue
  seeds="tests/fuzz/corpus/$name"
  work="build-asan/fuzz-corpus/$name"
  mkdir -p "$work"
  echo "fuzz: $name for ${FUZZ_SECONDS} s"
  if ! "$exe" -max_total_time="$FUZZ_SECONDS" -max_len=65536 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$seeds/crash-" "$work" "$seeds" > "build-asan/fuzz-$name.log" 2>&1; then
    echo "fuzz: $name FOUND A FAILURE (input kept in $seeds/, log build-asan/fuzz-$name.log)" >&2
    tail -n 40 "build-asan/fuzz-$name.log" >&2
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "build-asan/fuzz-$name.log" | tail -n 2 || true
done
exit $status
