# shellcheck shell=bash
# What the cluster recipes share, sourced by submit.sh and parallel.sh: finding the testbed
# executable the jobs run, and checking the counts they are given.

# find_testbed SCRIPT: sets `testbed` to the absolute path of the executable (the jobs start
# in the results directory, not here) and says which one it is. Order: $TESTBED if set, the
# build beside these scripts (<repository>/build/testbed), then `testbed` on PATH. Exits 2
# when none is there.
find_testbed() {
  local root version
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
  if [ -n "${TESTBED:-}" ]; then
    testbed=$(command -v "$TESTBED") || { echo "$1: TESTBED=$TESTBED is not an executable" >&2; exit 2; }
  elif [ -x "$root/build/testbed" ]; then
    testbed=$root/build/testbed
  elif ! testbed=$(command -v testbed); then
    echo "$1: no testbed executable: not at $root/build/testbed (tools/setup.sh builds it), not on PATH;" \
      "set TESTBED to its path" >&2
    exit 2
  fi
  testbed=$(realpath "$testbed")
  version=$("$testbed" --version 2>/dev/null) || { echo "$1: $testbed --version failed: not a testbed executable" >&2; exit 2; }
  echo "$1: using $testbed ($version)" >&2
}

# count SCRIPT WHAT VALUE: exits 2 unless VALUE is a whole number from 1 to 999999 written
# without leading zeros (bash would read 08 as a bad octal number).
count() {
  [[ $3 =~ ^[1-9][0-9]{0,5}$ ]] || { echo "$1: $2 must be a whole number from 1 to 999999, not '$3'" >&2; exit 2; }
}
