#!/usr/bin/env bash
# Thesis Table B.10 in the simulation: the library's stir with each of the thesis's spoons in each
# of its containers (two cups, a bucket, a bowl) and on a plate. Prints one line per pairing:
# outcome, retries, simulated seconds, and for a failure the first try's cause (later tries may
# end otherwise: a spoon pressed on a rim again and again tends to slip out of the pinch).
#   scripts/table-b10.sh [BUILD_DIR] [SEED]
set -euo pipefail
build=${1:-build}
seed=${2:-1}
root=$(cd "$(dirname "$0")/.." && pwd)
lamrun="$build/tools/lamrun/lamrun"
[[ -x $lamrun ]] || { echo "table-b10: no $lamrun (run make first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%-13s %-14s %-8s %7s %8s  %s\n' spoon container outcome retries "sim [s]" "first cause"
for spoon in black_spoon orange_spoon; do
  for container in blue_cup yellow_cup orange_bucket white_bowl green_plate; do
    name="${spoon}_$container"
    cat > "$tmp/$name.act" <<ACT
import "std.act"
scene kitchen { robot lwr_sdh; noise = 1 mm; seed = $seed
  object spoon1 : $spoon at (0.40, -0.25) yaw 180 deg
  object main1 : $container at (0.55, 0.1) }
task stir in kitchen { stir(tool = spoon1, main = main1) }
ACT
    "$lamrun" --act-path "$root/actions" --quiet --out "$tmp/$name" "$tmp/$name.act" || true
    python3 - "$tmp/$name/report.json" "$spoon" "$container" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["actions"][0]
causes = [r["cause"] for r in a.get("recoveries", [])]
reason = (causes[0] if causes else a.get("reason") or "") if a["outcome"] != "success" else ""
print(f"{sys.argv[2]:<13} {sys.argv[3]:<14} {a['outcome']:<8} {a['retries']:>7} {a['t_end'] - a['t_start']:>8.1f}  {reason}")
PY
  done
done
