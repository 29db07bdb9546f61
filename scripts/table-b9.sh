#!/usr/bin/env bash
# Thesis Table B.9 in the simulation: the library's cut with the yellow knife on each of the
# thesis's fruit on a cutting board (and a cup, which is not cuttable). Prints one line per object:
# outcome, retries, simulated seconds, and for a failure the first try's cause (later tries may
# end otherwise: a knife sawing on and on may work loose in the pinch).
#   scripts/table-b9.sh [BUILD_DIR] [SEED]
set -euo pipefail
build=${1:-build}
seed=${2:-1}
root=$(cd "$(dirname "$0")/.." && pwd)
lamrun="$build/tools/lamrun/lamrun"
[[ -x $lamrun ]] || { echo "table-b9: no $lamrun (run make first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%-12s %-8s %7s %8s  %s\n' object outcome retries "sim [s]" "first cause"
for object in cucumber zucchini banana carrot eggplant red_apple orange blue_cup; do
  cat > "$tmp/$object.act" <<ACT
import "std.act"
scene kitchen { robot lwr_sdh; noise = 1 mm; seed = $seed
  object knife1 : yellow_knife at (0.45, -0.25)
  object board1 : cutting_board at (0.55, 0.1)
  object main1 : $object at (0.55, 0.1) }
task cut in kitchen { cut(tool = knife1, main = main1) }
ACT
  "$lamrun" --act-path "$root/actions" --quiet --out "$tmp/$object" "$tmp/$object.act" || true
  python3 - "$tmp/$object/report.json" "$object" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["actions"][0]
causes = [r["cause"] for r in a.get("recoveries", [])]
reason = (causes[0] if causes else a.get("reason") or "") if a["outcome"] != "success" else ""
print(f"{sys.argv[2]:<12} {a['outcome']:<8} {a['retries']:>7} {a['t_end'] - a['t_start']:>8.1f}  {reason}")
PY
done
