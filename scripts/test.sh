#!/usr/bin/env bash
# The README's test command: install dependencies, build (Release), run every test under CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DANNSPH_BUILD_TESTS=ON -DANNSPH_NATIVE=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 1500
# Then, with ANNSPH_SANITIZE=1, the suite under ASan+UBSan (clang, build-asan/; the consumers and
# pipelines labels left out) and every fuzz target for FUZZ_SECONDS (60) each
# (scripts/fuzz-and-sanitize.sh). Opt-in until one cold run of it on the CI machine has been timed
# within CI's budget; the fuzz corpora are replayed by the suite above either way.
if [ "${ANNSPH_SANITIZE:-0}" = 1 ]; then bash scripts/fuzz-and-sanitize.sh; fi
