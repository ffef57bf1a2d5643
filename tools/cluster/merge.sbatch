#!/bin/bash
# Joins the N shards sweep.sbatch wrote under $OUT into $OUT/merged: results.csv,
# summary.json and plots/, the same bytes as one unsharded `testbed sweep run`.
#SBATCH --job-name=testbed-sweep-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%j.out
set -euo pipefail
: "${OUT:?set OUT to the results directory}" "${SHARDS:?set SHARDS to the number of shards}"
shards=()
for ((k = 0; k < SHARDS; k++)); do shards+=("$OUT/shard-$k-of-$SHARDS"); done
if [ -e "$OUT/merged/sweep.json" ]; then  # a requeued merge that had finished
  echo "merge.sbatch: $OUT/merged already holds the merged results"
  exit 0
fi
exec "${TESTBED:-testbed}" sweep merge "${shards[@]}" --out "$OUT/merged"
