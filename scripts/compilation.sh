#!/usr/bin/env bash
# The results of docs/compilation.md (thesis 3.4.2, Appendix C; Aein, Aksoy, Woergoetter, IJRR
# 2019, scaled):
#   1. a database of ADTs: every example of the library run once, and the trials of the
#      campaigns of thesis Table 2.6 and Appendix B;
#   2. thesis Appendix C's instructions and "Shake the bottle and put it on the tray" compiled
#      from it and executed (examples/compile/appendix_c.act), each with its replacement table;
#   3. 80 instructions over 40 object classes the database has never seen, 3 poses each
#      (scripts/compilation_experiment.py), compiled and executed (up to 3 attempts, thesis 3.5),
#      and the same with the library's default parameters (an empty database).
# Each stage keeps what an earlier call made: rerunning resumes. Summaries go to stdout.
#   scripts/compilation.sh            LAMRUN=… lamrun to use, OUT=… (default lam-out/compilation), JOBS=…
set -uo pipefail
cd "$(dirname "$0")/.."
lamrun=$(realpath "${LAMRUN:-build/tools/lamrun/lamrun}")
out=$(realpath -m "${OUT:-lam-out/compilation}")
jobs=${JOBS:-2}
db=$out/db
mkdir -p "$db/examples" "$out/appendix_c" "$out/unseen" "$out/empty_db"

echo "== 1. the database ($db)"
for f in examples/library/*.act examples/benchmarks/*.act examples/chained.act examples/salad.act examples/stir_cups.act; do
  n=$(basename "$f" .act)
  [[ -d $db/examples/$n/adt ]] || echo "$f $db/examples/$n"
done | xargs -r -P "$jobs" -n 2 sh -c '"$0" "$1" --out "$2" -q > /dev/null 2>&1 || true' "$lamrun"
for c in table_2_6 appendix_b; do
  [[ -f $db/campaigns/$c/results.csv ]] || "$lamrun" bench "examples/campaigns/$c.act" --out "$db/campaigns/$c" \
    --jobs "$jobs" -q > "$out/bench_$c.log" 2>&1
done
"$lamrun" adt list "$db" > "$out/database.txt"
tail -1 "$out/database.txt"
echo "successes: $(grep -c ' success ' "$out/database.txt")"

echo "== 2. thesis Appendix C"
appendix=(
  "push|Push the bottle away from the jar"
  "place|Take the jar and place it into the box"
  "drop|Drop the bottle into the wastebasket"
  "insert|Insert the spoon into the jar"
  "unscrew|Unscrew the lid from the mug"
  "invert|Invert a jar"
  "shake|Shake the bottle and put it on the tray"
)
for entry in "${appendix[@]}"; do
  scene=${entry%%|*} instruction=${entry#*|}
  if [[ ! -f $out/appendix_c/$scene.txt ]]; then
    "$lamrun" compile "$instruction" --scene "examples/compile/appendix_c.act:$scene" --adt-db "$db" \
      --out "$out/appendix_c/$scene" --run --attempts 3 --no-store > "$out/appendix_c/$scene.txt" 2>&1
    echo "exit $?" >> "$out/appendix_c/$scene.txt"
  fi
  result=$(grep -E "^compiled: success on attempt|failed on attempt" "$out/appendix_c/$scene.txt" | tail -1)
  printf '%-45s %s\n' "$instruction" "${result:-$(tail -1 "$out/appendix_c/$scene.txt")}"
done

echo "== 3. 40 unseen classes, 80 instructions, 3 poses"
python3 scripts/compilation_experiment.py "$out/unseen/scenes" > /dev/null
# One line per (scene, mode): key, mode, exit, attempts, the last attempt's failure reason.
worker() {
  local lamrun=$1 out=$2 db=$3 key=$4 file=$5 scene=$6 mode=$7 instruction=$8
  local dir=$out/unseen/$mode/$key
  [[ -f $dir.result ]] && return
  local database=$db attempts=3
  [[ $mode == default ]] && database=$out/empty_db attempts=1
  "$lamrun" compile "$instruction" --scene "$out/unseen/scenes/$file:$scene" --adt-db "$database" --out "$dir" \
    --run --attempts "$attempts" --no-store -q > "$dir.log" 2>&1
  local code=$? tried reason
  tried=$(find "$dir" -maxdepth 1 -name 'attempt-*' -type d 2>/dev/null | wc -l)
  reason=$(python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print(r.get("reason") or "")' \
    "$dir/attempt-$tried/report.json" 2>/dev/null | tr '\t\n' '  ')
  [[ -z $reason && $code -ne 0 ]] && reason=$(tail -1 "$dir.log" | tr '\t' ' ')
  printf '%s\t%s\t%s\t%s\t%s\n' "$key" "$mode" "$code" "$tried" "$reason" > "$dir.result"
}
export -f worker
mkdir -p "$out/unseen/compiled" "$out/unseen/default"
while IFS=$'\t' read -r key file scene instruction; do
  for mode in compiled default; do printf '%s\0' "$lamrun" "$out" "$db" "$key" "$file" "$scene" "$mode" "$instruction"; done
done < "$out/unseen/scenes/instructions.tsv" | xargs -0 -r -P "$jobs" -n 8 bash -c 'worker "$@"' _
cat "$out"/unseen/compiled/*.result "$out"/unseen/default/*.result > "$out/unseen/results.tsv"
python3 - "$out/unseen/results.tsv" "$out/unseen/scenes/instructions.tsv" <<'PY'
import collections, sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
sentence = {l.split("\t")[0]: l.rstrip("\n").split("\t")[3] for l in open(sys.argv[2])}
by = collections.defaultdict(list)
for key, mode, code, tried, reason in rows:
    by[mode].append((key, int(code), int(tried or 0), reason))
for mode in ("compiled", "default"):
    r = by[mode]
    ok = sum(1 for _, c, _, _ in r if c == 0)
    first = sum(1 for _, c, t, _ in r if c == 0 and t == 1)
    print(f"{mode:9} {ok}/{len(r)} succeeded ({100 * ok / max(1, len(r)):.0f} %)"
          + (f", {first} on the first attempt ({100 * first / max(1, len(r)):.0f} %)" if mode == "compiled" else ""))
    per = collections.defaultdict(lambda: [0, 0])
    for key, c, _, _ in r:
        verb = " ".join(sentence[key].split()[:1])
        per[verb][1] += 1
        per[verb][0] += c == 0
    print("          " + ", ".join(f"{v}: {a}/{b}" for v, (a, b) in sorted(per.items())))
    causes = collections.Counter()
    for key, c, _, reason in r:
        if c != 0:
            causes[reason.split(": ", 2)[-1][:110]] += 1
    for cause, n in causes.most_common():
        print(f"          {n:3} × {cause}")
PY
