#!/usr/bin/env bash
# Fuzzes the scene loader, the sweep loader and the reading of a sweep's results.csv (its
# check against sweep.json, the summary, the figure scripts) with libFuzzer under ASan and
# UBSan (clang), seeded from every scene under scenes/ (the sweep loader: from
# scenes/sweeps/; results: from running tests/fuzz/results-sweep.yaml). Builds ./build-fuzz
# (clang, -fsanitize=fuzzer,address,undefined).
#
# usage: tools/fuzz.sh [--ci] [-t SECONDS] [-j JOBS] [--target scene|sweep|results]
#   --ci        deterministic: -seed=1, a fixed number of inputs (-r, default 100000 for the
#               scene loader and a third of it for the sweep loader, whose inputs each load
#               a base scene, and for results) from the seed corpus alone, then every
#               committed reproducer in tests/fuzz/<target>-reproducers/ (the scene
#               loader's: tests/fuzz/reproducers/) once; exit 1 on any finding
#   -t SECONDS  otherwise: fuzz one target (--target, default scene) for this long
#               (default 3600), growing build-fuzz/corpus-<target>, each job's log in
#               build-fuzz/logs/<target>/fuzz-N.log
#   -r RUNS     with --ci: the number of inputs of the scene loader
#   -j JOBS     parallel fuzzing jobs (default 1)
# A finding is written to build-fuzz/findings/crash-*: copy it to the target's reproducer
# folder with the fix, so that CI replays it for ever.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
ci=0 seconds=3600 runs=100000 jobs=1 target=scene
while (($#)); do
  case $1 in
    --ci) ci=1 ;;
    -t) seconds=$2; shift ;;
    -r) runs=$2; shift ;;
    -j) jobs=$2; shift ;;
    --target) target=$2; shift ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fuzz: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (Debian: apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }

build=$root/build-fuzz
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DTESTBED_FUZZ=ON -DTESTBED_SANITIZE=address,undefined -DTESTBED_BUILD_TESTS=OFF -DTESTBED_BUILD_BENCH=OFF \
  -DTESTBED_BUILD_PYTHON=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target scene_loader_fuzz sweep_loader_fuzz results_summary_fuzz results_seeds

mkdir -p "$build/findings"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

# seeds TARGET DIR: copies (results: writes) the target's seed inputs into DIR.
seeds() {
  case $1 in
    sweep) find "$root/scenes/sweeps" -maxdepth 1 -name '*.yaml' -exec cp -n {} "$2/" \; ;;
    results) "$build/tests/fuzz/results_seeds" "$2" ;;
    *) find "$root/scenes" -name '*.yaml' -not -regex '.*/scenes/sweeps/[^/]*\.yaml' -exec cp -n {} "$2/" \; ;;
  esac
}
reproducer_dir() { if [ "$1" = scene ]; then echo "$root/tests/fuzz/reproducers"; else echo "$root/tests/fuzz/$1-reproducers"; fi; }
fuzzer_of() { if [ "$1" = results ]; then echo "$build/tests/fuzz/results_summary_fuzz"; else echo "$build/tests/fuzz/$1_loader_fuzz"; fi; }
max_len_of() { if [ "$1" = results ]; then echo 65536; else echo 4096; fi; }  # a results.csv is larger

if ((ci)); then
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' EXIT
  for t in scene sweep results; do
    fuzzer=$(fuzzer_of "$t")
    n=$runs
    [ "$t" != scene ] && n=$((runs / 3))
    mkdir -p "$scratch/$t"
    seeds "$t" "$scratch/$t"
    # A scratch corpus that starts as the seeds alone: the run is the same every time.
    "$fuzzer" -seed=1 -runs="$n" -dict="$root/tests/fuzz/yaml.dict" -max_len="$(max_len_of "$t")" -timeout=10 \
      -artifact_prefix="$build/findings/" "$scratch/$t"
    shopt -s nullglob
    reproducers=("$(reproducer_dir "$t")"/*)
    if ((${#reproducers[@]})); then "$fuzzer" -runs=1 "${reproducers[@]}"; fi
    echo "fuzz: $t, $n inputs and ${#reproducers[@]} reproducer(s), no finding"
  done
else
  case $target in scene | sweep | results) ;; *) echo "fuzz: --target is scene, sweep or results" >&2; exit 2 ;; esac
  corpus=$build/corpus-$target
  mkdir -p "$corpus"
  seeds "$target" "$corpus"
  # libFuzzer writes fuzz-N.log of each job into its working directory: one per target, so
  # that two targets fuzzed at once keep their own logs.
  logs=$build/logs/$target
  mkdir -p "$logs"
  echo "fuzz: $target, logs in $logs"
  cd "$logs"
  "$(fuzzer_of "$target")" -max_total_time="$seconds" -dict="$root/tests/fuzz/yaml.dict" \
    -jobs="$jobs" -workers="$jobs" -max_len="$(max_len_of "$target")" -timeout=10 \
    -artifact_prefix="$build/findings/" "$corpus"
fi
