#!/usr/bin/env bash
# lamrun's commands, output and exit codes (docs/architecture.md), as a user runs them.
set -u
lamrun=$1
test_plugins=$2   # the test plugins, good and broken (tests/plugins/)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

source "$(dirname "$0")/expect.sh"

printf 'action a {\n  roles manipulator, mian\n}\n' > "$tmp/bad.act"
expect check_error      1 "^$tmp/bad.act:2:22: error: unknown role 'mian' \(did you mean 'main'\?\)" -- "$lamrun" check "$tmp/bad.act"
expect check_caret      1 "^                     \^$" -- "$lamrun" check "$tmp/bad.act"
expect check_library    0 "^ok: 8 files, 31 actions" -- "$lamrun" check actions/std.act
# Each file of the library checks on its own: it imports what it names (the knife's grip frame).
for part in actions/objects.act actions/with_main_support.act actions/without_main_support.act actions/with_load.act; do
  expect "check_$(basename "$part" .act)" 0 "^ok:" -- "$lamrun" check "$part"
done
expect check_examples   0 "^ok:" -- "$lamrun" check examples/chained.act
expect check_missing    2 "nowhere.act: error: cannot open the file" -- "$lamrun" check "$tmp/nowhere.act"
expect list             0 "put_on_top +Put on top" -- "$lamrun" list
expect list_tree        0 "^  primary_is_secondary_support" -- "$lamrun" list
expect list_alias       0 "push_with_grasp \(aka push\)" -- "$lamrun" list
expect show             0 "main, secondary_support +T  T  N  N  N   variable +7" -- "$lamrun" show put_on_top
expect show_alias       0 "^poke — Poke" -- "$lamrun" show press
expect show_operator    0 "operatorTakeDown\(main, primary, secondary, primary_support\)" -- "$lamrun" show take_down
expect show_unknown     2 "unknown action 'put_ontop' \(did you mean 'put_on_top'\?\)" -- "$lamrun" show put_ontop
expect fsm              0 "U\(5\) = R\(main, secondary_support\)" -- "$lamrun" fsm put_on_top
expect fsm_dot          0 "^digraph \"put_on_top\"" -- "$lamrun" fsm put_on_top --dot
expect help             0 "lamrun check FILE" -- "$lamrun" --help
expect version          0 "^lamrun [0-9]+\.[0-9]+\.[0-9]+" -- "$lamrun" --version
expect usage_error      2 "not expected|Extra|unknown|Could not|The following" -- "$lamrun" --no-such-option
expect no_arguments     2 "Usage" -- "$lamrun"
expect run_invalid_file 2 "unknown role 'mian'" -- "$lamrun" "$tmp/bad.act"
expect run_no_backend   2 "no plugin provides the backend 'mujoco'; found: kinematic, ode" -- "$lamrun" --backend mujoco examples/chained.act
expect run_default_ode  0 "poke: success in" -- "$lamrun" --out "$tmp/ode_poke" examples/benchmarks/poke.act
expect run_ode_again    0 "poke: success in" -- "$lamrun" --out "$tmp/ode_poke2" examples/benchmarks/poke.act
expect same_seed_same_trace 0 "" -- cmp "$tmp/ode_poke/trace.csv" "$tmp/ode_poke2/trace.csv"
printf 'import "std.act"\nscene far { robot lwr_sdh\n  object a : red_apple at (1.2, 0.3) }\ntask reach in far { poke(main = a) }\n' > "$tmp/far.act"
printf 'robot r {\n  preshape = pinch(q = (0, 10) deg, close = (1, 2, 3))\n}\n' > "$tmp/preshape.act"
expect check_preshape   1 "preshape.act:2:14: error: preshape 'pinch' needs q = \\(joint positions: angles, or lengths for prismatic joints\\)" -- "$lamrun" check "$tmp/preshape.act"
expect run_out_of_reach 2 "a is out of reach: 1.24 m from the base of lwr_sdh" -- "$lamrun" --out "$tmp/far" "$tmp/far.act"
# Thesis Table 2.6's actions on the simulation: success, and the SEC observed is the library's.
for name in pick_and_place push_with_grasp push_by_holding poke put_on_top take_down push_apart push_together cut stir; do
  expect "ode_$name" 0 "^1 +$name +success +[0-9.]+s +[0-9]+ +yes$" -- "$lamrun" --out "$tmp/ode/$name" "examples/benchmarks/$name.act"
