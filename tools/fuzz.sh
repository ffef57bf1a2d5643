#!/usr/bin/env bash
# Fuzzes the scene loader with libFuzzer under ASan and UBSan (clang), seeded from every
# scene under scenes/. Builds ./build-fuzz (clang, -fsanitize=fuzzer,address,undefined).
#
# usage: tools/fuzz.sh [--ci] [-t SECONDS] [-j JOBS]
#   --ci        deterministic: -seed=1, a fixed number of runs (-r, default 100000, about a
#               minute here) from the seed corpus alone, then every committed reproducer in
#               tests/fuzz/reproducers/ once; exit 1 on any finding
#   -t SECONDS  otherwise: fuzz for this long (default 3600), growing build-fuzz/corpus
#   -r RUNS     with --ci: the number of inputs
#   -j JOBS     parallel fuzzing jobs (default 1)
# A finding is written to build-fuzz/findings/crash-*: copy it to tests/fuzz/reproducers/
# with the fix, so that CI replays it for ever.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
ci=0 seconds=3600 runs=100000 jobs=1
while (($#)); do
  case $1 in
    --ci) ci=1 ;;
    -t) seconds=$2; shift ;;
    -r) runs=$2; shift ;;
    -j) jobs=$2; shift ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fuzz: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (Debian: apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }

build=$root/build-fuzz
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DTESTBED_FUZZ=ON -DTESTBED_SANITIZE=address,undefined -DTESTBED_BUILD_TESTS=OFF -DTESTBED_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target scene_loader_fuzz
fuzzer=$build/tests/fuzz/scene_loader_fuzz

mkdir -p "$build/findings"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
if ((ci)); then
  seeds=$(mktemp -d)
  trap 'rm -rf "$seeds"' EXIT
  find "$root/scenes" -name '*.yaml' -exec cp {} "$seeds/" \;
  # A scratch corpus that starts as the seeds alone: the run is the same every time.
  "$fuzzer" -seed=1 -runs="$runs" -dict="$root/tests/fuzz/yaml.dict" -max_len=4096 -timeout=10 -artifact_prefix="$build/findings/" "$seeds"
  shopt -s nullglob
  reproducers=("$root"/tests/fuzz/reproducers/*)
  if ((${#reproducers[@]})); then "$fuzzer" -runs=1 "${reproducers[@]}"; fi
  echo "fuzz: $runs inputs and ${#reproducers[@]} reproducer(s), no finding"
else
  mkdir -p "$build/corpus"
  find "$root/scenes" -name '*.yaml' -exec cp -n {} "$build/corpus/" \;
  "$fuzzer" -max_total_time="$seconds" -dict="$root/tests/fuzz/yaml.dict" -jobs="$jobs" -workers="$jobs" -max_len=4096 -timeout=10 \
    -artifact_prefix="$build/findings/" "$build/corpus"
fi
