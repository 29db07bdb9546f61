#!/usr/bin/env bash
# lamrun plan (docs/planning.md) as a user runs it: thesis Figure 4.5's plans from the scene as the
# simulation's perception sees it; bad goals and unreachable ones exit 2; the PDDL written; and
# with --run the plan acted in the simulation: the step that puts the green apple on the occupied
# box fails for that physical reason, the apple is put back, lam plans again, learns the missing
# precondition, and with it imported the next plan is right at the first try. The teacher is
# tried from a file and from the terminal.
set -u
lamrun=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

source "$(dirname "$0")/expect.sh"

apples=examples/planning/apples_box.act
only="--actions put_on_top,take_down"
expect plan_figure_4_5  0 "^1 put_on_top\(main = green, primary = table, secondary = box1\)" -- "$lamrun" plan $apples apples_swapped $only
expect plan_second_step 0 "^2 take_down\(main = red, primary = box1, secondary = table\)" -- "$lamrun" plan $apples apples_swapped $only
expect plan_every_action 0 "^2 take_down\(main = red, primary = box1, secondary = table\)" -- "$lamrun" plan $apples apples_swapped
expect plan_actions_order 0 "^1 take_down\(main = red, primary = box1, secondary = table\)" -- "$lamrun" plan examples/chained.act apples_swapped --actions take_down,put_on_top --max-length 2
expect plan_unknown_goal 2 "has no goal 'apples_swaped' \(did you mean 'apples_swapped'\?\)" -- "$lamrun" plan examples/chained.act apples_swaped
expect plan_unknown_action 2 "--actions: no action 'put_ontop' \(did you mean 'put_on_top'\?\)" -- "$lamrun" plan examples/chained.act apples_swapped --actions put_ontop
printf 'import "std.act"\nscene s { robot lwr_sdh\n  object box1 : box at (0.55, 0.10)\n  object red : red_apple at (0.55, 0.10, 0.14) }\ngoal odd in s { touching(red, box1); !touching(box1, red) }\ngoal done in s { touching(red, box1) }\ngoal red_on_table in s { touching(red, table); !touching(red, box1) }\n' > "$tmp/goals.act"
printf 'import "std.act"\nscene s { robot lwr_sdh\n  object red : red_apple at (0.55, 0.10) }\ngoal stranger in s { touching(red, pear) }\n' > "$tmp/stranger.act"
expect plan_contradiction 2 "goal odd asks for touching\(red, box1\) and !touching\(box1, red\): no state has both" -- "$lamrun" plan "$tmp/goals.act" odd
expect plan_unknown_object 2 "stranger.act:4:[0-9]+: error: scene s has no object 'pear'" -- "$lamrun" plan "$tmp/stranger.act" stranger
expect plan_holds_already 0 "goal done holds already" -- "$lamrun" plan "$tmp/goals.act" done
expect plan_one_step    0 "^1 [a-z_]+\(main = red, " -- "$lamrun" plan "$tmp/goals.act" red_on_table --backend kinematic
expect plan_none        2 "no plan of at most 1 actions reaches goal apples_swapped" -- "$lamrun" plan examples/chained.act apples_swapped --max-length 1
expect plan_pddl        0 "wrote $tmp/pddl/domain.pddl and $tmp/pddl/problem.pddl" -- "$lamrun" plan examples/chained.act apples_swapped $only --pddl "$tmp/pddl"
expect plan_pddl_domain 0 "^  \(:action take_down$" -- cat "$tmp/pddl/domain.pddl"
expect plan_pddl_problem 0 "\(:init .*\(touching box1 red\) \(touching red box1\)" -- cat "$tmp/pddl/problem.pddl"

# Typing from the classes and the campaigns: no apple is a tool (they are not long), and none is
# cut (the campaigns never saw one cut); the PDDL says so with static predicates.
expect plan_typing_pddl 0 "\(allowed-cut-tool \?tool\)" -- bash -c "'$lamrun' plan $apples apples_swapped --pddl '$tmp/typed' > /dev/null && cat '$tmp/typed/domain.pddl'"
expect plan_typing_no_apple_tool 0 "^0$" -- bash -c "grep -c 'allowed-cut-tool green\|allowed-cut-tool red' '$tmp/typed/problem.pddl' || true"
printf '[{"class": "box"}]\n' > "$tmp/bad_affordances.json"
expect plan_bad_affordances 2 "bad_affordances.json: entry 1" -- "$lamrun" plan $apples apples_swapped --affordances "$tmp/bad_affordances.json"

# --run, no teacher: the failed step is planned around, and its precondition learned.
expect run_fails_first  1 "step 1: put_on_top\(main = green, primary = table, secondary = box1\)
  failed: .*relation 'main, secondary' is N, column 4 expects T" -- "$lamrun" plan $apples apples_swapped $only --run --out "$tmp/run1" --learn "$tmp/learned.act"
