#!/usr/bin/env bash
# Throughput of the EOS through each door on the same 10^6 states of one EOS file: C++ batched
# (eos-bench --eos), the C interface (eos-capi-bench), the Python module (bench_eos.py). Prints the
# figures; with --record FILE appends them with machine and commit (bench/results/).
#   bash eos/bench/bindings_bench.sh [--build build] [--eos FILE] [--n N] [--record FILE]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=build eos=pipelines/eos/Cu.EOS.ANNp n=1000000 record=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --eos) eos=$2; shift 2 ;;
    --n) n=$2; shift 2 ;;
    --record) record=$2; shift 2 ;;
    *) echo "usage: $0 [--build DIR] [--eos FILE] [--n N] [--record FILE]" >&2; exit 2 ;;
  esac
done
out=$(
  "$build/bin/eos-bench" --eos "$eos" --n "$n"
  "$build/bin/eos-capi-bench" --eos "$eos" --n "$n"
  PYTHONPATH="$build/python" /usr/bin/python3 eos/python/bench_eos.py "$eos" "$n"
)
echo "$out"
if [ -n "$record" ]; then
  {
    echo "## $(date -u +%Y-%m-%dT%H:%M:%SZ) commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- eos || echo '+dirty') (bindings)"
    echo "machine: $(hostname), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
    echo "load average at the start (other jobs on the machine): $(cut -d" " -f1-3 /proc/loadavg)"
    echo "build: $(grep -m1 CMAKE_BUILD_TYPE:STRING "$build/CMakeCache.txt" | cut -d= -f2), ANNSPH_NATIVE=$(grep -m1 ANNSPH_NATIVE:BOOL "$build/CMakeCache.txt" | cut -d= -f2)"
    echo "$out"
    echo
  } >> "$record"
fi
