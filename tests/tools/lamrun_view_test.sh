#!/usr/bin/env bash
# lamrun view (docs/output.md, "Watching a run"): the server a user opens a run's replay with,
# tried with curl — the page, the data, a 404, a path outside the run directory refused, Ctrl-C —
# and view --live: the events of a running task, then the run's files.
set -u
lamrun=$1
failures=0
total=0
tmp=$(mktemp -d)
server=""
cleanup() { [[ -n $server ]] && kill "$server" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT

check() {  # check NAME CONDITION-COMMAND... : passes when the command succeeds
  local name=$1
  shift
  total=$((total + 1))
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; failures=$((failures + 1)); fi
}
status() { curl -s -o /dev/null -w '%{http_code}' --path-as-is "$@"; }
# Starts `lamrun view ARGS…` in the background and waits for the address it prints.
start() {
  "$lamrun" view "$@" > "$tmp/server.log" 2>&1 &
  server=$!
  for _ in $(seq 100); do
    url=$(grep -oE 'http://127\.0\.0\.1:[0-9]+/' "$tmp/server.log" | head -1)
    [[ -n $url ]] && return 0
    sleep 0.1
  done
  echo "the server printed no address:"; cat "$tmp/server.log"; return 1
}
stop() {  # Ctrl-C, then the server must be gone within 5 s, having said so
  kill -INT "$server"
  for _ in $(seq 50); do kill -0 "$server" 2>/dev/null || break; sleep 0.1; done
  ! kill -0 "$server" 2>/dev/null && grep -q "lamrun view: stopped" "$tmp/server.log"
  local gone=$?
  server=""
  return $gone
}

"$lamrun" --quiet --backend kinematic --out "$tmp/run" examples/benchmarks/put_on_top.act
start "$tmp/run" || exit 1
check view_page          [ "$(status "$url")" = 200 ]
check view_page_is_html  bash -c "curl -s '$url' | grep -q '<title>lam replay: put_on_top</title>'"
check view_replay        [ "$(status "${url}replay.html")" = 200 ]
check view_report        bash -c "curl -s '${url}report.json' | grep -q '\"task\": \"put_on_top\"'"
check view_trace_type    bash -c "curl -s -o /dev/null -w '%{content_type}' '${url}trace.csv' | grep -q text/csv"
check view_404           [ "$(status "${url}no-such-file.json")" = 404 ]
check view_outside       [ "$(status "${url}../../../../etc/passwd")" = 403 ]
check view_outside_coded [ "$(status "${url}%2e%2e/%2e%2e/%2e%2e/etc/passwd")" = 403 ]
check view_ctrl_c        stop

# A port given, and one taken.
port=$((20000 + RANDOM % 20000))
start "$tmp/run" --port "$port" || exit 1
check view_port          [ "$url" = "http://127.0.0.1:$port/" ]
total=$((total + 1))
if out=$("$lamrun" view "$tmp/run" --port "$port" 2>&1); then echo "FAIL view_port_taken: exit 0"; failures=$((failures + 1));
elif grep -q "cannot listen on 127.0.0.1:$port" <<<"$out"; then echo "ok   view_port_taken"
else echo "FAIL view_port_taken: $out"; failures=$((failures + 1)); fi
stop > /dev/null
total=$((total + 1))
if out=$("$lamrun" view "$tmp/nowhere" 2>&1); then echo "FAIL view_missing_dir: exit 0"; failures=$((failures + 1));
elif grep -q "is not a directory" <<<"$out"; then echo "ok   view_missing_dir"
else echo "FAIL view_missing_dir: $out"; failures=$((failures + 1)); fi

# Live: the page, then every event of the run until its end, then the files it wrote.
start --live --speed 0 --quiet --backend kinematic --out "$tmp/live" examples/benchmarks/put_on_top.act || exit 1
check live_page          bash -c "curl -s '$url' | grep -q '\"live\":true'"
timeout 60 curl -sN "${url}events" > "$tmp/events.txt"
samples=$(grep -c '^event: sample' "$tmp/events.txt")
rows=$(($(wc -l < "$tmp/live/trace.csv") - 1))
check live_every_sample  [ "$samples" = "$rows" ]
check live_bodies        grep -q '^event: body' "$tmp/events.txt"
check live_action        grep -q '^data: {"action":"put_on_top"' "$tmp/events.txt"
check live_end_last      bash -c "grep '^event:' '$tmp/events.txt' | tail -1 | grep -q 'event: end'"
check live_end_outcome   bash -c "grep -A1 '^event: end' '$tmp/events.txt' | grep -q '\"outcome\":\"success\"'"
check live_report_after  [ "$(status "${url}report.json")" = 200 ]
check live_outside       [ "$(status "${url}../../../../etc/passwd")" = 403 ]
check live_ctrl_c        stop

echo "$((total - failures)) passed, $failures failed"
[[ $failures -eq 0 ]]
