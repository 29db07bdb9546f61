#!/usr/bin/env bash
# lamrun demonstrate end to end (docs/learning.md): the simulated operator demonstrates
# put_on_top on scenes drawn at random in the reachable region, kinesthetically and in virtual
# reality; the recordings hold no engine column, truth.json the primitives meant; the action
# learned from the kinesthetic demonstrations has put_on_top's SEC and runs with it on fresh
# drawn scenes on both robots. Wrong operators and embodiments are refused with exit 2.
set -u
lamrun=$(realpath "$1")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

source "$(dirname "$0")/expect.sh"

# scene SEED ROBOT FILE [IMPORT]: a cucumber and a board anywhere in x 0.35–0.6 m, y −0.3–0.3 m,
# at least 22 cm apart, the cucumber at any heading (a fixed seed, so that a failure can be rerun).
scene() {
  IFS=: read -r at board yaw < <(awk -v seed="$1" 'BEGIN { srand(seed); do { ax = 0.35 + rand() * 0.25; ay = -0.3 + rand() * 0.6;
    bx = 0.35 + rand() * 0.25; by = -0.3 + rand() * 0.6 } while ((ax - bx)^2 + (ay - by)^2 < 0.22^2);
    printf "%.3f, %.3f:%.3f, %.3f:%d\n", ax, ay, bx, by, int(rand() * 180) - 90 }')
  local action=${4:+learned_put}
  cat > "$3" <<ACT
import "${4:-std.act}"
scene desk { robot $2; noise = 1 mm; seed = $1
  object cucumber1 : cucumber at ($at) yaw $yaw deg
  object board1 : gray_board at ($board) }
task t in desk { ${action:-put_on_top}(main = cucumber1, primary = table, secondary = board1) }
ACT
}

for seed in 11 12 13; do
  scene $seed lwr_sdh "$tmp/demo$seed.act"
  expect "demonstrate_kinesthetic_$seed" 0 '"sec_match": true' -- bash -c "'$lamrun' demonstrate '$tmp/demo$seed.act' --seed $seed --out '$tmp/kin$seed' -q && cat '$tmp/kin$seed/report.json'"
done
expect recording_has_no_engine_columns 1 "" -- grep -qE "(^|,)(action|column|primitive|goal_x|primitive_number)(,|$)" <(head -1 "$tmp/kin11/recording.csv")
expect recording_has_the_sensors 0 "^t,ee_x,ee_y,ee_z,ee_qw" -- head -1 "$tmp/kin11/recording.csv"
expect truth_names_the_operator 0 '"operator": "kinesthetic"' -- cat "$tmp/kin11/truth.json"
expect truth_has_the_grasp 0 '"type": "hand_grasp"' -- cat "$tmp/kin11/truth.json"

cd "$tmp" || exit 1
expect learn_from_demonstrations 0 "its SEC is that of the library's put_on_top" -- "$lamrun" learn kin11/recording.csv \
  kin12/recording.csv kin13/recording.csv --truth kin11/truth.json --truth kin12/truth.json --truth kin13/truth.json \
  --name learned_put --compare put_on_top
expect learn_roles 0 "roles: +manipulator = hand, main = cucumber1, primary = table, secondary = board1" -- "$lamrun" learn kin12/recording.csv --name one -o one.act
expect learn_compares 0 "primitives against put_on_top's" -- "$lamrun" learn kin12/recording.csv --name one -o one.act
cd - > /dev/null || exit 1
for draw in 21 22; do
  robot=lwr_sdh
  [[ $draw == 22 ]] && robot=panda
  scene $draw $robot "$tmp/fresh$draw.act" learned_put.act
  expect "learned_from_demonstrations_runs_on_$robot" 0 '"sec_match": true' -- bash -c "'$lamrun' '$tmp/fresh$draw.act' --out '$tmp/fresh$draw' -q && cat '$tmp/fresh$draw/report.json'"
done

# In virtual reality: the free-floating hand, and a recording lamrun learn reads.
scene 14 lwr_sdh "$tmp/vr.act"
expect demonstrate_vr 0 "Recorded by the vr operator" -- "$lamrun" demonstrate "$tmp/vr.act" --operator vr --seed 14 --out "$tmp/vr"
expect vr_is_the_floating_hand 0 '"robot": "floating_sdh"' -- cat "$tmp/vr/truth.json"
expect learn_vr 0 "accuracy [0-9]+ %" -- "$lamrun" learn "$tmp/vr/recording.csv" --truth "$tmp/vr/truth.json" --name vr_put -o "$tmp/vr_put.act"

# Refused: an operator lam has not, kinesthetic guidance of a hand no arm carries.
expect refuse_operator 2 "kinesthetic" -- "$lamrun" demonstrate "$tmp/vr.act" --operator puppet --out "$tmp/x"
expect refuse_kinesthetic_floating 2 "floating_sdh is a free-floating hand" -- "$lamrun" demonstrate "$tmp/vr.act" --robot floating_sdh --out "$tmp/y"
expect refuse_missing_file 2 "nowhere.act" -- "$lamrun" demonstrate "$tmp/nowhere.act" --out "$tmp/z"

echo "$((total - failures)) of $total passed"
[[ $failures -eq 0 ]]
