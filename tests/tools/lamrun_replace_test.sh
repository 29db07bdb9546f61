#!/usr/bin/env bash
# lamrun FILE.act [TASK] --in SCENE (docs/replacement.md) as a user runs it: thesis Figures 4.8–4.9
# (the banana takes the missing cucumber's place in the salad, the jar does not) and 4.10–4.11
# (the knife stirs for the missing spoon, the bottle does not), both run in the simulation; a
# scene where nothing can take the cucumber's place, and bad input, exit 2.
set -u
lamrun=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

source "$(dirname "$0")/expect.sh"

salad=examples/replacement/salad_without_cucumber.act
stir=examples/replacement/unload_and_stir.act
expect salad_banana     0 "cucumber1 \(cucumber\) is not in scene kitchen_without_cucumber: banana1 \(banana\) takes its place" -- "$lamrun" $salad salad --in kitchen_without_cucumber --out "$tmp/salad"
# The choice, on the kinematic backend (it does not depend on the world).
choice=$("$lamrun" $salad salad --in kitchen_without_cucumber --backend kinematic --out "$tmp/salad_k" 2>&1)
expect salad_evidence   0 "cut as main: afforded cut as main in [0-9]+ of [0-9]+ campaign trials" -- printf '%s\n' "$choice"
expect salad_similarity 0 "put_on_top as main: class similarity 0\.[0-9]+ to cucumber \(both long_fruit" -- printf '%s\n' "$choice"
expect salad_not_jar    0 "not jar1 \(jar\): not acceptable" -- printf '%s\n' "$choice"
expect salad_rewritten  0 "^  cut\(tool = knife1, main = banana1\)$" -- cat "$tmp/salad/replaced.act"
expect salad_succeeded  0 '"outcome": "success"' -- cat "$tmp/salad/report.json"
expect salad_cut_banana 0 '"main": "banana1"' -- cat "$tmp/salad/report.json"
expect stir_with_spoon  0 "unload_and_stir: success" -- "$lamrun" $stir --out "$tmp/spoon"
expect stir_knife       0 "spoon1 \(orange_spoon\) is not in scene without_spoon: knife1 \(yellow_knife\) takes its place.*not bottle1 \(glass_bottle\): not acceptable.*unload_and_stir_in_without_spoon: success" -- bash -c "'$lamrun' $stir --in without_spoon --out '$tmp/knife' | tr '\n' ' '; exit \${PIPESTATUS[0]}"
expect stir_knife_adt   0 "" -- test -s "$tmp/knife/adt/02_stir.xml"
# The repository learns: the run leaves how the knife fared, and passed back it is evidence.
expect stir_knife_learned 0 '"class": "yellow_knife"' -- cat "$tmp/knife/affordances.json"
expect stir_knife_evidence 0 "stir as tool: afforded stir as tool in 1 of 1 campaign trials" -- "$lamrun" $stir --in without_spoon --backend kinematic --affordances "$tmp/knife/affordances.json" --out "$tmp/knife_k"
# The knife stirs anywhere in the workspace: the board, the bowl and the knife drawn at random
# (seeded; apart, in reach).
for seed in 21 22; do
  python3 - "$seed" "$PWD/$stir" > "$tmp/drawn$seed.act" <<'PY'
import math, random, sys
r = random.Random(int(sys.argv[1]))
far = lambda p, q, d: math.hypot(p[0] - q[0], p[1] - q[1]) > d
while True:
    board = (r.uniform(0.60, 0.66), r.uniform(-0.12, 0.12))
    bowl = (r.uniform(0.40, 0.60), r.uniform(0.25, 0.40) * r.choice([-1, 1]))
    knife = (r.uniform(0.35, 0.50), r.uniform(-0.30, 0.30))
    if far(board, bowl, 0.32) and far(board, knife, 0.25) and far(bowl, knife, 0.25) and \
            max(math.hypot(*p) for p in (board, bowl, knife)) < 0.70:
        break
print(f"""import "{sys.argv[2]}"
scene drawn {{ robot lwr_sdh; noise = 1 mm; seed = {sys.argv[1]}
  object board1 : cutting_board at ({board[0]:.3f}, {board[1]:.3f})
  object cucumber1 : cucumber at ({board[0]:.3f}, {board[1]:.3f})
  object bowl1 : salad_bowl at ({bowl[0]:.3f}, {bowl[1]:.3f})
  object knife1 : yellow_knife at ({knife[0]:.3f}, {knife[1]:.3f}) }}""")
PY
  expect knife_drawn_$seed 0 "unload_and_stir_in_drawn: success" -- "$lamrun" "$tmp/drawn$seed.act" unload_and_stir --in drawn --out "$tmp/drawn$seed"
done
expect no_replacement   2 "no object there can take the place of cucumber1 \(cucumber, in put_on_top as main, cut as main, unload as load\)" -- "$lamrun" $salad salad --in kitchen_with_a_jar --out "$tmp/none"
expect no_replacement_why 2 "jar1 \(jar\):.*cut as main: NOT acceptable: class similarity" -- bash -c "'$lamrun' $salad salad --in kitchen_with_a_jar 2>&1 | tr '\n' ' '; exit \${PIPESTATUS[0]}"
expect unknown_scene    2 "declares no scene 'kitchen_without_cucumbr' \(did you mean 'kitchen_without_cucumber'\?\)" -- "$lamrun" $salad salad --in kitchen_without_cucumbr
printf '[{"class": "banana", "action": "cut", "role": "main", "successes": 4}]\n' > "$tmp/bad.json"
expect bad_evidence     2 "bad.json: entry 1: .*trials" -- "$lamrun" $salad salad --in kitchen_without_cucumber --affordances "$tmp/bad.json"
# Evidence given decides over the class: a banana that failed every cut is no cucumber.
printf '[{"class": "banana", "action": "cut", "role": "main", "successes": 0, "trials": 5, "failures": []}]\n' > "$tmp/failed.json"
expect evidence_decides 2 "cut as main: NOT acceptable: afforded cut as main in 0 of 5 campaign trials" -- "$lamrun" $salad salad --in kitchen_without_cucumber --affordances "$tmp/failed.json" --backend kinematic
expect affordances_need_in 2 "requires --in|--in is required|needs --in" -- "$lamrun" $salad salad --affordances "$tmp/failed.json"

echo "$((total - failures)) passed, $failures failed"
[[ $failures -eq 0 ]]
