#!/usr/bin/env bash
# lamrun compile (docs/compilation.md) as a user runs it: a database from a run, an instruction
# compiled and executed, broken instructions, scenes and databases refused with exit 2, and the
# fallback to the next candidate when the first one's parameters fail in the simulation.
set -u
lamrun=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

source "$(dirname "$0")/expect.sh"

# The database: one executed shake (a bottle onto a white plate).
expect db_run           0 "shake: success" -- "$lamrun" --out "$tmp/db/shake" examples/library/shake.act
cat > "$tmp/desk.act" <<'ACT'
import "std.act"
scene desk { robot lwr_sdh; noise = 1 mm; seed = 3
  object bottle1 : glass_bottle at (0.5, -0.15)
  object plate1 : green_plate at (0.5, 0.2)
  object cup1 : yellow_cup at (0.35, 0.0) }
ACT
c=(compile --scene "$tmp/desk.act" --adt-db "$tmp/db")
expect compile_parse    0 "^  secondary +plate1 \(green_plate\) +\"the plate\"" -- "$lamrun" "${c[@]}" "Shake the bottle and put it on the plate" -o "$tmp/shake.act"
expect compile_primary  0 "^  primary +table \(kitchen_table\) +\(from what the objects rest on\)" -- "$lamrun" "${c[@]}" "Shake the bottle and put it on the plate" -o "$tmp/shake.act"
expect compile_table    0 "^  1 +2 +arm_move\(main\) +shake +1 +2 +3 +.*01_shake.xml" -- "$lamrun" "${c[@]}" "Shake the bottle and put it on the plate" -o "$tmp/shake.act"
expect compile_ontology 0 "^      ontology: .*put_on_top 1\.1, shake\* 1\.1" -- "$lamrun" "${c[@]}" "Shake the bottle and put it on the plate" -o "$tmp/shake.act"
expect compile_comment  0 "# from shake in .*01_shake.xml \(column 3, primitive 1\), level 3: action \+ main \+ primary" -- cat "$tmp/shake.act"
expect compile_loads    0 "^ok:" -- "$lamrun" check "$tmp/shake.act"
expect compile_default  0 "Wrote $tmp/out/compiled.act" -- "$lamrun" "${c[@]}" "Shake the bottle and put it on the plate" --out "$tmp/out"
"$lamrun" "${c[@]}" "Put the bottle on the plate and push it away from the cup" -o "$tmp/two.act" -q
expect compile_chained  0 "^  push_apart_compiled\(main = bottle1, primary = cup1\)" -- cat "$tmp/two.act"
expect compile_bad_word 2 "at 'quickly' \(word 4\): expected 'and', a preposition" -- "$lamrun" "${c[@]}" "Shake the bottle quickly"
expect compile_caret    2 "^                   \^$" -- "$lamrun" "${c[@]}" "Shake the bottle quickly"
expect compile_no_verb  2 "at 'Fly' \(word 1\): expected an action of the ontology" -- "$lamrun" "${c[@]}" "Fly the bottle to the plate"
expect compile_missing  2 "scene desk has no object called 'wastebasket'" -- "$lamrun" "${c[@]}" "Drop the bottle into the wastebasket"
expect compile_no_role  2 "drop \(Drop\) needs a secondary: name it with 'onto the …' or 'into the …'" -- "$lamrun" "${c[@]}" "Drop the bottle"
expect compile_no_scene 2 "desk.act has no scene 'kitchen'" -- "$lamrun" compile --scene "$tmp/desk.act:kitchen" --adt-db "$tmp/db" "Shake the bottle"
expect compile_no_db    2 "nowhere is not a folder" -- "$lamrun" compile --scene "$tmp/desk.act" --adt-db "$tmp/nowhere" "Shake the bottle"
mkdir -p "$tmp/broken_db"
sed 's/<ended>done</<ended>finished</' "$tmp/db/shake/adt/01_shake.xml" > "$tmp/broken_db/01_shake.xml"
expect compile_broken_db 2 "01_shake.xml:[0-9]+: <ended>: 'finished' is none of" -- "$lamrun" compile --scene "$tmp/desk.act" --adt-db "$tmp/broken_db" "Shake the bottle"
expect compile_broken_why 2 "the database has 1 broken ADT \(lamrun adt check names them\)" -- "$lamrun" compile --scene "$tmp/desk.act" --adt-db "$tmp/broken_db" "Shake the bottle"
expect compile_help     0 "--adt-db DIR" -- "$lamrun" compile --help

# The fallback (thesis 3.5): a better-ranked experience (the same classes as the scene's) whose
# grasp closes 30 cm above the bottle fails column 1 in the simulation; the second attempt takes
# column 1 from the next candidate and succeeds; the executed ADT joins the database.
mkdir -p "$tmp/db2"
cp "$tmp/db/shake/adt/01_shake.xml" "$tmp/db2/good.xml"
python3 - "$tmp/db2/good.xml" "$tmp/db2/bad.xml" <<'PY'
import sys
s = open(sys.argv[1]).read().replace('<class>plate_white</class>', '<class>green_plate</class>')
s = s.replace('<arguments>target = main</arguments>', '<arguments>target = main, offset = (0, 0, 0.3 m)</arguments>', 1)
open(sys.argv[2], 'w').write(s)
PY
expect compile_run_fallback 0 "compiled: success on attempt 2 of 5" -- "$lamrun" compile --scene "$tmp/desk.act" --adt-db "$tmp/db2" --out "$tmp/fallback/" --run "Shake the bottle and put it on the plate"
expect compile_first_failed 0 "\"column_reached\": 1" -- cat "$tmp/fallback/attempt-1/report.json"
expect compile_second_from  0 "arm_move\(target = main\),  # from shake in .*good.xml \(column 1, primitive 3\)" -- cat "$tmp/fallback/attempt-2/compiled.act"
expect compile_stored   0 "ok: shake_compiled\(main = bottle1, primary = table, secondary = plate1\), 4 chunks, success" -- "$lamrun" adt check "$tmp"/db2/compiled/fallback-attempt-2/01_shake_compiled.xml
expect compile_one_attempt 1 "failed on attempt 1 of 1 \(--attempts\)" -- "$lamrun" compile --scene "$tmp/desk.act" --adt-db "$tmp/db2" --out "$tmp/once" --run --attempts 1 --no-store -q "Shake the bottle and put it on the plate"

# End to end: the stored execution is experience for a new instruction with another object.
expect compile_e2e      0 "compiled: success on attempt 1" -- "$lamrun" compile --scene "$tmp/desk.act" --adt-db "$tmp/db2/compiled" --out "$tmp/e2e" --run --no-store "Shake the yellow cup and put it on the plate"
expect compile_e2e_from 0 "from shake_compiled in .*01_shake_compiled.xml" -- cat "$tmp/e2e/compiled.act"

echo "$((total - failures)) passed, $failures failed"
[[ $failures -eq 0 ]]
