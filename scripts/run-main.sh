#!/usr/bin/env bash
# The README's main job: install dependencies, build, run the default pipeline.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DANNSPH_BUILD_TESTS=ON -DANNSPH_NATIVE=ON
cmake --build build -j"$(nproc)"
make -j"$(nproc)" -C pipelines PRESET="${PRESET:-default}" all
