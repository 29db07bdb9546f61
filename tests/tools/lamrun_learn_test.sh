#!/usr/bin/env bash
# lamrun learn end to end (docs/learning.md): the library's put_on_top is run, learned back from
# its traces with the engine's columns cut away, and the learned action runs on scenes drawn at
# random in the reachable region, on both robots; bad recordings are refused with exit 2.
set -u
lamrun=$(realpath "$1")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

source "$(dirname "$0")/expect.sh"

# Three runs of the library action at its benchmark scene, different seeds.
for seed in 1 2 3; do
  "$lamrun" examples/benchmarks/put_on_top.act --seed $seed --out "$tmp/run$seed" -q || { echo "FAIL the run of seed $seed"; exit 1; }
done
# A recording is the sensor columns only: cut the engine's (action, column, primitive, goal_*,
# primitive_target, primitive_number) out of one trace.
header=$(head -1 "$tmp/run1/trace.csv")
keep=$(tr ',' '\n' <<<"$header" | awk '!/^(action|column|primitive|goal_x|goal_y|goal_z|primitive_target|primitive_number)$/ { printf "%s%d", sep, NR; sep="," }')
cut -d, -f"$keep" "$tmp/run1/trace.csv" > "$tmp/recording1.csv"
expect recording_has_no_engine_columns 1 "" -- grep -qE "(^|,)(action|primitive|goal_x)(,|$)" <(head -1 "$tmp/recording1.csv")

cd "$tmp" || exit 1
expect learn 0 "its SEC is that of the library's put_on_top" -- "$lamrun" learn recording1.csv run2 run3 --name learned_put \
  --truth run1 --truth run2 --truth run3
expect learn_roles 0 "roles: +manipulator = hand, main = cucumber1, primary = table, secondary = board1, secondary_support = table" \
  -- "$lamrun" learn run2 --name learned_put -o one.act
expect learn_accuracy 0 "accuracy [0-9]+ % \([0-9]+ of [0-9]+ true primitives found\)" -- "$lamrun" learn run2 --name x --truth run2 -o x.act
expect learn_vote 0 "^ +1 +arm_move\(main\) +2 +2 +2 +kept ×2" -- "$lamrun" learn recording1.csv run2 run3 --name learned_put
expect learn_plots 0 "wrote learned_put.act" -- "$lamrun" learn run2 run3 --name learned_put --out plots
expect plot_segmentation 0 "<title>Segmentation of run2/trace.csv</title>" -- cat plots/segmentation_1.svg
expect plot_parts 0 "class='part'" -- cat plots/segmentation_2.svg
expect plot_measures 0 "combined measure \(eq. 3.9\)" -- cat plots/measures_1.svg
expect learned_checks 0 "^ok:" -- "$lamrun" check learned_put.act
expect learned_sec 0 "main, secondary +: N N N T T" -- cat learned_put.act
expect learned_rules 0 "manipulator, main +: 1, 3" -- cat learned_put.act
cd - > /dev/null || exit 1

# The learned action on scenes drawn at random (a fixed seed, so that a failure can be rerun):
# the cucumber and the board anywhere in the reachable region, at least 22 cm apart; every third
# on the Panda. LEARN_DRAWS=N draws N (docs/learning.md measures 18).
for draw in $(seq 1 "${LEARN_DRAWS:-3}"); do
  IFS=: read -r at board yaw < <(awk -v seed=$draw 'BEGIN { srand(seed); do { ax = 0.35 + rand() * 0.25; ay = -0.3 + rand() * 0.6;
    bx = 0.35 + rand() * 0.25; by = -0.3 + rand() * 0.6 } while ((ax - bx)^2 + (ay - by)^2 < 0.22^2);
    printf "%.3f, %.3f:%.3f, %.3f:%d\n", ax, ay, bx, by, int(rand() * 180) - 90 }')
  robot=lwr_sdh
  (( draw % 3 == 0 )) && robot=panda
  cat > "$tmp/fresh$draw.act" <<ACT
import "learned_put.act"
scene desk { robot $robot; noise = 1 mm; seed = $draw
  object cucumber1 : cucumber at ($at) yaw $yaw deg
  object board1 : gray_board at ($board) }
