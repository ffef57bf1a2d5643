#!/usr/bin/env bash
# Same outputs, checked: builds BASE_REV in a git worktree and compares, on this machine,
# every file that `testbed run --render` (on both plants) and `testbed compare` write for
# every scene under scenes/, between BASE_REV's build and the working tree's build/.
# A metrics.json or comparison.json line holding "scene_hash" may differ (the hash is of
# the effective scene since 4bff60d's successor); any other difference is reported.
#
# usage: tools/output_manifest.sh [-j JOBS] [-k] [-s SCENE_GLOB] BASE_REV
#   -j JOBS   runs in parallel (default: the number of CPUs)
#   -k        keep the output trees (printed at the end) instead of deleting them
#   -s GLOB   only scenes whose path under scenes/ matches GLOB (e.g. 'paper/*')
# Exit status: 0 same outputs, 1 outputs differ, 2 bad usage or a build failed.
set -euo pipefail

usage() { sed -n '8,12p' "$0" | sed 's/^# \{0,1\}//'; }
jobs=$(nproc)
keep=0
glob='*'
while getopts "j:ks:h" opt; do
  case $opt in
    j) jobs=$OPTARG ;;
    k) keep=1 ;;
    s) glob=$OPTARG ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if [[ $# -ne 1 ]]; then usage >&2; exit 2; fi
if ! [[ $jobs =~ ^[1-9][0-9]*$ ]]; then echo "output_manifest: -j needs a positive integer" >&2; exit 2; fi

root=$(cd "$(dirname "$0")/.." && pwd)
base=$(git -C "$root" rev-parse --verify --quiet "$1^{commit}") ||
  { echo "output_manifest: '$1' is not a commit" >&2; exit 2; }
cache=${TMPDIR:-/tmp}/testbed-output-manifest
tree=$cache/worktree-$base
mkdir -p "$cache"

# BASE_REV's build, kept between invocations (keyed by its commit).
if [[ ! -x $tree/build/testbed ]]; then
  echo "output_manifest: building $base in $tree"
  git -C "$root" worktree remove --force "$tree" 2>/dev/null || rm -rf "$tree"
  git -C "$root" worktree add --detach "$tree" "$base" >/dev/null
  cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release -DTESTBED_BUILD_TESTS=OFF \
    -DTESTBED_BUILD_BENCH=OFF >/dev/null || { echo "output_manifest: configuring $base failed" >&2; exit 2; }
  cmake --build "$tree/build" -j"$jobs" --target testbed >/dev/null ||
    { echo "output_manifest: building $base failed" >&2; exit 2; }
fi
echo "output_manifest: building the working tree"
cmake --build "$root/build" -j"$jobs" --target testbed >/dev/null ||
  { echo "output_manifest: building the working tree failed (bash tools/setup.sh first?)" >&2; exit 2; }

out=$(mktemp -d "$cache/outputs.XXXXXX")
cleanup() { if ((keep == 0)); then rm -rf "$out"; fi; }
trap cleanup EXIT

# One job: "BUILD_LABEL BINARY SCENE KIND", KIND = kinematic | dynamic | compare.
run_one() {
  local label=$1 bin=$2 scene=$3 kind=$4 rel dir
  rel=${scene#"$root"/scenes/}
  dir=$out/$label/${rel%.yaml}/$kind
  mkdir -p "$(dirname "$dir")"
  local code=0
  if [[ $kind == compare ]]; then
    "$bin" compare -q "$scene" --out "$dir" >/dev/null 2>&1 || code=$?
  else
    "$bin" run -q "$scene" --plant "$kind" --render --out "$dir" >/dev/null 2>&1 || code=$?
  fi
  echo "$code" >"$dir.exit"  # part of the manifest: both builds must exit alike
}
export -f run_one
export out root

# The working tree's scenes that BASE_REV has too (a scene added since has nothing to
# compare with: BASE_REV may not even read it).
mapfile -t scenes < <(cd "$root/scenes" && find . -name '*.yaml' | sed 's|^\./||' | sort)
selected=()
added=()
for s in "${scenes[@]}"; do
  # shellcheck disable=SC2053
  [[ $s == $glob ]] || continue
  if git -C "$root" cat-file -e "$base:scenes/$s" 2>/dev/null; then
    selected+=("$root/scenes/$s")
  else
    added+=("$s")
  fi
done
if ((${#added[@]})); then echo "output_manifest: not in $base, not compared: ${added[*]}"; fi
if ((${#selected[@]} == 0)); then echo "output_manifest: no scene matches '$glob'" >&2; exit 2; fi
echo "output_manifest: ${#selected[@]} scenes x (run --render on 2 plants + compare) x 2 builds, $jobs at a time"

for s in "${selected[@]}"; do
  for kind in kinematic dynamic compare; do
    printf '%s\0%s\0%s\0%s\0' base "$tree/build/testbed" "$s" "$kind"
    printf '%s\0%s\0%s\0%s\0' new "$root/build/testbed" "$s" "$kind"
  done
done | xargs -0 -n4 -P"$jobs" bash -c 'run_one "$@"' _

# Manifest: one line per file, "sha256  path"; scene_hash lines masked in the JSON files.
manifest() {
  (cd "$out/$1" && find . -type f | sort | while read -r f; do
    case $f in
      *metrics.json | *comparison.json) sed 's/"scene_hash": "[0-9a-f]*"/"scene_hash": "*"/' "$f" | sha256sum | sed "s|-\$|$f|" ;;
      *) sha256sum "$f" ;;
    esac
  done)
}
manifest base >"$out/base.manifest"
manifest new >"$out/new.manifest"
files=$(wc -l <"$out/base.manifest")
hash_diffs=$( (cd "$out" && find base -name metrics.json -o -name comparison.json) | while read -r f; do
  cmp -s "$out/$f" "$out/new/${f#base/}" || echo x; done | wc -l)
if diff -u "$out/base.manifest" "$out/new.manifest" >"$out/manifest.diff"; then
  echo "output_manifest: SAME: all $files files equal between $base and the working tree" \
       "($hash_diffs JSON files differ in scene_hash only)"
  status=0
else
  echo "output_manifest: DIFFERENT: $(grep -c '^[-+][0-9a-f]' "$out/manifest.diff" || true) manifest lines differ:"
  grep '^[-+][0-9a-f]' "$out/manifest.diff" | head -40 || true
  keep=1
  status=1
fi
if ((keep)); then echo "output_manifest: outputs kept in $out"; fi
exit $status
