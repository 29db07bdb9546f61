#!/usr/bin/env bash
# The Table 2.6 actions (examples/benchmarks/) on each standard robot in the simulation, over
# seeds 1–N: successes per action and robot, and the first cause of each failure
# (docs/robots.md, "The ten actions on both robots").
#   scripts/robot-table.sh [SEEDS=5] [LAMRUN=build/tools/lamrun/lamrun]
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=${1:-5}
lamrun=${2:-build/tools/lamrun/lamrun}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for example in examples/benchmarks/*.act; do
  for robot in lwr_sdh panda; do
    for seed in $(seq 1 "$seeds"); do
      echo "$example $robot $seed"
    done
  done
done | xargs -P 2 -n 3 sh -c '"$0" --quiet --robot "$2" --seed "$3" --out "'"$out"'/$(basename "$1" .act)_$2_$3" "$1" >/dev/null 2>&1 || true' "$lamrun"
printf '| action | lwr_sdh | panda | failures |\n|---|---|---|---|\n'
for example in examples/benchmarks/*.act; do
  name=$(basename "$example" .act)
  row="| $name"
  causes=""
  for robot in lwr_sdh panda; do
    ok=0 failed="" cause=""
    for seed in $(seq 1 "$seeds"); do
      report="$out/${name}_${robot}_${seed}/report.json"
      if grep -q '"outcome": "success"' "$report" 2>/dev/null; then ok=$((ok + 1)); continue; fi
      failed="$failed $seed"
      [[ -n $cause ]] || cause=$(grep -m1 -o '"reason": "[^"]*"' "$report" 2>/dev/null | cut -c12- | tr -d '"' | sed 's/^action [0-9]* ([a-z_]*) failed: //')
    done
    row="$row | $ok/$seeds"
    [[ -z $failed ]] || causes="$causes $robot, seeds$failed: ${cause:-no report};"
  done
  echo "$row |${causes:- } |"
done