task t in desk { learned_put(main = cucumber1, primary = table, secondary = board1) }
ACT
  expect "learned_runs_${robot}_$draw" 0 '"sec_match": true' -- bash -c "'$lamrun' '$tmp/fresh$draw.act' --out '$tmp/fresh$draw' -q && cat '$tmp/fresh$draw/report.json'"
done
# Executed, the learned action is experience in an ADT database: the compiler takes a put's
# parameters from it (docs/adt.md).
expect learned_in_database 0 "^ +1 +learned_put +1\.1 +level +5 .*fresh1/adt/01_learned_put\.xml" \
  -- "$lamrun" compile "Put the cucumber on the board" --scene "$tmp/fresh1.act" --adt-db "$tmp/fresh1" -o "$tmp/compiled.act"

# Bad input: exit 2 and a sentence naming the file and what is wrong.
# A relation that changes by itself after the last column (the board parting from the table for
# the recording's last 0.3 s, nothing moving): a change of column no motion made.
awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "rel_board1__table") c = i; print; next }
  { rows[NR] = $0 } END { for (r = 2; r <= NR; r++) { $0 = rows[r]; if (r > NR - 30) $c = "N"; print } }' \
  "$tmp/recording1.csv" > "$tmp/parting.csv"
expect refuse_change_without_motion 2 "has no primitive in any recording: a relation changed there without the hand moving" \
  -- "$lamrun" learn "$tmp/parting.csv" --name a -o "$tmp/a.act"
head -2 "$tmp/run1/trace.csv" > "$tmp/one_sample.csv"
expect refuse_one_sample 2 "one_sample.csv: 1 sample; a recording needs at least two" -- "$lamrun" learn "$tmp/one_sample.csv" --name a -o "$tmp/a.act"
sed '1s/,ee_z,/,ee_height,/' "$tmp/run1/trace.csv" > "$tmp/no_ee.csv"
expect refuse_missing_column 2 "no_ee.csv: the header has no 'ee_z' column" -- "$lamrun" learn "$tmp/no_ee.csv" --name a -o "$tmp/a.act"
awk -F, -v OFS=, 'NR == 5 { $2 = "nan" } { print }' "$tmp/recording1.csv" > "$tmp/nan.csv"
expect refuse_nan 2 "nan.csv:5: column 'ee_x' holds 'nan', not a finite number" -- "$lamrun" learn "$tmp/nan.csv" --name a -o "$tmp/a.act"
{ head -1 "$tmp/run1/trace.csv"; sed -n 2,50p "$tmp/run1/trace.csv"; } > "$tmp/still.csv"
expect refuse_no_change 2 "still.csv: no touching relation changes" -- "$lamrun" learn "$tmp/still.csv" --name a -o "$tmp/a.act"
expect refuse_missing_file 2 "nowhere.csv: cannot be read" -- "$lamrun" learn "$tmp/nowhere.csv" --name a -o "$tmp/a.act"
expect refuse_library_name 2 "'put_on_top' is already an action of the library" -- "$lamrun" learn "$tmp/run1" --name put_on_top -o "$tmp/a.act"
expect refuse_bad_name 2 "--name '1up' is not an action id" -- "$lamrun" learn "$tmp/run1" --name 1up -o "$tmp/a.act"
expect refuse_truth_count 2 "2 recordings but 1 --truth files" -- "$lamrun" learn "$tmp/run1" "$tmp/run2" --truth "$tmp/run1" --name a -o "$tmp/a.act"
expect refuse_truth_of_a_recording 2 "recording1.csv: no '[a-z_]+' column: not a run's trace" -- "$lamrun" learn "$tmp/recording1.csv" --truth "$tmp/recording1.csv" --name a -o "$tmp/a.act"
expect learn_help 0 "--truth" -- "$lamrun" learn --help

# lamrun show --json: the action as one JSON object.
expect show_json 0 '^\{"aliases":\[\],"category":"without_main_support / primary_is_secondary_support","id":"put_on_top".*"sec":\{"rows":\["manipulator,main",' -- "$lamrun" show put_on_top --json

echo "$((total - failures)) of $total passed"
[[ $failures -eq 0 ]]