done
expect ode_chained      0 "chained: success in" -- "$lamrun" --out "$tmp/ode/chained" examples/chained.act
# A systematic failure for the physical reason: a cup cannot be cut, the blade never meets the board.
expect ode_cut_cup      1 "cut_cup: FAILURE" -- "$lamrun" --out "$tmp/ode/cut_cup" examples/faults/cut_cup.act
expect ode_cut_cup_why  0 "relation 'tool, main_support' is N, column 4 expects T" -- grep -o "relation 'tool, main_support' is N, column 4 expects T" "$tmp/ode/cut_cup/report.json"
expect ode_cut_pieces   0 "cucumber1.1" -- head -1 "$tmp/ode/cut/trace.csv"
# Thesis Figures 4.1 and 4.4 in the simulation: success after a recovery.
expect ode_apple_moved    0 "^1 +put_on_top +success +[0-9.]+s +[1-9] +yes$" -- "$lamrun" --out "$tmp/ode/moved" examples/faults/apple_moved.act
# The scene's error-handling bound and action time: with retries = 0 (thesis Appendix B, "without
# error handling") the moved apple is a failure; an action past its time_limit fails.
sed 's/seed = 1$/seed = 1; retries = 0/' examples/faults/apple_moved.act > "$tmp/apple_moved_plain.act"
expect ode_retries_0      1 "action 1 \(put_on_top\) failed: .*\(after 0 recoveries\)" -- "$lamrun" --out "$tmp/ode/moved_plain" "$tmp/apple_moved_plain.act"
sed 's/seed = 1$/seed = 1; time_limit = 3 s/' examples/faults/apple_moved.act > "$tmp/apple_moved_slow.act"
expect ode_time_limit     1 "put_on_top: it took longer than 3 s of simulated time" -- "$lamrun" --out "$tmp/ode/moved_slow" "$tmp/apple_moved_slow.act"
expect ode_apple_snatched 0 "^1 +put_on_top +success +[0-9.]+s +[1-9] +yes$" -- "$lamrun" --out "$tmp/ode/snatched" examples/faults/apple_snatched.act
# Figures 4.2 and 4.3: the board moved before placing; the apple not where the hand comes down.
expect ode_board_moved  0 "^1 +put_on_top +success +[0-9.]+s +[1-9] +yes$" -- "$lamrun" --out "$tmp/ode/board_moved" examples/faults/board_moved.act
expect ode_apple_slips  0 "^1 +push_by_holding +success +[0-9.]+s +[1-9] +yes$" -- "$lamrun" --out "$tmp/ode/apple_slips" examples/faults/apple_slips.act
expect ode_resumed_at   0 '"resumed_at": 3' -- cat "$tmp/ode/board_moved/report.json"
expect run_kinematic    0 "chained: success in" -- "$lamrun" --backend kinematic --out "$tmp/run" examples/chained.act
expect salad_kinematic  0 "salad: success in" -- "$lamrun" --backend kinematic --out "$tmp/salad" examples/salad.act
# The main job (make run): the salad in the simulation, every action by its SEC.
expect salad_ode        0 "salad: success in" -- "$lamrun" --out "$tmp/salad_ode" examples/salad.act
expect salad_ode_secs   0 "^5$" -- grep -c '"sec_match": true' "$tmp/salad_ode/report.json"
expect salad_ode_pieces 0 "cucumber1.1" -- head -1 "$tmp/salad_ode/trace.csv"
# The spoon stirs inside the bowl (13 cm, 8 cm high): nearly all the circle long (9 samples in 10)
# its centre is within the walls and at most 1.5 cm over the rim (the head is tipped 60°: its
# lowest point, 2.5 cm under its centre, is then at least 1 cm in).
inside_bowl='NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["action"] == 5 && $c["primitive"] == "arm_move_periodic" {
    n++; dx = $c["obj_spoon1_x"] - $c["obj_bowl1_x"]; dy = $c["obj_spoon1_y"] - $c["obj_bowl1_y"]
    if ($c["obj_spoon1_z"] < $c["obj_bowl1_z"] + 0.055 && dx * dx + dy * dy < 0.125 * 0.125) k++ }
  END { print (n > 0 && k >= 0.9 * n ? "inside" : "outside"), k + 0, "of", n + 0 }'
