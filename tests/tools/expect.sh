# expect NAME EXIT_CODE PATTERN -- COMMAND...: runs the command, passes when it exits with
# EXIT_CODE and its output (stdout and stderr) matches the extended regex PATTERN. Sourced by the
# command-line tests; they print "$((total - failures)) passed" and fail when failures > 0.
failures=0
total=0
expect() {
  local name=$1 code=$2 pattern=$3
  total=$((total + 1))
  shift 4
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [[ $rc -ne $code ]]; then
    echo "FAIL $name: exit $rc, expected $code"; echo "$out" | head -30; failures=$((failures + 1)); return
  fi
  if ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL $name: output lacks /$pattern/"; echo "$out" | head -30; failures=$((failures + 1)); return
  fi
  echo "ok   $name"
}
