#!/usr/bin/env bash
# The README's test command: install dependencies, build (Release), run every test under CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DANNSPH_BUILD_TESTS=ON -DANNSPH_NATIVE=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 1500
# The same suite under ASan+UBSan (clang, build-asan/), then every fuzz target for FUZZ_SECONDS.
bash scripts/fuzz-and-sanitize.sh
