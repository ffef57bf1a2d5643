#!/usr/bin/env bash
# docs/tutorial.md runs as written: every code block of the page, in order, in a fresh
# working directory that the page's commands see as the repository root.
#
#   bash tests/docs/tutorial_test.sh TESTBED SOURCE_DIR [WORK_DIR]
#
# TESTBED is the built command line. WORK_DIR/build links to the directory that holds it,
# so the page's ./build/testbed, build/python and `cmake --install build` are this build.
# From SOURCE_DIR, examples/ and scenes/ are copied, not linked: the page builds the
# example plug-in inside examples/, and nothing may be written into the source tree.
# WORK_DIR (default: a new directory under ${TMPDIR:-/tmp}) is emptied first and kept
# afterwards for inspection.
#
# Which blocks run depends on the info string after the opening ``` (the fence starts a
# line):
#   ```sh               run by `bash -euo pipefail` in WORK_DIR (stdin /dev/null); its
#                       stdout and stderr are kept for the next `text output` block
#   ```LANG file=PATH   written to WORK_DIR/PATH byte for byte (PATH relative, without ..)
#   ```text output      each non-empty line must be a line that the sh block before it
#                       printed (trailing blanks ignored), in the same order; other lines
#                       may come between them
# Any other block, an indented or ~~~ fence, or an unclosed block is an error, so a block
# is never skipped silently. A page without at least one sh block and one file block fails
# too, so a broken extractor cannot pass. Relative links outside the blocks must name
# existing files (anchors are not checked).
# Exit 0 when every block ran. Otherwise exit 1, with the page's line of the first block
# that failed.
set -euo pipefail

