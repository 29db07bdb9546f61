# Shared by scripts/table-b9.sh and table-b10.sh (sourced, not run): the arguments, lamrun, a
# scratch folder, and one line per run of a one-action task.
#   usage in a table script: source "$(dirname "$0")/appendix-b.sh" NAME "$@"
set -euo pipefail
table=$1
build=${2:-build}
seed=${3:-1}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
lamrun="$build/tools/lamrun/lamrun"
[[ -x $lamrun ]] || { echo "$table: no $lamrun (run make first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# run_row NAME LABEL...: runs $tmp/NAME.act and prints the labels, the outcome, the retries, the
# simulated seconds and, for a failure, the first try's cause (later tries may end otherwise).
run_row() {
  local name=$1
  shift
  "$lamrun" --act-path "$root/actions" --quiet --out "$tmp/$name" "$tmp/$name.act" || true
  python3 - "$tmp/$name/report.json" "$@" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["actions"][0]
causes = [r["cause"] for r in a.get("recoveries", [])]
reason = (causes[0] if causes else a.get("reason") or "") if a["outcome"] != "success" else ""
labels = " ".join(f"{label:<14}" for label in sys.argv[2:])
print(f"{labels} {a['outcome']:<8} {a['retries']:>7} {a['t_end'] - a['t_start']:>8.1f}  {reason}")
PY
}
