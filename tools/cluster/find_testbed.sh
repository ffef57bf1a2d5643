# shellcheck shell=bash
# Sourced by the cluster recipes: sets `testbed` to the absolute path of the executable the
# jobs run (they start in the results directory, not here) and says which one it is.
# Order: $TESTBED if set, the build beside these scripts (<repository>/build/testbed), then
# `testbed` on PATH. Exits 2 when none is there.
#   find_testbed SCRIPT_NAME
find_testbed() {
  local root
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
  local version
  version=$("$testbed" --version 2>/dev/null) || { echo "$1: $testbed --version failed: not a testbed executable" >&2; exit 2; }
  echo "$1: using $testbed ($version)" >&2
}
