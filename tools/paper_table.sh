#!/usr/bin/env bash
# Runs every scene under scenes/paper/ (no plots) and prints a table of the paper scenes
# as Markdown, from the runs' metrics.json (and comparison.json): by default the kinematic
# plant's table (docs/paper.md); with --compare, both plants side by side
# (docs/dynamic-plant.md, `testbed compare`). Outputs go to a scratch directory that is
# removed afterwards.
#
# usage: tools/paper_table.sh [--compare] [TESTBED]   (default: ./build/testbed)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
compare=0
if [[ ${1:-} == --compare ]]; then compare=1; shift; fi
testbed=${1:-$root/build/testbed}
[[ -x $testbed ]] || { echo "paper_table: $testbed is not an executable (build first)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for f in "$root"/scenes/paper/*.yaml; do
  name=$(basename "$f" .yaml)
  # Exit 1 (a numerical failure) still leaves metrics.json to report.
  if ((compare)); then
    "$testbed" compare -q --no-plots "$f" --out "$out/$name" >/dev/null || [[ -f $out/$name/comparison.json ]]
  else
    "$testbed" run -q --no-plots "$f" --out "$out/$name" >/dev/null || [[ -f $out/$name/metrics.json ]]
  fi
done
if ((compare)); then
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
def runs(m, final):
    hit = "yes (t=%.2f s)" % m["collisions"][0]["time"] if m["collision"] else "no"
    reach = "never" if m["reach_time"] is None else "%.2f" % m["reach_time"]
    text = "%s / %s / %.2f" % (hit, reach, m["path_length"])
    return text + (" / %.3f" % m["final_error"] if final else "")
print("| scene | kinematic: hit / reach (s) / path (m) | dynamic: hit / reach (s) / path (m) / final error (m) | deviation max / RMS (m) | max tilt (rad) |")
print("| --- | --- | --- | --- | --- |")
for name in sorted(os.listdir(out)):
    k = json.load(open(os.path.join(out, name, "kinematic", "metrics.json")))
    d = json.load(open(os.path.join(out, name, "dynamic", "metrics.json")))
    c = json.load(open(os.path.join(out, name, "comparison.json")))
    dev = c["position_deviation"]
    print("| `%s` | %s | %s | %.2f / %.2f | %.2f |" % (name, runs(k, False), runs(d, True), dev["max"], dev["rms"], d["max_tilt"]))
PY
exit 0
fi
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
