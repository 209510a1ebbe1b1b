#!/usr/bin/env bash
# Second build (build-asan/, clang) with AddressSanitizer + UndefinedBehaviorSanitizer and libFuzzer
# coverage: runs the test suite under the sanitizers (all but the tests listed in ASAN_EXCLUDE below),
# then each fuzz target for FUZZ_SECONDS (default 60) from its kept corpus, as many at a time as there
# are cores. A crashing input is written to tests/fuzz/corpus/NAME/ (commit it: it becomes a regression
# case replayed by ctest in every build). Prints the wall time of each phase.
#   SANITIZE_STEPS="build test fuzz" (default: all three) selects phases.
set -euo pipefail
cd "$(dirname "$0")/.."
FUZZ_SECONDS="${FUZZ_SECONDS:-60}"
# libFuzzer's mutations follow FUZZ_SEED, so a run repeats (up to how far its time lets it go).
FUZZ_SEED="${FUZZ_SEED:-1}"
STEPS="${SANITIZE_STEPS:-build test fuzz}"
JOBS="$(nproc)"
SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -fsanitize=fuzzer-no-link"
# MPI and LAMMPS keep allocations to process exit by design: leaks are not findings here. Set before
# the build too: gtest_discover_tests runs each test executable to list its tests.
# allocator_may_return_null: a C library (libhdf5 on a hostile file's sizes) gets NULL from malloc as it would
# in production and reports the failure; operator new still aborts on an impossible size, so our own
# unbounded allocations are still found.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
phase_start=0
phase() { phase_start=$(date +%s); echo "sanitize: $1 ($(date -u +%H:%M:%S) UTC, load $(cut -d' ' -f1 /proc/loadavg))"; }
phase_end() { echo "sanitize: $1 took $(( $(date +%s) - phase_start )) s"; }

# The C and C++ code only: the Fortran module and the Python module (an uninstrumented interpreter
# would need libasan preloaded) are left out, and with them nothing of ours goes unchecked (both
# wrap the C interface, which the C API tests cover). -O1 and line tables: sanitizer reports with
# file:line, at a fraction of -O2 -g's build time.
if [[ " $STEPS " == *" build "* ]]; then
  phase build
  mkdir -p build-asan
  CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Sanitize -DANNSPH_BUILD_TESTS=ON \
    -DANNSPH_BUILD_BENCH=OFF -DANNSPH_FUZZ=ON -DANNSPH_FORTRAN=OFF -DANNSPH_PYTHON=OFF \
    -DCMAKE_C_FLAGS_SANITIZE="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -gline-tables-only" \
    -DCMAKE_C_FLAGS="$SAN" -DCMAKE_CXX_FLAGS="$SAN" -DCMAKE_EXE_LINKER_FLAGS="$SAN" -DCMAKE_SHARED_LINKER_FLAGS="$SAN" \
    ${CCACHE:+-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache} > build-asan/configure.log
  cmake --build build-asan -j"$JOBS"
  phase_end build
fi


# Left out under the sanitizers (they run in the normal suite): the consumers (they install the
# tree and build outside projects against it with uninstrumented flags) and the pipelines
# (the quick end-to-end chain: MD, training and shots, far beyond CI's time at sanitizer speed; its
# tools' parsers and kernels are in the suite and the fuzzers), and the training-accuracy tests, whose
# training stops at a wall-clock budget (max_seconds) that sanitizer speed does not fit.
ASAN_EXCLUDE_LABELS="consumers|pipelines"
ASAN_EXCLUDE_TESTS='^(EosTrain|EosTrainOptimisers)\.'

if [[ " $STEPS " == *" test "* ]]; then
  phase test
  ctest --test-dir build-asan --output-on-failure -j"$JOBS" --timeout 1500 -LE "$ASAN_EXCLUDE_LABELS" -E "$ASAN_EXCLUDE_TESTS"
  phase_end test
fi

# libhdf5 asks malloc for what a damaged size field says (gigabytes) before it can check that size
# against the file: virtual memory, not a failure (production overcommits, and the read that follows
# fails with an error). libFuzzer would report any single malloc above rss_limit_mb; the resident
# limit (rss_limit_mb) still bounds what an input really uses.
MALLOC_LIMIT_MB=65536
status=0
if [[ " $STEPS " == *" fuzz "* ]]; then
  phase "fuzz ($FUZZ_SECONDS s per target, $JOBS at a time)"
  fuzz_one() {
    local exe="$1" name="${1##*/fuzz_}"
    local seeds="tests/fuzz/corpus/$name" work="build-asan/fuzz-corpus/$name"
    mkdir -p "$work"
    if "$exe" -seed="$FUZZ_SEED" -max_total_time="$FUZZ_SECONDS" -max_len=131072 -rss_limit_mb=2048 \
         -malloc_limit_mb="$MALLOC_LIMIT_MB" -print_final_stats=1 \
         -artifact_prefix="$seeds/" "$work" "$seeds" > "build-asan/fuzz-$name.log" 2>&1; then
      echo "fuzz: $name: no finding, $(grep -E '^stat::number_of_executed_units' "build-asan/fuzz-$name.log" | awk '{print $2}') runs"
    else
      echo "fuzz: $name FOUND A FAILURE (input kept in $seeds/, log build-asan/fuzz-$name.log)" >&2
      tail -n 40 "build-asan/fuzz-$name.log" >&2
      return 1
    fi
  }
  export -f fuzz_one
  export FUZZ_SECONDS FUZZ_SEED MALLOC_LIMIT_MB
  ls build-asan/bin/fuzz_* | grep -v '/fuzz_replay_' | xargs -P "$JOBS" -I{} bash -c 'fuzz_one {}' || status=1
  phase_end fuzz
fi
exit $status
