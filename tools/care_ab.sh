#!/usr/bin/env bash
# In-process A/B of two versions of math/care_solver.cpp (bench/care_ab.cpp): both are
# compiled into one program and timed alternately on the warm SDRE trajectory. Each
# order (A as variant_a, then as variant_b) is built and run, and the two medians of
# b/a are combined as sqrt(forward / reverse), which cancels the few-percent bias that
# the code placement of either variant alone can give (an A/A run shows it).
#
# usage: tools/care_ab.sh [-r ROUNDS] BASE [NEW]
#   BASE, NEW: a git revision (its math/care_solver.cpp) or a path to a .cpp file;
#   NEW defaults to the working tree's math/care_solver.cpp. Both must implement the
#   current math/care_solver.h. Needs a configured Release build in build/ (tools/setup.sh).
set -euo pipefail

usage() { sed -n '8,11p' "$0" | sed 's/^# \{0,1\}//'; }
rounds=9
while getopts "r:h" opt; do
  case $opt in
    r) rounds=$OPTARG ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if [[ $# -lt 1 || $# -gt 2 ]]; then usage >&2; exit 2; fi
if ! [[ $rounds =~ ^[1-9][0-9]*$ ]]; then echo "care_ab: -r needs a positive integer, got '$rounds'" >&2; exit 2; fi

root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build
for lib in controllers/libtestbed_controllers.a math/libtestbed_math.a; do
  if [[ ! -f $build/$lib ]]; then
    echo "care_ab: $build/$lib not found; build first (bash tools/setup.sh)" >&2
    exit 2
  fi
done
work=$build/care_ab
mkdir -p "$work"

# Writes version $1 of care_solver.cpp, wrapped in namespace testbed::math::$2, to $3.
variant() {
  local src=$1 name=$2 out=$3 text
  if [[ -f $src ]]; then
    text=$(cat "$src")
  elif text=$(git -C "$root" show "$src:math/care_solver.cpp" 2>/dev/null); then
    :
  else
    echo "care_ab: '$src' is neither a file nor a git revision with math/care_solver.cpp" >&2
    exit 2
  fi
  printf '%s\n' "$text" |
    sed -e "0,/^namespace testbed::math {\$/s//namespace testbed::math {\nnamespace $name {/" \
        -e "s|^}  // namespace testbed::math\$|}  // namespace $name\n}  // namespace testbed::math|" \
        >"$out.tmp"
  if [[ $(grep -c "^namespace $name {\$\|^}  // namespace $name\$" "$out.tmp") -ne 2 ]]; then
    echo "care_ab: could not find the namespace testbed::math block in '$src'" >&2
    exit 2
  fi
  mv "$out.tmp" "$out"
}

# SLICOT as in bench/CMakeLists.txt: SB02MD's median is printed when it is there.
extra=()
if [[ $(c++ -print-file-name=libslicot.so) == /* ]]; then
  extra=(-DTESTBED_HAVE_SLICOT=1 -lslicot -llapack -lblas -lgfortran)
fi

# Builds and runs one order; prints its output and leaves the median b/a in $ratio.
run() {
  variant "$1" variant_a "$work/variant_a.cpp"
  variant "$2" variant_b "$work/variant_b.cpp"
  echo "== variant_a: $1, variant_b: $2" >&2
  c++ -O3 -DNDEBUG -std=c++20 -I"$root" -I"$work" -isystem /usr/include/eigen3 \
    "$root/bench/care_ab.cpp" -o "$work/care_ab" \
    "$build/controllers/libtestbed_controllers.a" "$build/math/libtestbed_math.a" "${extra[@]}"
  local out
  out=$("$work/care_ab" "$rounds")
  printf '%s\n' "$out" >&2
  ratio=$(printf '%s\n' "$out" | awk '/^median b\/a/ {print $3}')
}

base=$1
new=${2:-$root/math/care_solver.cpp}
run "$base" "$new"
forward=$ratio
run "$new" "$base"
reverse=$ratio
awk -v f="$forward" -v r="$reverse" 'BEGIN {
  printf "NEW/BASE time ratio %.4f (forward b/a %.4f, reverse b/a %.4f)\n", sqrt(f / r), f, r }'
