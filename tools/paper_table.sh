#!/usr/bin/env bash
# Runs every scene under scenes/paper/ (kinematic plant, no plots) and prints the README's
# table of the paper scenes as Markdown, from each run's metrics.json. Outputs go to a
# scratch directory that is removed afterwards.
#
# usage: tools/paper_table.sh [TESTBED]   (default: ./build/testbed)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
testbed=${1:-$root/build/testbed}
[[ -x $testbed ]] || { echo "paper_table: $testbed is not an executable (build first)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for f in "$root"/scenes/paper/*.yaml; do
  name=$(basename "$f" .yaml)
  # Exit 1 (a failed expectation or run) still leaves metrics.json to report.
  "$testbed" run -q --no-plots "$f" --out "$out/$name" >/dev/null || [[ -f $out/$name/metrics.json ]]
done
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
print("| scene | hit | min clearance (m) | reach (s) | path (m) | final error (m) | max input a / ω | admissible | Riccati failures |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for name in sorted(os.listdir(out)):
    m = json.load(open(os.path.join(out, name, "metrics.json")))
    hit = "yes (t=%.2f s)" % m["collisions"][0]["time"] if m["collision"] else "no"
    reach = "never" if m["reach_time"] is None else "%.2f" % m["reach_time"]
    clearance = "none" if m["min_clearance"] is None else "%.3f" % m["min_clearance"]
    print("| `%s` | %s | %s | %s | %.2f | %.3f | %.2f / %.2f | %s | %d |" % (
        name, hit, clearance, reach, m["path_length"], m["final_error"], m["max_abs_input"]["a"],
        m["max_abs_input"]["omega"], "yes" if m["admissible"] else "no", m["riccati_failures"]))
PY