if [[ $# -lt 2 || $# -gt 3 ]]; then
  echo "usage: $0 TESTBED SOURCE_DIR [WORK_DIR]" >&2
  exit 2
fi
testbed=$1
source_dir=$(cd "$2" && pwd -P)
page_rel=docs/tutorial.md
page=$source_dir/$page_rel
build_dir=$(cd "$(dirname "$testbed")" && pwd -P)
if [[ ! -x $testbed || ! $build_dir/testbed -ef $testbed ]]; then
  echo "tutorial_test: $testbed is not an executable named testbed (the page runs ./build/testbed)" >&2
  exit 2
fi
if [[ ! -f $page ]]; then
  echo "tutorial_test: $page does not exist" >&2
  exit 1
fi

fail() {  # LINE MESSAGE...: the page's place, then what went wrong
  local line=$1
  shift
  printf 'FAIL %s:%s: %s\n' "$page_rel" "$line" "$*" >&2
  exit 1
}

# --- read the page: blocks in order, links outside them ----------------------------------
kinds=() starts=() infos=() bodies=()
sh_blocks=0 file_blocks=0
in_block=0 start=0 info="" body="" n=0
while IFS= read -r line || [[ -n $line ]]; do
  n=$((n + 1))
  if ((in_block)); then
    if [[ $line == '```' ]]; then
      in_block=0
      if [[ $info == sh ]]; then
        kind="sh"
        sh_blocks=$((sh_blocks + 1))
      elif [[ $info == 'text output' ]]; then
        kind="output"
      elif [[ $info =~ ^[A-Za-z0-9_+-]+\ file=([^[:space:]]+)$ ]]; then
        kind="file"
        target=${BASH_REMATCH[1]}
        if [[ $target == /* || /$target/ == */../* ]]; then
          fail "$start" "file=$target: the path must be relative and must not contain '..'"
        fi
        file_blocks=$((file_blocks + 1))
      else
        fail "$start" "a block with the info string '$info', which this test does not know: use 'sh' (run), 'LANG file=PATH' (written to PATH) or 'text output' (lines the sh block before it prints); tests/docs/tutorial_test.sh"
      fi
      kinds+=("$kind") starts+=("$start") infos+=("$info") bodies+=("$body")
    elif [[ $line =~ ^[[:space:]]*(\`\`\`|~~~) ]]; then
      fail "$n" "a fence inside the block opened at line $start (nested fences are not supported)"
    else
      body+=$line$'\n'
    fi
  else
    if [[ $line =~ ^[[:space:]]+(\`\`\`|~~~) || $line =~ ^~~~ ]]; then
      fail "$n" "an indented or ~~~ fence: the test reads only \`\`\` fences at the start of a line"
    elif [[ $line == '```'* ]]; then
      in_block=1 start=$n info=${line#'```'} body=""
    else
      rest=$line
      while [[ $rest =~ \]\(([^\)[:space:]]+)\) ]]; do
        link=${BASH_REMATCH[1]}
        rest=${rest#*"${BASH_REMATCH[0]}"}
        path=${link%%#*}
        [[ -z $path || $path == *://* || $path == mailto:* ]] && continue
        [[ -e $source_dir/docs/$path ]] || fail "$n" "the link ($link) names no file: $source_dir/docs/$path"
      done
    fi
  fi
done <"$page"
((in_block)) && fail "$start" "the block opened here is never closed"
if ((sh_blocks == 0 || file_blocks == 0)); then
  fail 1 "found $sh_blocks sh block(s) and $file_blocks file block(s); the page must have both (is the extractor broken?)"
fi

# --- the working directory ----------------------------------------------------------------
if [[ $# -eq 3 ]]; then
  work=$3
  case $work in
    "" | / | "$source_dir" | "$source_dir"/ | "$build_dir" | "$build_dir"/)
      echo "tutorial_test: refusing WORK_DIR '$work'" >&2
      exit 2
      ;;
  esac
  rm -rf -- "$work"
  mkdir -p -- "$work"
else
  work=$(mktemp -d "${TMPDIR:-/tmp}/tutorial-test.XXXXXX")
fi
work=$(cd "$work" && pwd -P)
meta=$work/.tutorial-test  # the blocks as run and their logs; the page never looks here
mkdir "$meta"
ln -s "$build_dir" "$work/build"
cp -R "$source_dir/examples" "$source_dir/scenes" "$work/"
find "$work/examples" -type d -name build -prune -exec rm -rf {} +  # a plug-in built in the source tree

# Run by every sh block's shell before the block: records the line of a failing command,
# then stops being inherited, so that a bash script the block starts does not record its own.
cat >"$meta/on_error.sh" <<'EOF'
tutorial_test_error_file=$TUTORIAL_TEST_ERROR_FILE
unset BASH_ENV TUTORIAL_TEST_ERROR_FILE
trap 'printf "%s\n" "$LINENO" >"$tutorial_test_error_file"' ERR
EOF

now_ms() { date +%s%3N; }

# --- run the blocks in order ---------------------------------------------------------------
echo "tutorial_test: ${#kinds[@]} blocks of $page_rel in $work"
t_all=$(now_ms)
last_log="" last_start=0
for i in "${!kinds[@]}"; do
  start=${starts[$i]} body=${bodies[$i]}
  case ${kinds[$i]} in
    file)
      [[ ${infos[$i]} =~ file=([^[:space:]]+)$ ]]
      target=${BASH_REMATCH[1]}
      mkdir -p -- "$(dirname -- "$work/$target")"
      printf '%s' "$body" >"$work/$target"
      echo "  $page_rel:$start: wrote $target"
      ;;
    sh)
      script=$meta/block-$start.sh log=$meta/block-$start.log
      printf '%s' "$body" >"$script"
      rm -f "$meta/error-line"
      t0=$(now_ms)
      rc=0
      (cd "$work" && BASH_ENV=$meta/on_error.sh TUTORIAL_TEST_ERROR_FILE=$meta/error-line \
        bash -euo pipefail "$script") </dev/null >"$log" 2>&1 || rc=$?
      t1=$(now_ms)
      if ((rc != 0)); then
        where=$start
        if [[ -s $meta/error-line ]]; then
          where=$((start + $(<"$meta/error-line")))
        fi
        {
          printf 'FAIL %s:%s: the sh block at line %s failed with exit code %s' "$page_rel" "$where" "$start" "$rc"
          ((where != start)) && printf ' (the command at line %s: %s)' "$where" "$(sed -n "$((where - start))p" "$script")"
          printf '\n--- the block ---\n%s--- its output (last 60 lines; all of it in %s) ---\n' "$body" "$log"
          tail -n 60 "$log"
        } >&2
        exit 1
      fi
      printf '  %s:%s: ran the sh block (%d.%03d s)\n' "$page_rel" "$start" $(((t1 - t0) / 1000)) $(((t1 - t0) % 1000))
      last_log=$log last_start=$start
      ;;
    output)
      [[ -n $last_log ]] || fail "$start" "a 'text output' block with no sh block before it"
      mapfile -t printed <"$last_log"
      for j in "${!printed[@]}"; do
        l=${printed[$j]}
        printed[j]=${l%"${l##*[![:space:]]}"}
      done
      at=0 k=0
      while IFS= read -r want; do
        k=$((k + 1))
        want=${want%"${want##*[![:space:]]}"}
        [[ -z $want ]] && continue
        while ((at < ${#printed[@]})) && [[ ${printed[$at]} != "$want" ]]; do
          at=$((at + 1))
        done
        if ((at == ${#printed[@]})); then
          {
            printf 'FAIL %s:%s: the line shown as output is not what the sh block at line %s printed (in this order):\n  %s\n' \
              "$page_rel" "$((start + k))" "$last_start" "$want"
            printf -- '--- what it printed (%s) ---\n' "$last_log"
            cat "$last_log"
          } >&2
          exit 1
        fi
        at=$((at + 1))
      done <<<"${body%$'\n'}"
      echo "  $page_rel:$start: the output shown is the output printed"
      ;;
  esac
done
t_end=$(now_ms)
printf 'tutorial_test: %s runs as written: %d sh and %d file blocks in %d.%03d s\n' "$page_rel" \
  "$sh_blocks" "$file_blocks" $(((t_end - t_all) / 1000)) $(((t_end - t_all) % 1000))
