#!/usr/bin/env bash
# Writes the schema's tables into the docs: `testbed schema` into docs/scene-format.md and
# `testbed sweep schema` into docs/sweep-format.md. The text between each
# `<!-- schema: PATH -->` marker and the next `<!-- /schema -->` becomes that table.
# Tables the page has no marker for are listed, and the page is left as it was; so is it
# when a marker names no table. Run after changing a schema declaration (the docs test
# fails until then).
#
# usage: tools/update_scene_docs.sh [TESTBED]   (default: ./build/testbed)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
testbed=${1:-$root/build/testbed}
[[ -x $testbed ]] || { echo "update_scene_docs: $testbed not found; build first (bash tools/setup.sh)" >&2; exit 2; }

# update PAGE COMMAND...: the tables COMMAND prints into PAGE.
update() {
page=$root/docs/$1
shift

tables=$(mktemp)
updated=$(mktemp)
trap 'rm -f "$tables" "$updated"' EXIT
"$testbed" "$@" >"$tables"

awk -v tables="$tables" -v page="$page" '
  BEGIN {
    while ((getline line < tables) > 0) {
      if (line ~ /^<!-- schema: /) { key = line; body[key] = ""; order[++n] = key }
      else if (line == "<!-- /schema -->") key = ""
      else if (key != "") body[key] = body[key] line "\n"
    }
  }
  /^<!-- schema: / {
    if (!($0 in body)) { printf "update_scene_docs: the schema has no table for %s\n", $0 > "/dev/stderr"; bad = 1 }
    print; printf "%s", body[$0]; seen[$0] = 1; skipping = 1; next
  }
  $0 == "<!-- /schema -->" { skipping = 0; print; next }
  !skipping { print }
  END {
    for (i = 1; i <= n; ++i) if (!(order[i] in seen)) {
      printf "update_scene_docs: %s has no marker for %s\n", page, order[i] > "/dev/stderr"; bad = 1
    }
    exit bad
  }
' "$page" >"$updated" || { echo "update_scene_docs: $page left unchanged" >&2; exit 1; }
if cmp -s "$updated" "$page"; then
  echo "update_scene_docs: $page is up to date"
else
  cp "$updated" "$page"
  echo "update_scene_docs: wrote the schema's tables into $page"
fi
rm -f "$tables" "$updated"
}

update scene-format.md schema
update sweep-format.md sweep schema
