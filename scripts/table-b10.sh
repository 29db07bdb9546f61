#!/usr/bin/env bash
# Thesis Table B.10 in the simulation: the library's stir with each of the thesis's spoons in each
# of its containers (two cups, a bucket, a bowl) and on a plate. Prints one line per pairing:
# outcome, retries, simulated seconds, and for a failure the first try's cause (later tries may
# end otherwise: a spoon pressed on a rim again and again tends to slip out of the pinch).
#   scripts/table-b10.sh [BUILD_DIR] [SEED]
source "$(dirname "$0")/appendix-b.sh" table-b10 "$@"
printf '%-14s %-14s %-8s %7s %8s  %s\n' spoon container outcome retries "sim [s]" "first cause"
for spoon in black_spoon orange_spoon; do
  for container in blue_cup yellow_cup orange_bucket white_bowl green_plate; do
    cat > "$tmp/${spoon}_$container.act" <<ACT
import "std.act"
scene kitchen { robot lwr_sdh; noise = 1 mm; seed = $seed
  object spoon1 : $spoon at (0.40, -0.25) yaw 180 deg
  object main1 : $container at (0.55, 0.1) }
task stir in kitchen { stir(tool = spoon1, main = main1) }
ACT
    run_row "${spoon}_$container" "$spoon" "$container"
  done
done
