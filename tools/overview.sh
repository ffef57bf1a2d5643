#!/usr/bin/env bash
# Draws docs/images/overview.png, the README's picture: the route figure of the paper's
# constant-velocity scene with the ppf cost alone and inside the CBF safety filter
# (`testbed overlay` of the two runs), beside a top-down video frame of each run at the
# instant the unfiltered robot first touches the obstacle.
#   bash tools/overview.sh [OUT.png]     (default docs/images/overview.png)
# Needs ./build/testbed built with rendering (tools/setup.sh) and ffmpeg. Work files go
# to a temporary directory that is removed at the end.
set -euo pipefail

if [ "${1:-}" = "-h" ] || [ "${1:-}" = "--help" ]; then
  sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
[ $# -le 1 ] || { echo "overview.sh: at most one argument, the output PNG (see --help)" >&2; exit 2; }

repo=$(cd "$(dirname "$0")/.." && pwd)
testbed=${TESTBED:-$repo/build/testbed}
out=${1:-$repo/docs/images/overview.png}
[ -x "$testbed" ] || { echo "overview.sh: no testbed at $testbed (run tools/setup.sh or set TESTBED)" >&2; exit 2; }
command -v ffmpeg >/dev/null || { echo "overview.sh: ffmpeg is not installed" >&2; exit 2; }
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
[ -r "$font" ] || { echo "overview.sh: $font is missing (fonts-dejavu-core)" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Every frame is kept so that the one at the first contact can be picked.
for method in ppf ppf-cbf; do
  "$testbed" run "$repo/scenes/paper/constant-velocity-$method.yaml" --out "$work/$method" \
    --render --set output.render.fps=30 --set output.render.frames=all --set output.render.video=false --quiet
done
"$testbed" overlay "$work/ppf" "$work/ppf-cbf" --out "$work/overlay" --quiet

# The unfiltered run's first contact time (metrics.json) gives the frame: k = round(t · 30 fps).
contact=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["collisions"][0]["time"])' \
  "$work/ppf/metrics.json")
frame=$(python3 -c 'import sys; print("frame_%06d.png" % round(float(sys.argv[1]) * float(sys.argv[2])))' \
  "$contact" 30)
echo "overview.sh: frames at t = $contact s ($frame)"

label() {  # label IN TEXT OUT: the text in the frame's bottom-right corner
  ffmpeg -hide_banner -loglevel error -y -i "$1" -vf \
    "scale=640:-2,drawtext=fontfile=$font:text='$2':fontsize=20:fontcolor=white:box=1:boxcolor=black@0.6:boxborderw=6:x=w-tw-12:y=h-th-12" \
    "$3"
}
label "$work/ppf/frames/$frame" "ppf alone, in contact" "$work/a.png"
label "$work/ppf-cbf/frames/$frame" "ppf inside the CBF filter" "$work/b.png"

mkdir -p "$(dirname "$out")"
ffmpeg -hide_banner -loglevel error -y -i "$work/overlay/route.png" -i "$work/a.png" -i "$work/b.png" \
  -filter_complex "[1][2]vstack[r];[0]scale=-2:720[l];[l][r]hstack" -frames:v 1 "$out"
echo "overview.sh: wrote $out"