expect salad_ode_stir   0 "^inside [0-9]+ of [0-9]+$" -- awk -F, "$inside_bowl" "$tmp/salad_ode/trace.csv"
# Thesis Table B.10: a spoon whose head goes through the cup's opening stirs in it; one whose
# head is wider is held back on the rim, and stir fails for that reason.
expect ode_stir_fits    0 "fits: success in" -- "$lamrun" --out "$tmp/ode/stir_fits" examples/stir_cups.act fits
expect ode_stir_too_big 1 "too_big: FAILURE" -- "$lamrun" --out "$tmp/ode/stir_too_big" examples/stir_cups.act too_big
expect ode_stir_too_big_why 0 "was held back: spoon1 got -?[0-9.]+ cm under cup1's top" -- grep -oE "was held back: spoon1 got -?[0-9.]+ cm under cup1's top" "$tmp/ode/stir_too_big/report.json"
expect run_report       0 '"outcome": "success"' -- cat "$tmp/run/report.json"
expect run_plots        0 'id="sec_3_1"' -- cat "$tmp/run/timeline.svg"
expect run_trajectory   0 'id="trajectory"' -- cat "$tmp/run/trajectory.svg"
expect run_trace        0 "^t,action,column,primitive,ee_x,ee_y,ee_z,ee_qw,ee_qx,ee_qy,ee_qz,goal_x,goal_y,goal_z,hand_q0" -- head -1 "$tmp/run/trace.csv"
expect run_json         0 '^\{"action":1,"actions":3' -- "$lamrun" --backend kinematic --json --out "$tmp/run2" examples/chained.act
printf 'import "std.act"\nscene s { }\ntask a in s { }\ntask b in s { }\n' > "$tmp/two.act"
expect run_which_task   2 "has 2 tasks; name the one to run" -- "$lamrun" "$tmp/two.act"
expect run_unknown_task 2 "has no task 'c'" -- "$lamrun" "$tmp/two.act" c
expect act_path         0 "^ok:" -- "$lamrun" --act-path actions check examples/chained.act
expect act_path_after   0 "^$" -- "$lamrun" check --act-path actions --act-path robots examples/chained.act --quiet

expect plugins_standard 0 "primitive +arm_move +.*liblam_primitives.so" -- "$lamrun" plugins
expect plugins_found    0 "primitive +test_broken" -- "$lamrun" plugins --plugin-path "$test_plugins"
expect plugins_refused  0 "liblam_test_wrong_version.so: built for plugin API version 999" -- "$lamrun" plugins --plugin-path "$test_plugins"
printf 'action w {\n  category with_main_support / main_only\n  roles manipulator, main, main_support\n  sec {\n    manipulator, main : N T N\n    main, main_support : T T T\n  }\n  primitives {\n    1: test_broken()\n    2: arm_move(free)\n  }\n}\n' > "$tmp/wave.act"
expect check_plugin_primitive 0 "^ok:" -- "$lamrun" check --plugin-path "$test_plugins" "$tmp/wave.act"
expect check_no_plugin  1 "no plugin provides the primitive 'test_broken'" -- "$lamrun" check "$tmp/wave.act"

