#!/usr/bin/env bash
# Learning the library back (docs/learning.md): each tool-free action of thesis Table 2.6 is run 6
# times on its benchmark scene shifted about the table, learned from those traces with the
# engine's columns cut away, and the learned action is run on 3 fresh shifts on each robot.
# Prints one table row per action.
#   scripts/learn-library.sh [LAMRUN=build/tools/lamrun/lamrun]
set -euo pipefail
cd "$(dirname "$0")/.."
lamrun=$(realpath "${1:-build/tools/lamrun/lamrun}")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
actions="pick_and_place poke push_apart push_by_holding push_together push_with_grasp put_on_top take_down"

source scripts/learning-results.sh

jobs=()
for a in $actions; do
  mkdir -p "$out/$a"
  for draw in 1 2 3 4 5 6; do
    shifted "examples/benchmarks/$a.act" "$draw" "" > "$out/$a/train$draw.act"
    jobs+=("$out/$a/train$draw.act $draw $out/$a/run$draw")
  done
done
printf '%s\n' "${jobs[@]}" | xargs -P 2 -n 3 sh -c '"$0" "$1" --seed "$2" --out "$3" -q >/dev/null 2>&1 || true' "$lamrun"

engine='^(action|column|primitive|goal_x|goal_y|goal_z|primitive_target|primitive_number)$'
jobs=()
for a in $actions; do
  recordings=() truths=()
  for draw in 1 2 3 4 5 6; do
    run="$out/$a/run$draw"
    [[ -f $run/trace.csv ]] || continue
    keep=$(head -1 "$run/trace.csv" | tr ',' '\n' | awk -v e="$engine" '$0 !~ e { printf "%s%d", sep, NR; sep = "," }')
    cut -d, -f"$keep" "$run/trace.csv" > "$out/$a/recording$draw.csv"
    recordings+=("$out/$a/recording$draw.csv")
    truths+=(--truth "$run")
  done
  "$lamrun" learn "${recordings[@]}" "${truths[@]}" --name "learned_$a" -o "$out/$a/learned_$a.act" > "$out/$a/learn.txt" 2>&1 || true
  task=$(grep -o "$a([^)]*)" "examples/benchmarks/$a.act" | tail -1)
  # The learned action, invoked with the roles the learner found.
  learned=$(grep -o "run it as .*" "$out/$a/learn.txt" | cut -c11-)
  for draw in 101 102 103; do
    for robot in lwr_sdh panda; do
      shifted "examples/benchmarks/$a.act" "$draw" "learned_$a.act" |
        sed "s/{ *$a(.*) *}/{ $learned }/; s/robot lwr_sdh/robot $robot/" > "$out/$a/fresh_${robot}_$draw.act"
      jobs+=("$out/$a/fresh_${robot}_$draw.act $out/$a/fresh_${robot}_$draw")
    done
  done
  echo "$task" > "$out/$a/task.txt"
done
printf '%s\n' "${jobs[@]}" | xargs -P 2 -n 2 sh -c '"$0" "$1" --out "$2" -q >/dev/null 2>&1 || true' "$lamrun"

printf '| action | SEC = library'"'"'s | roles | accuracy | precision | learned runs, lwr_sdh | learned runs, panda |\n|---|---|---|---|---|---|---|\n'
for a in $actions; do
  log="$out/$a/learn.txt"
  sec=no; grep -qE "its SEC is that of the library's .*\b$a\b" "$log" && sec=yes
  # The roles the benchmark binds, each as the learner names it.
  roles=yes
  for binding in $(grep -oE "(main|primary|secondary|tool|load) = [a-z_0-9]+" "$out/$a/task.txt" | tr -d ' '); do
    grep -q "roles: .*${binding%%=*} = ${binding#*=}" "$log" || roles=no
  done
  acc=$(grep -o "accuracy [0-9]* %" "$log" | awk '{ s += $2; n++ } END { if (n) printf "%.0f %%", s / n; else print "-" }')
  pre=$(grep -o "precision [0-9]* %" "$log" | awk '{ s += $2; n++ } END { if (n) printf "%.0f %%", s / n; else print "-" }')
  row="| $a | $sec | $roles | $acc | $pre"
  for robot in lwr_sdh panda; do
    row="$row | $(successes "$out/$a/fresh_${robot}_")"
  done
  echo "$row |"
done
[[ -z ${KEEP:-} ]] || { cp -r "$out" "$KEEP"; echo "kept in $KEEP"; }
