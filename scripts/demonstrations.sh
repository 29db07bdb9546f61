#!/usr/bin/env bash
# Learning from demonstrations (docs/learning.md): the simulated operator demonstrates
# put_on_top, take_down, pick_and_place, push_apart, stir and cut 6 times each, kinesthetically
# and in virtual reality, on the benchmark scene shifted about the table (one seed a shift). Each
# demonstration is learned from alone against its truth.json (accuracy and precision, thesis
# Figure 3.24); then the 6 of each kind are combined (the vote, Table 3.3), compared with the
# library's action column by column (Figure 3.19 against 2.2), and the combined action is run
# on 3 fresh shifts on each robot. Prints one table row per action and operator, then every
# demonstration's accuracy and precision.
#   scripts/demonstrations.sh [LAMRUN]     (KEEP=DIR keeps every output)
set -euo pipefail
cd "$(dirname "$0")/.."
lamrun=$(realpath "${1:-build/tools/lamrun/lamrun}")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
actions="put_on_top take_down pick_and_place push_apart stir cut"
operators="kinesthetic vr"
source scripts/learning-results.sh

jobs=()
for a in $actions; do
  for op in $operators; do
    mkdir -p "$out/$a/$op"
    for draw in 1 2 3 4 5 6; do
      shifted "examples/benchmarks/$a.act" "$draw" "" > "$out/$a/$op/scene$draw.act"
      jobs+=("$out/$a/$op/scene$draw.act $op $draw $out/$a/$op/demo$draw")
    done
  done
done
printf '%s\n' "${jobs[@]}" |
  xargs -P 2 -n 4 sh -c '"$0" demonstrate "$1" --operator "$2" --seed "$3" --out "$4" -q >/dev/null 2>&1 || true' "$lamrun"

jobs=()
for a in $actions; do
  for op in $operators; do
    dir="$out/$a/$op"
    recordings=() truths=() done_ok=0
    for draw in 1 2 3 4 5 6; do
      demo="$dir/demo$draw"
      # A demonstration the operator did not bring to its end is not one of the action.
      grep -q '"outcome": "success"' "$demo/report.json" 2>/dev/null || continue
      # Each alone, for its accuracy and precision.
      "$lamrun" learn "$demo/recording.csv" --truth "$demo/truth.json" --name "one_$a" -o "$dir/one$draw.act" \
        > "$dir/one$draw.txt" 2>&1 || true
      done_ok=$((done_ok + 1))
      recordings+=("$demo/recording.csv")
      truths+=(--truth "$demo/truth.json")
    done
    echo "$done_ok" > "$dir/succeeded.txt"
    [[ $done_ok -gt 0 ]] || continue
    "$lamrun" learn "${recordings[@]}" "${truths[@]}" --name "learned_$a" --compare "$a" -o "$dir/learned_$a.act" \
      > "$dir/learn.txt" 2>&1 || true
    learned=$(grep -o "run it as .*" "$dir/learn.txt" | cut -c11-) || true
    [[ -n $learned ]] || continue
    for draw in 101 102 103; do
      for robot in lwr_sdh panda; do
        shifted "examples/benchmarks/$a.act" "$draw" "learned_$a.act" |
          sed "s/{ *$a(.*) *}/{ $learned }/; s/robot lwr_sdh/robot $robot/" > "$dir/fresh_${robot}_$draw.act"
        jobs+=("$dir/fresh_${robot}_$draw.act $dir/fresh_${robot}_$draw")
      done
    done
  done
done
[[ ${#jobs[@]} -eq 0 ]] || printf '%s\n' "${jobs[@]}" | xargs -P 2 -n 2 sh -c '"$0" "$1" --out "$2" -q >/dev/null 2>&1 || true' "$lamrun"

mean() { awk '{ s += $1; n++ } END { if (n) printf "%.0f %%", s / n; else print "-" }'; }
printf '| action | operator | demonstrations done | accuracy | precision | combined SEC = library'"'"'s | combined primitives = library'"'"'s | learned runs, lwr_sdh | learned runs, panda |\n'
printf '|---|---|---|---|---|---|---|---|---|\n'
for a in $actions; do
  for op in $operators; do
    dir="$out/$a/$op"
    acc=$(cat "$dir"/one*.txt 2>/dev/null | grep -o "accuracy [0-9]* %" | awk '{ print $2 }' | mean) || true
    pre=$(cat "$dir"/one*.txt 2>/dev/null | grep -o "precision [0-9]* %" | awk '{ print $2 }' | mean) || true
    sec=no; grep -qE "its SEC is that of the library's .*\b$a\b" "$dir/learn.txt" 2>/dev/null && sec=yes
    cols=$(awk '/^primitives against/ { on = 1; next } on && /^  +[0-9]+  same/ { same++ } on && /^  +[0-9]+  (same|learned)/ { n++ }
                END { if (n) printf "%d of %d columns", same, n; else print "-" }' "$dir/learn.txt" 2>/dev/null || echo -)
    row="| $a | $op | $(cat "$dir/succeeded.txt")/6 | $acc | $pre | $sec | $cols"
    for robot in lwr_sdh panda; do
      row="$row | $(successes "$dir/fresh_${robot}_")"
    done
    echo "$row |"
  done
done
echo
echo "Per demonstration, accuracy / precision (thesis Figure 3.24):"
for a in $actions; do
  for op in $operators; do
    line="$a, $op:"
    for draw in 1 2 3 4 5 6; do
      f="$out/$a/$op/one$draw.txt"
      ap=$(grep -o "accuracy [0-9]* %.*precision [0-9]* %" "$f" 2>/dev/null | awk '{ print $2 "/" $(NF - 1) }') || true
      line="$line ${ap:--}"
    done
    echo "$line"
  done
done
[[ -z ${KEEP:-} ]] || { cp -r "$out" "$KEEP"; echo "kept in $KEEP"; }
