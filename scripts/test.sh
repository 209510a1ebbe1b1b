#!/usr/bin/env bash
# The README's test command: install dependencies, build (Release), run every test under CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DANNSPH_BUILD_TESTS=ON -DANNSPH_NATIVE=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 1500
# The same suite under ASan+UBSan (clang, build-asan/), then every fuzz target for FUZZ_SECONDS: opt-in
# (ANNSPH_SANITIZE=1) until its run time on the CI machine is measured; the fuzz corpora are replayed
# by the normal suite above.
if [ "${ANNSPH_SANITIZE:-0}" = 1 ]; then bash scripts/fuzz-and-sanitize.sh; fi