expect run_report       0 '"reached": true' -- cat "$tmp/run1/report.json"
expect run_put_back     0 '"action": "put_back"' -- cat "$tmp/run1/report.json"
expect run_steps        0 "^3$" -- python3 -c "import json; print(len(json.load(open('$tmp/run1/report.json'))['plan']['steps']))"
expect run_replay       0 "" -- test -s "$tmp/run1/replay.html"
expect run_learned      0 "^pre put_on_top \{ !touching\(other, secondary\) \}" -- cat "$tmp/learned.act"
# With what was learned imported, the first plan is the one that works, and it does.
printf 'import "%s/%s"\nimport "%s/learned.act"\n' "$PWD" $apples "$tmp" > "$tmp/next.act"
expect learned_plan     0 "^1 take_down\(main = red, primary = box1, secondary = table\)" -- "$lamrun" plan "$tmp/next.act" apples_swapped $only
expect learned_run      0 "goal apples_swapped: reached after 2 steps \(0 failed\)" -- "$lamrun" plan "$tmp/next.act" apples_swapped $only --run --out "$tmp/run2" --learn "$tmp/learned2.act"
expect learned_nothing_new 0 "" -- test ! -e "$tmp/learned2.act"

# The same anywhere in the workspace: the box and the green apple drawn at random (seeded, apart,
# within reach), the red apple on the box.
for seed in 101 102; do
  python3 - "$seed" > "$tmp/drawn$seed.act" <<'PY'
import math, random, sys
r = random.Random(int(sys.argv[1]))
while True:
    bx, by, gx, gy = r.uniform(0.42, 0.65), r.uniform(-0.3, 0.3), r.uniform(0.38, 0.65), r.uniform(-0.3, 0.3)
    if math.hypot(bx - gx, by - gy) > 0.22 and max(math.hypot(bx, by), math.hypot(gx, gy)) < 0.72:
        break
print(f"""import "std.act"
scene drawn {{ robot lwr_sdh; noise = 2 mm; seed = {sys.argv[1]}
  object box1 : box at ({bx:.3f}, {by:.3f})
  object red : red_apple at ({bx:.3f}, {by:.3f}, 0.14)
  object green : green_apple at ({gx:.3f}, {gy:.3f}) }}
goal swapped in drawn {{ touching(green, box1); !touching(red, box1); touching(red, table); !touching(green, table) }}""")
PY
  expect drawn_$seed 1 "learned: pre put_on_top \{ !touching\(other, secondary\) \}.*goal swapped: reached after 3 steps \(1 failed\)" -- bash -c "'$lamrun' plan '$tmp/drawn$seed.act' swapped $only --run --out '$tmp/drawn$seed' | tr '\n' ' '; exit \${PIPESTATUS[0]}"
done

# The teacher: a file's task, then the terminal (a wrong line is refused and asked again).
expect teacher_file     1 "step 2 \(teacher\): take_down\(main = red, primary = box1, secondary = table\)" -- "$lamrun" plan $apples apples_swapped $only --run --out "$tmp/run3" --teacher examples/planning/teacher.act
expect teacher_file_learns 0 '"literal": "!touching\(other, secondary\)"' -- cat "$tmp/run3/report.json"
expect teacher_terminal 1 "unknown action 'take_dwn' \(did you mean 'take_down'\?\).*step 2 \(teacher\): take_down\(main = red, primary = box1, secondary = table\)" -- bash -c "printf 'take_dwn(main = red)\ntake_down(main = red, primary = box1, secondary = table)\n' | '$lamrun' plan $apples apples_swapped $only --run --out '$tmp/run4' --teacher - 2>&1 | tr '\n' ' '; exit \${PIPESTATUS[1]}"
# A teacher file may also be bare invocations, one a line; its errors are at its own lines.
printf '# the teacher\ntake_down(main = red, primary = box1, secondary = table)\n' > "$tmp/teacher.txt"
expect teacher_lines    1 "step 2 \(teacher\): take_down\(main = red, primary = box1, secondary = table\)" -- "$lamrun" plan $apples apples_swapped $only --run --out "$tmp/run5" --teacher "$tmp/teacher.txt"
printf 'take_dwn(main = red)\n' > "$tmp/teacher_bad1.txt"
expect teacher_lines_bad1 2 "^$tmp/teacher_bad1.txt:1:1: error: unknown action 'take_dwn'" -- "$lamrun" plan $apples apples_swapped --run --teacher "$tmp/teacher_bad1.txt"
printf 'take_down(main = red, primary = box1, secondary = table)\n  take_down(main = rde)\n' > "$tmp/teacher_bad2.txt"
expect teacher_lines_bad2 2 "^$tmp/teacher_bad2.txt:2:20: error: scene apples_and_box has no object 'rde'" -- "$lamrun" plan $apples apples_swapped --run --teacher "$tmp/teacher_bad2.txt"
printf 'import "%s/%s"\n' "$PWD" $apples > "$tmp/no_task.act"
expect teacher_no_task  2 "it gives no invocation" -- "$lamrun" plan $apples apples_swapped --run --teacher "$tmp/no_task.act"
printf 'import "%s/%s"\ntask t in apples_and_box { take_down(main = rde) }\n' "$PWD" $apples > "$tmp/bad_teacher.act"
expect teacher_bad_file 2 "bad_teacher.act:2:[0-9]+: error: scene apples_and_box has no object 'rde'" -- "$lamrun" plan $apples apples_swapped --run --teacher "$tmp/bad_teacher.act"
expect teacher_needs_run 2 "requires --run|--run is required|needs --run" -- "$lamrun" plan $apples apples_swapped --teacher examples/planning/teacher.act
expect run_no_plan      2 "no plan of at most 1 actions reaches the goal from scene apples_and_box" -- "$lamrun" plan $apples apples_swapped --run --max-length 1 --out "$tmp/none"
expect run_no_plan_no_output 0 "" -- test ! -e "$tmp/none"

echo "$((total - failures)) passed, $failures failed"
[[ $failures -eq 0 ]]
