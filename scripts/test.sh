#!/usr/bin/env bash
# The README's test command: install dependencies, build (Release), run every test under CTest, then
# the sanitizer build of the suite and the fuzzers. The suite runs on the portable build (no
# ANNSPH_NATIVE: every hot kernel compiled per x86-64 level, the best one dispatched), the build a
# user or a package gets, so the tests that compare the levels run too.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DANNSPH_BUILD_TESTS=ON -DANNSPH_NATIVE=OFF
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 1500
# Then the suite again under ASan+UBSan (clang, build-asan/; the consumers and pipelines labels left
# out) and every fuzz target for FUZZ_SECONDS (60) each (scripts/fuzz-and-sanitize.sh).
# ANNSPH_SANITIZE=0 skips that part (developers iterating; CI runs it).
if [ "${ANNSPH_SANITIZE:-1}" != 0 ]; then bash scripts/fuzz-and-sanitize.sh; fi
