#!/usr/bin/env bash
# A newcomer's build prints no warning: the log tools/setup.sh keeps of its last
# configuration and build (BUILD/setup.log) holds no "warning:". Exit 77 (skipped) when
# there is no log: the build was not made by tools/setup.sh.
#   tests/tools/check_setup_log.sh BUILD
set -euo pipefail
log=$1/setup.log
if [[ ! -f $log ]]; then
  echo "no $log: this build was not made by tools/setup.sh; skipped"
  exit 77
fi
count=$(grep -c 'warning:' "$log" || true)
if ((count > 0)); then
  grep -n -m 20 'warning:' "$log"
  if ((count == 1)); then lines="1 warning line"; else lines="$count warning lines"; fi
  echo "tools/setup.sh's build printed $lines (up to 20 above; all in $log)" >&2
  exit 1
fi
echo "no warning in $log"
