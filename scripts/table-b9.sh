#!/usr/bin/env bash
# Thesis Table B.9 in the simulation: the library's cut with the yellow knife on each of the
# thesis's fruit on a cutting board (and a cup, which is not cuttable). Prints one line per object:
# outcome, retries, simulated seconds, and for a failure the first try's cause (later tries may
# end otherwise: a knife sawing on and on may work loose in the pinch).
#   scripts/table-b9.sh [BUILD_DIR] [SEED]
source "$(dirname "$0")/appendix-b.sh" table-b9 "$@"
printf '%-14s %-8s %7s %8s  %s\n' object outcome retries "sim [s]" "first cause"
for object in cucumber zucchini banana carrot eggplant red_apple orange blue_cup; do
  cat > "$tmp/$object.act" <<ACT
import "std.act"
scene kitchen { robot lwr_sdh; noise = 1 mm; seed = $seed
  object knife1 : yellow_knife at (0.45, -0.25)
  object board1 : cutting_board at (0.55, 0.1)
  object main1 : $object at (0.55, 0.1) }
task cut in kitchen { cut(tool = knife1, main = main1) }
ACT
  run_row "$object" "$object"
done
