#!/usr/bin/env bash
# Regenerates the studies committed under docs/studies/ from the sweep files under
# scenes/sweeps/: each sweep runs into out/studies/<name> (resumed if it was stopped; a
# finished one is only summarised again), and its summary.json, printed summary and PNG
# figures are copied to docs/studies/<study>/. The raw results.csv stays in out/.
#
# usage: tools/studies.sh [paper-grid|paper-grid-point|random-methods|random-methods-dynamic|random-noise|random-latency|random-blind|all] [-j N]
#   paper-grid              the ppf cost over the paper's open choices, 5 scenarios
#   paper-grid-point        the same as a point robot (5 cm body and obstacle), seeing and blind
#   random-methods          5 methods on 1,000 random scenarios, kinematic plant
#   random-methods-dynamic  the first 200 of them on the dynamic plant
#   random-noise            the 1,000 against obstacle-position noise (5 values of sigma)
#   random-latency          the 1,000 against obstacle-measurement latency (5 values)
#   random-blind            the 1,000 with no obstacle ever shown (the control experiment)
# Needs ./build/testbed (tools/setup.sh). Timings on this 2-core machine: docs/studies.md. After a
# sweep file changes, remove its out/studies/<name>: --resume refuses another sweep's results.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
study=all jobs=()
while (($#)); do
  case $1 in
    -j) jobs=(-j "$2"); shift ;;
    paper-grid | paper-grid-point | random-methods | random-methods-dynamic | random-noise | random-latency | random-blind | all) study=$1 ;;
    -h | --help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "studies: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
testbed=$root/build/testbed
[ -x "$testbed" ] || { echo "studies: $testbed is missing: run tools/setup.sh first" >&2; exit 2; }

# run SWEEP_FILE DOCS_DIR
run() {
  local name
  name=$(basename "$1" .yaml)
  local out=out/studies/$name
  echo "== $name" >&2
  mkdir -p out/studies
  "$testbed" sweep run "$1" --out "$out" --resume "${jobs[@]}"
  mkdir -p "$2"
  # The table without the run's wall time: the same bytes for the same results.
  "$testbed" sweep summary "$out" --no-plots >"$2/summary.txt"
  cp "$out/summary.json" "$2/summary.json"
  cp "$out"/plots/*.png "$2/"
}

if [ "$study" = paper-grid ] || [ "$study" = all ]; then
  for scenario in constant-velocity constant-acceleration circular fixed-near-goal fixed-near-start; do
    run "scenes/sweeps/paper-$scenario-ppf-grid.yaml" "docs/studies/paper-grid/$scenario"
  done
fi
if [ "$study" = paper-grid-point ] || [ "$study" = all ]; then
  for scenario in constant-velocity constant-acceleration circular fixed-near-goal fixed-near-start; do
    run "scenes/sweeps/paper-$scenario-ppf-point-grid.yaml" "docs/studies/paper-grid-point/$scenario"
  done
fi
if [ "$study" = random-methods ] || [ "$study" = all ]; then
  run scenes/sweeps/random-methods.yaml docs/studies/random-methods
fi
if [ "$study" = random-methods-dynamic ] || [ "$study" = all ]; then
  run scenes/sweeps/random-methods-dynamic.yaml docs/studies/random-methods-dynamic
fi
for sensing in random-noise random-latency random-blind; do
  if [ "$study" = $sensing ] || [ "$study" = all ]; then
    run scenes/sweeps/$sensing.yaml docs/studies/$sensing
  fi
done
