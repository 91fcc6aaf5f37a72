# Sourced by the campaign scripts after cli_expect.sh:
#   killAfterRuns N DIR CMD...   runs CMD (a campaign writing to DIR, its log DIR.log) in the
#                                background, kills it with SIGKILL once N runs are done (or
#                                after 60 s), and fails unless no twin of it runs on and its
#                                store holds a pending run.
killAfterRuns() {
  local n="$1" dir="$2"
  shift 2
  "$@" > "$dir.log" 2>&1 &
  local pid=$!
  for _ in $(seq 600); do
    [ "$(grep -c ' done:' "$dir.log" 2>/dev/null)" -ge "$n" ] && break
    sleep 0.1
  done
  kill -9 "$pid"
  wait "$pid" 2>/dev/null
  sleep 1
  pgrep -f "$dir/runs" > /dev/null && fail "twins of the killed campaign still run"
  grep -q '"pending"' "$dir/campaign.json" || fail "the kill left no pending run"
}
