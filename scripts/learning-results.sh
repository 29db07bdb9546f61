# Shell functions the learning result scripts share (scripts/learn-library.sh,
# scripts/demonstrations.sh); sourced, run from the project root.

# shifted FILE DRAW IMPORT: the benchmark shifted about the table (scripts/shift-scene.awk).
shifted() { awk -v seed="$2" -v import="$3" -f scripts/shift-scene.awk "$1"; }

# successes PREFIX: of the runs PREFIX101 … PREFIX103, how many succeeded with their SEC, as "k/3".
successes() {
  local ok=0 draw
  for draw in 101 102 103; do
    grep -q '"sec_match": true' "$1$draw/report.json" 2>/dev/null &&
      grep -q '"outcome": "success"' "$1$draw/report.json" && ok=$((ok + 1))
  done
  echo "$ok/3"
}