# Every campaign the project ships loads.
for campaign in examples/campaigns/*.act; do
  expect "campaign_$(basename "$campaign" .act)" 0 "^ok:.* [1-9][0-9]* campaigns$" -- "$lamrun" check "$campaign"
done

# Every benchmark example of thesis Table 2.6 runs to Success on the kinematic backend.
for example in examples/benchmarks/*.act; do
  name=$(basename "$example" .act)
  expect "benchmark_$name" 0 ": success in" -- "$lamrun" --backend kinematic --out "$tmp/bench/$name" "$example"
done
# The second standard robot runs the same files with no edit (--robot panda). In the simulation,
# the Table 2.6 actions its gripper can do succeed with their SECs (docs/robots.md has the table,
# and why 8 cm apples do not fit an 8 cm gripper); on the kinematic backend all of them. The
# pushes by holding turn the side its hold leaves open (opens = (1, 0, 0)) to the neighbour.
for name in cut poke push_apart push_by_holding push_together put_on_top stir take_down; do
  expect "panda_ode_$name" 0 "$name: success in" -- "$lamrun" --robot panda --out "$tmp/panda/$name" "examples/benchmarks/$name.act"
done
expect panda_ode_secs   0 "^8$" -- bash -c "grep -l '\"sec_match\": true' $tmp/panda/*/report.json | wc -l"
expect panda_ode_trace  0 "^t,.*,hand_q0,grasped," -- head -1 "$tmp/panda/cut/trace.csv"
for example in examples/benchmarks/*.act; do
  name=$(basename "$example" .act)
  expect "panda_kinematic_$name" 0 ": success in" -- "$lamrun" --backend kinematic --robot panda --out "$tmp/panda_k/$name" "$example"
done
expect panda_kinematic_salad   0 "salad: success in" -- "$lamrun" --backend kinematic --robot panda --out "$tmp/panda_k/salad" examples/salad.act
expect panda_kinematic_chained 0 "chained: success in" -- "$lamrun" --backend kinematic --robot panda --out "$tmp/panda_k/chained" examples/chained.act
# A robot that lacks a grasp type an action needs is refused by check and by a run, naming both.
cat > "$tmp/clamp.act" <<EOF
import "std.act"
robot clamp {
  arm  = franka_panda(urdf = "$PWD/robots/franka_panda/panda.urdf")
  hand = franka_hand(urdf = "$PWD/robots/franka_hand/hand.urdf", fingers = 2, tactile = none)
  preshape = power(q = (4 cm), close = (-1))
}
scene desk { robot lwr_sdh
  object apple1 : red_apple at (0.5, 0.0) }
task t in desk { poke(main = apple1) }
EOF
expect check_scene_robot 0 "^ok:" -- "$lamrun" check "$tmp/clamp.act"
expect check_robot_lacks_grasp 1 "clamp.act:9:18: error: poke uses grasp type 'point', which robot clamp does not declare \(it has power\)" -- "$lamrun" check --robot clamp "$tmp/clamp.act"
expect run_robot_lacks_grasp 2 "poke uses grasp type 'point', which robot clamp does not declare" -- "$lamrun" --robot clamp "$tmp/clamp.act"
expect check_unknown_robot 2 "no robot 'nosuch' is declared" -- "$lamrun" check --robot nosuch "$tmp/clamp.act"
printf 'import "std.act"\nrobot r { hand = h(urdf = "h.urdf", fingers = 2.5, touch = pads) }\n' > "$tmp/hand_settings.act"
expect check_hand_settings 1 "hand_settings.act:2:37: error: 'fingers' must be a whole number" -- "$lamrun" check "$tmp/hand_settings.act"
expect check_hand_unknown  1 "unknown setting 'touch' of the hand; it takes urdf, fingers, tactile" -- "$lamrun" check "$tmp/hand_settings.act"
# Frames (docs/dsl.md): arm_move aims at a frame of its target; a name no shape has and no class
# declares is refused at the argument; a class's declared frame must be a length vector.
printf 'import "std.act"\naction nudge {\n  category with_main_support / main_only\n  roles manipulator, main, main_support\n  sec {\n    manipulator, main : N T N\n    main, main_support : T T T\n  }\n  primitives {\n    1: arm_move(main, from = tpo)\n    2: arm_move(free)\n  }\n}\n' > "$tmp/frame_name.act"
expect check_frame_name  1 "frame_name.act:10:23: error: 'from' must be a frame: center, top, bottom, rest, handle, head, grip, not 'tpo' \(did you mean 'top'\?\)" -- "$lamrun" check "$tmp/frame_name.act"
printf 'import "std.act"\nclass peeler : knife { frame = top(at = (1 cm, 0, 0)) }\nclass ladle : spoon { frame = lip(at = (1 cm, 0)) }\n' > "$tmp/frame_class.act"
expect check_frame_shape 1 "frame_class.act:2:32: error: frame 'top' is one every shape has" -- "$lamrun" check "$tmp/frame_class.act"
expect check_frame_at    1 "frame_class.act:3:31: error: frame 'lip' needs at = \(x, y, z\)" -- "$lamrun" check "$tmp/frame_class.act"
# A robot is a drop-in: a folder with its models and NAME.act on the library path, found by
# --robot NAME with no import (docs/robots.md); the toy robot runs library examples as they are.
for name in poke push_with_grasp take_down; do
  expect "toy_robot_$name" 0 "$name: success in" -- "$lamrun" --act-path tests/robots/toy --robot toy --out "$tmp/toy/$name" "examples/benchmarks/$name.act"
done
expect toy_robot_check   0 "^ok:" -- "$lamrun" check --act-path tests/robots/toy --robot toy examples/benchmarks/poke.act
expect two_joint_arm     2 "robot two_joints: its arm .*toy_planar/arm.urdf has 2 moving joints; .* needs at least 6" -- "$lamrun" --act-path tests/robots/toy --robot two_joints --out "$tmp/toy/two" examples/benchmarks/poke.act
# The robot where the scene puts it: one base for the world and the primitives. The cube is 0.95 m
# from the origin but 0.65 m from the base at (0.3, 0, 0): in reach.
printf 'import "std.act"\nscene moved { robot lwr_sdh at (0.3, 0.0, 0)\n  object c : small_cube at (0.95, 0.0) }\ntask t in moved { poke(main = c) }\n' > "$tmp/placed.act"
expect robot_placed_by_scene 0 "t: success in" -- "$lamrun" --out "$tmp/placed" "$tmp/placed.act"
# Ctrl-C during a run: exit 130, and the report says interrupted (the trace and plots are written).
total=$((total + 1))
"$lamrun" --quiet --out "$tmp/interrupted" examples/salad.act & run_pid=$!
sleep 3; kill -INT $run_pid; wait $run_pid; rc=$?
if [[ $rc -eq 130 ]] && grep -q '"outcome": "interrupted"' "$tmp/interrupted/report.json" && [[ -s $tmp/interrupted/trace.csv ]]; then
  echo "ok   run_interrupted"; else echo "FAIL run_interrupted: exit $rc"; failures=$((failures + 1)); fi

# Campaigns (docs/campaigns.md): trials in parallel processes, results as the contract says.
expect bench_kinematic  0 "^table_2_6: [0-9]+ of 10 trials succeeded" -- "$lamrun" bench examples/campaigns/table_2_6.act --trials 1 --backend kinematic -j 2 --out "$tmp/bench_k"
# All ten, the box pushed by holding 42 cm from a turned pose too: pressed with 15 N, the pads
# drag it (with 8 N they slid over its top; docs/simulation.md, "Holding from the top").
expect bench_ode        0 "^table_2_6: 10 of 10 trials succeeded" -- "$lamrun" bench examples/campaigns/table_2_6.act --trials 1 -j 2 --out "$tmp/bench"
expect bench_box_push   0 "^\| 9 \| \`push_by_holding\(main = box, goal = free\)\` \| 1 of 1 \|" -- cat "$tmp/bench/summary.md"
expect bench_results    0 '"campaign": "table_2_6"' -- cat "$tmp/bench/results.json"
expect bench_trial_keys 0 '"outcome": "success"' -- cat "$tmp/bench/results.json"
expect bench_csv        0 "^case,action,trial,seed,outcome,cause,sim_time,wall_time$" -- cat "$tmp/bench/results.csv"
expect bench_summary    0 "^\| 3 \| \`cut\(tool = yellow_knife, main = cucumber on cutting_board\)\` \| 1 of 1 \| 3 of 3 \|$" -- cat "$tmp/bench/summary.md"
expect bench_affordance 0 "^\| cutting_board \| cut \| \(placed under\) \| 1 of 1 \|" -- cat "$tmp/bench/affordances.md"
expect bench_trial_dir  0 '"task": "trial"' -- cat "$tmp/bench/trials/c03-t001/report.json"
expect bench_rerun      0 "trial: success" -- "$lamrun" --out "$tmp/rerun" "$tmp/bench/trials/c03-t001/trial.act"
expect bench_same_draw  0 "^$" -- bash -c "\"$lamrun\" bench examples/campaigns/table_2_6.act --trials 1 --backend kinematic -q --out \"$tmp/bench_k2\" && diff -r --exclude='*.json' --exclude='*.csv' --exclude='*.svg' --exclude='*.html' --exclude='log.txt' --exclude='wall_time' --exclude='*.md' \"$tmp/bench_k/trials\" \"$tmp/bench_k2/trials\""
expect bench_json       0 '^\{"campaign":"table_2_6","event":"result","outcome":"done","outputs":.*"total":10\}$' -- bash -c "\"$lamrun\" bench examples/campaigns/table_2_6.act --trials 1 --backend kinematic --json --out \"$tmp/bench_json\" 2>/dev/null | tail -1"
expect bench_json_only  0 "^0$" -- bash -c "\"$lamrun\" bench examples/campaigns/table_2_6.act --trials 1 --backend kinematic --json --out \"$tmp/bench_json2\" 2>/dev/null | grep -v '^{.*}$' | wc -l"
# --retries overrides the campaign's: 0 measures without error handling, as thesis Appendix B did.
expect bench_retries    0 "^Seed 1, without recoveries \(retries = 0\), " -- bash -c "\"$lamrun\" bench examples/campaigns/table_2_6.act --trials 1 --backend kinematic --retries 0 -q --out \"$tmp/bench_r0\" && cat \"$tmp/bench_r0/summary.md\""
expect bench_retries_trial 0 "; seed = [0-9]+; retries = 0$" -- cat "$tmp/bench_r0/trials/c01-t001/trial.act"
expect bench_retries_json 0 '"retries": 0,' -- cat "$tmp/bench_r0/results.json"
# A local campaign's directory can be merged again (each trial left its exit code, as on Slurm).
expect bench_merge_local 0 "^$" -- bash -c "cp \"$tmp/bench_r0/results.csv\" \"$tmp/bench_r0.csv\" && \"$lamrun\" bench --merge \"$tmp/bench_r0\" -q && diff \"$tmp/bench_r0.csv\" \"$tmp/bench_r0/results.csv\""
expect bench_retries_bad 2 "--retries: Value -1 not in range 0 to 100" -- "$lamrun" bench examples/campaigns/table_2_6.act --retries -1
expect bench_no_campaign 2 "poke.act has no campaign; write one" -- "$lamrun" bench examples/benchmarks/poke.act
expect bench_unknown    2 "has no campaign 'table26' \(did you mean 'table_2_6'\?\)" -- "$lamrun" bench examples/campaigns/table_2_6.act table26

# What a new user trips over (docs/dsl.md, "Common mistakes"): scenes checked before anything
# moves, messages that name things, flags that do what they say.
printf 'import "std.act"\nscene s {\n  robot lwr_sdh\n  object apple1 : red_apple at (2.0, 0)\n  object apple2 : green_apple at (0.5, 0.1)\n  object apple3 : green_apple at (0.5, 0.13)\n  object far : small_cube at (0.9, 0.1)\n}\ntask t in s {\n  pick_and_place(main = apple2, primary = table, secondary = table, goal = (1.5, 0.2))\n  poke(main = far)\n}\n' > "$tmp/misplaced.act"
expect check_off_table  1 "misplaced.act:4:32: error: apple1 at \(2.00, 0.00\) is off the table \(its top spans x -0.30 to 1.30 m, y -0.60 to 0.60 m\)" -- "$lamrun" check "$tmp/misplaced.act"
expect check_overlap    1 "misplaced.act:6:34: error: apple3 at \(0.50, 0.13\) overlaps apple2 at \(0.50, 0.10\): it would rest on apple2's edge" -- "$lamrun" check "$tmp/misplaced.act"
expect check_reach      1 "misplaced.act:7:30: error: far is out of reach: 0.91 m from the base of lwr_sdh, which reaches 0.85 m" -- "$lamrun" check "$tmp/misplaced.act"
expect check_reach_note 1 "misplaced.act:11:3: note: poke takes far here" -- "$lamrun" check "$tmp/misplaced.act"
expect check_goal_off   1 "misplaced.act:10:76: error: goal \(1.50, 0.20\) is off the table" -- "$lamrun" check "$tmp/misplaced.act"
expect run_checks_scene 2 "apple1 at \(2.00, 0.00\) is off the table" -- "$lamrun" --out "$tmp/misplaced" "$tmp/misplaced.act"
printf 'import "std.act"\nscene s {\n  robot lwr_sdh\n  object apple1 : red_apple at (0.5, 0)\n}\ntask t in s {\n  poke(main = apple1)\n  fault when action 1 column 1 : move(apple1, to = (0.8, 0.35))\n}\n' > "$tmp/moved_away.act"
# The arm aims where the apple was, misses, and the new picture finds it out of reach: one
# recovery, then the failure at once (a retry cannot bring it nearer).
expect run_unreachable  1 "column 1: arm_move\(main\) to apple1: 0.87 m from the base, the arm reaches 0.85 m \(not retried" -- "$lamrun" --backend kinematic --out "$tmp/moved_away" "$tmp/moved_away.act"
expect run_unreachable_retries 0 '"retries": 1,' -- cat "$tmp/moved_away/report.json"
printf 'import "std.act"\nscene s {\n  robot lwr_sdh\n  object apple1 : red_apple at (0.5, 0)\n}\ntask t in s {\n  poke(main = apple1)\n  fault when action 1 column 1 : move(apple1, to = (0.5, 0.0, -0.5))\n}\n' > "$tmp/fell.act"
expect run_fell_explained 1 "constant relation 'main, main_support' changed to N in column 1 \(expected T\) \(apple1 rests on nothing: it fell off the table at \(0.50, 0.00\)\)" -- "$lamrun" --backend kinematic --out "$tmp/fell" "$tmp/fell.act"
sed 's/move(apple1, to = (0.5, 0.0, -0.5))/remove(apple1)/' "$tmp/fell.act" > "$tmp/gone.act"
expect run_absent_explained 1 "relation 'manipulator, main' changed to A in column 1: column 1 expects N and column 2 expects T \(apple1 is not seen: it was taken away" -- "$lamrun" --backend kinematic --out "$tmp/gone" "$tmp/gone.act"
printf 'scene s {\n  robot lwr_sdh\n  object apple1 : red_apple at (0.5, 0)\n}\n' > "$tmp/no_import.act"
expect check_std_hint   1 "no_import.act:2:9: error: unknown robot 'lwr_sdh' \(the standard library is not loaded: add import \"std.act\"\)" -- "$lamrun" check "$tmp/no_import.act"
printf 'import "std.act"\nscene s { robot lwr_sdh; object apple1 : red_apple at (0.5, 0) }\naction tap {\n  category with_main_support / main_only\n  roles manipulator, main, main_support\n  sec {\n    manipulator, main : N T N\n    main, main_support : T T T\n  }\n  primitives {\n    1: hand_preshape(pointy), arm_move(main, from = top)\n    2: arm_move(free)\n  }\n}\ntask t in s { tap(main = apple1) }\n' > "$tmp/preshape.act"
expect check_preshape_at_call 1 "preshape.act:11:22: error: grasp type 'pointy' is not one of robot lwr_sdh's \(it has power, precision, hold, pinch, point, fist\) \(did you mean 'point'\?\)" -- "$lamrun" check "$tmp/preshape.act"
expect check_preshape_note 1 "preshape.act:15:15: note: tap is run here on robot lwr_sdh" -- "$lamrun" check "$tmp/preshape.act"
printf 'import "std.act"\naction lift_off {\n  category without_main_support / primary_is_secondary\n  roles manipulator, main, primary, secondary = primary\n  sec {\n    manipulator, main : N T T N\n    main, primary     : T T N T\n  }\n  primitives {\n    1: hand_preshape(), arm_move(main), hand_grasp()\n    2: arm_move(main, offset = (0, 0, 10 cm))\n    3: arm_move(main, pose = initial), hand_release()\n  }\n}\n' > "$tmp/same_role.act"
expect check_same_role  0 "^ok:" -- "$lamrun" check "$tmp/same_role.act"
: > "$tmp/empty.act"
expect run_empty_file   2 "empty.act has no task; write one" -- "$lamrun" "$tmp/empty.act"
head -c 2000 "$lamrun" > "$tmp/binary.act"
expect check_binary     1 "^$tmp/binary.act: error: not a text file \(a NUL byte at line 1" -- "$lamrun" check "$tmp/binary.act"
expect check_binary_one_line 0 "^2$" -- bash -c "\"$lamrun\" check \"$tmp/binary.act\" 2>&1 | wc -l"
printf 'import "std.act"\nscene s { robot lwr_sdh; object apple1 : red_apple at (0.5, 0) }\ntask t in s { poke(main = apple1) }\n' > "$tmp/ok.act"
expect quiet_failure_reason 1 "^lamrun: t: failure: action 1 \(poke\) failed: .*fell off the table" -- "$lamrun" --quiet --backend kinematic --out "$tmp/fell_q" "$tmp/fell.act"
expect quiet_success_silent 0 "^$" -- "$lamrun" --quiet --backend kinematic --out "$tmp/ok_q" "$tmp/ok.act"
total=$((total + 1))
json_out=$("$lamrun" --json --backend kinematic --out "$tmp/ok_json" "$tmp/ok.act" 2>/dev/null)
# Only JSON objects on stdout: progress lines first, the result last.
if [[ -n $json_out ]] && ! grep -qv '^{.*}$' <<<"$json_out" && head -1 <<<"$json_out" | grep -q '"event":"progress"' &&
   tail -1 <<<"$json_out" | grep -q '"event":"result".*"outcome":"success".*"reason":null' &&
   tail -1 <<<"$json_out" | grep -q '"report":"[^"]*report.json"'; then
  echo "ok   json_only_json"; else echo "FAIL json_only_json"; echo "$json_out" | tail -3; failures=$((failures + 1)); fi
expect json_summary_on_stderr 0 "t: success in" -- bash -c "\"$lamrun\" --json --backend kinematic --out \"$tmp/ok_json2\" \"$tmp/ok.act\" 2>&1 >/dev/null"
expect run_png          0 "^ok$" -- bash -c "\"$lamrun\" --quiet --png --backend kinematic --out \"$tmp/png\" \"$tmp/ok.act\" && for f in timeline trajectory; do [[ \$(head -c 4 \"$tmp/png/\$f.png\" | tail -c 3) == PNG ]] || exit 1; done && echo ok"
expect plot_png         0 "^ok$" -- bash -c "rm \"$tmp/png/\"*.png && \"$lamrun\" plot \"$tmp/png\" && test -s \"$tmp/png/timeline.png\" && test -s \"$tmp/png/trajectory.png\" && echo ok"
expect plot_no_run_dir  2 "lamrun plot: $tmp has no timeline.svg or trajectory.svg" -- "$lamrun" plot "$tmp"
# A released object that rolls off is not a success: the orange set on the apple's crest stays
# there; nudged by 1 cm as the hand lets go, it rolls off onto the table within the settling time.
printf 'import "std.act"\nscene s {\n  robot lwr_sdh\n  object orange1 : orange at (0.45, -0.15)\n  object apple1 : red_apple at (0.5, 0.1)\n}\ntask t in s {\n  put_on_top(main = orange1, primary = table, secondary = apple1)\n}\n' > "$tmp/balanced.act"
expect run_balanced     0 "t: success in" -- "$lamrun" --out "$tmp/balanced" "$tmp/balanced.act"
printf 'import "std.act"\nscene s {\n  robot lwr_sdh\n  object orange1 : orange at (0.45, -0.15)\n  object apple1 : red_apple at (0.5, 0.1)\n}\ntask t in s {\n  put_on_top(main = orange1, primary = table, secondary = apple1)\n  fault when action 1 column 5 : move(orange1, by = (0, 1 cm, 0))\n}\n' > "$tmp/rolls_off.act"
expect run_rolls_off    1 "the end state did not hold: within 0.5 s of reaching column 5, relation 'main, primary' became T \(column 5 expects N\)" -- "$lamrun" --out "$tmp/rolls_off" "$tmp/rolls_off.act"
# Put on top into a vessel: what fits through the bucket's opening is set down on its floor
# (the frame `rest`), not held in the opening under the rim (thesis Table B.5 no. 3).
printf 'import "std.act"\nscene s {\n  robot lwr_sdh\n  object orange1 : orange at (0.4442, -0.0790) yaw 3.66 deg\n  object bucket1 : orange_bucket at (0.5287, 0.1684) yaw 7.47 deg\n}\ntask t in s {\n  put_on_top(main = orange1, primary = table, secondary = bucket1)\n}\n' > "$tmp/into_bucket.act"
expect run_into_bucket  0 "t: success in" -- "$lamrun" --out "$tmp/into_bucket" "$tmp/into_bucket.act"
# Every executed action leaves its action data table (docs/adt.md), read back strictly.
expect adt_written      0 "01_put_on_top.xml: ok: put_on_top\(main = cucumber1, primary = table, secondary = board1\), 4 chunks, success" -- "$lamrun" adt check "$tmp/ode/put_on_top/adt/01_put_on_top.xml"
expect adt_tool         0 "<name>spoon1</name>" -- grep -A1 "<tool>" "$tmp/ode/stir/adt/01_stir.xml"
expect adt_offset       0 '<offset role="main" object="cucumber1">' -- cat "$tmp/ode/put_on_top/adt/01_put_on_top.xml"
expect adt_failure      0 "ok: cut\(tool = knife1, main = cup1\), [0-9] chunks?, failure" -- "$lamrun" adt check "$tmp/ode/cut_cup/adt/01_cut.xml"
expect adt_chained      0 "^3 action data tables$" -- "$lamrun" adt list "$tmp/ode/chained"
expect adt_list         0 "^put_on_top +main = cucumber1 \(cucumber\), primary = table \(kitchen_table\), secondary = board1 \(gray_board\) +success" -- "$lamrun" adt list "$tmp/ode/put_on_top"
sed 's|<grasp_ungrasp>grasp</grasp_ungrasp>|<grasp_ungrasp>squeeze</grasp_ungrasp>|' "$tmp/ode/put_on_top/adt/01_put_on_top.xml" > "$tmp/broken_adt.xml"
expect adt_broken       2 "broken_adt.xml:[0-9]+: <grasp_ungrasp>: 'squeeze' is none of grasp, ungrasp, none" -- "$lamrun" adt check "$tmp/broken_adt.xml"
mkdir -p "$tmp/adt_db" && cp "$tmp/broken_adt.xml" "$tmp/ode/put_on_top/adt/01_put_on_top.xml" "$tmp/adt_db/"
expect adt_list_broken  2 "1 action data table, 1 broken" -- "$lamrun" adt list "$tmp/adt_db"
expect adt_list_nodir   2 "nowhere is not a folder" -- "$lamrun" adt list "$tmp/nowhere"
expect adt_check_none   2 "cannot be read" -- "$lamrun" adt check "$tmp/nowhere.xml"
expect help_own_options 0 "^ok$" -- bash -c "\"$lamrun\" check --help | grep -q -- --backend && echo leaked || echo ok"
expect help_list_options 0 "^ok$" -- bash -c "\"$lamrun\" list --help | grep -q -- '--seed\|--out\|--quiet' && echo leaked || echo ok"
expect help_backend_name 0 "--backend NAME +the world a run acts in: ode, or kinematic for fast dry runs \(default: ode\)" -- "$lamrun" --help

# Every library action has an example (the benchmarks, or examples/library/) that runs to Success
# without a recovery and with the SEC it defines.
for example in examples/library/*.act; do
  name=$(basename "$example" .act)
  expect "library_$name" 0 "^1 +$name +success .* 0 +yes$" -- "$lamrun" --backend kinematic --out "$tmp/lib/$name" "$example"
done
total=$((total + 1))
missing=$("$lamrun" list | awk '/^      [a-z_]+ /{print $1}' | while read -r a; do
  [[ -f examples/benchmarks/$a.act || -f examples/library/$a.act ]] || echo "$a"; done)
if [[ -n $missing ]]; then echo "FAIL library_examples: no example for" $missing; failures=$((failures + 1));
else echo "ok   library_examples"; fi

# The examples in the README and the language guide are real, checked files.
sed -n '/^import "std.act"/,/^task tap_it/p' README.md > "$tmp/readme.act"
expect readme_example   0 "^ok: 9 files, 32 actions" -- "$lamrun" check "$tmp/readme.act"
sed -n '/^action put_on_top "Put on top" {/,/^}/p' docs/dsl.md > "$tmp/dsl_action.act"
expect dsl_md_action    0 "^ok: 1 file, 1 actions" -- "$lamrun" check "$tmp/dsl_action.act"
# The language guide's example is the library's own put_on_top, word for word.
expect dsl_md_is_library 0 "^$" -- bash -c "diff <(sed -n '/^action put_on_top \"Put on top\" {/,/^}/p' actions/without_main_support.act) \"$tmp/dsl_action.act\""

echo "$((total - failures)) passed, $failures failed"
[[ $failures -eq 0 ]]
