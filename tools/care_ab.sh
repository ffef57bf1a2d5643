#!/usr/bin/env bash
# In-process A/B of two versions of the Riccati solver: each version's math/ sources are
# built, with bench/care_ab_adapter.cpp, into a shared library (hidden symbols, so the two
# never mix), and build/bench/care_ab loads both and times them problem by problem, in
# lockstep and both orders, on the warm path of the SDRE run it records with the product.
#
# usage: tools/care_ab.sh [-r ROUNDS] BASE [NEW]
#   BASE, NEW: a git revision, or a directory holding a source tree (its math/);
#   NEW defaults to this working tree. Needs a configured Release build in build/
#   (bash tools/setup.sh) with Google Benchmark, for build/bench/care_ab.
set -euo pipefail

usage() { sed -n '7,10p' "$0" | sed 's/^# \{0,1\}//'; }
rounds=200
while getopts "r:h" opt; do
  case $opt in
    r) rounds=$OPTARG ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if [[ $# -lt 1 || $# -gt 2 ]]; then usage >&2; exit 2; fi
if ! [[ $rounds =~ ^[0-9]+$ ]] || ((rounds < 2)); then
  echo "care_ab: -r needs an integer of at least 2, got '$rounds'" >&2
  exit 2
fi

root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build
harness=$build/bench/care_ab
if [[ ! -x $harness ]]; then
  echo "care_ab: $harness not found; build first (bash tools/setup.sh)" >&2
  exit 2
fi
work=$build/care_ab
mkdir -p "$work"

# Prints the source tree of version $1: a directory as it is, a revision's math/ from git
# (extracted under $work, which this script owns).
tree_of() {
  local version=$1
  if [[ -d $version ]]; then
    [[ -d $version/math ]] || { echo "care_ab: '$version' has no math/" >&2; exit 2; }
    (cd "$version" && pwd)
    return
  fi
  local sha
  if ! sha=$(git -C "$root" rev-parse --verify --quiet "$version^{commit}"); then
    echo "care_ab: '$version' is neither a directory nor a git revision" >&2
    exit 2
  fi
  local dir=$work/src-$sha
  if [[ ! -d $dir/math ]]; then
    rm -rf "$dir.tmp"
    mkdir -p "$dir.tmp"
    git -C "$root" archive "$sha" math | tar -x -C "$dir.tmp"
    mv "$dir.tmp" "$dir"
  fi
  printf '%s\n' "$dir"
}

# Builds version $1 into the library $2: the same optimisation as the Release build.
build_lib() {
  local tree=$1 out=$2
  echo "care_ab: building $out from $tree/math" >&2
  c++ -O3 -DNDEBUG -std=c++20 -fPIC -shared -fvisibility=hidden -fvisibility-inlines-hidden \
    -Wl,--no-undefined -I"$tree" -isystem /usr/include/eigen3 \
    "$root/bench/care_ab_adapter.cpp" "$tree"/math/*.cpp -o "$out"
}

base=$(tree_of "$1")
new=$(tree_of "${2:-$root}")
build_lib "$base" "$work/libcare_base.so" & base_build=$!
build_lib "$new" "$work/libcare_new.so" & new_build=$!
wait $base_build && wait $new_build || { echo "care_ab: a build failed" >&2; exit 2; }
echo "== a: $1 ($base), b: ${2:-working tree} ($new)"
"$harness" "$work/libcare_base.so" "$work/libcare_new.so" "$rounds"
