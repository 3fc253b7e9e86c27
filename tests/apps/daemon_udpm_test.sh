#!/usr/bin/env bash
# End to end over real UDP multicast: tactusd (real-time mode) and the tactus
# CLI as separate processes in a network namespace this test creates, so no
# packet can leave it. Needs root for `ip netns`; exits 77 (skipped) without.
set -u
TACTUSD=$1
TACTUS=$2
PYTHONPATH_TACTUS=${3:-}
CLIENT_PY="$(dirname "$0")/../../scripts/tactus_client.py"
. "$(dirname "$0")/netns.sh"
URL='udpm://239.255.76.67:7667?ttl=0'
LOG=$(mktemp)
fail() { echo "FAIL: $*"; echo "--- tactusd log:"; cat "$LOG"; exit 1; }

PID=""
cleanup() {
  [ -n "$PID" ] && kill "$PID" 2>/dev/null
  [ -n "${LOGGER_PID:-}" ] && kill "$LOGGER_PID" 2>/dev/null
  netns_down
  rm -f "$LOG" "${LCMLOG:-}"
}
trap cleanup EXIT
netns_up "tactus-e2e-$$"

# Record the whole session with lcm-logger (replayed at the end).
LCMLOG=$(mktemp -u /tmp/tactus-e2e-XXXXXX.lcm)
LOGGER=$(command -v /usr/bin/lcm-logger || command -v lcm-logger || true)
LOGGER_PID=""
if [ -n "$LOGGER" ]; then
  ip netns exec "$NS" "$LOGGER" --lcm-url="$URL" -f "$LCMLOG" > /dev/null 2>&1 &
  LOGGER_PID=$!
fi
ip netns exec "$NS" "$TACTUSD" --lcm-url "$URL" > "$LOG" 2>&1 &  # not via a function: $! must be tactusd
PID=$!
sleep 1
kill -0 "$PID" 2>/dev/null || fail "tactusd did not start"

out=$(in_ns "$TACTUS" --json send enable --lcm-url "$URL") || fail "enable: $out"
echo "$out" | grep -q '"accepted":true' || fail "enable not accepted: $out"
out=$(in_ns "$TACTUS" --json send acquire --lcm-url "$URL" --wait-s 20) || fail "acquire: $out"
echo "$out" | grep -q '"final_state":"idle"' || fail "acquire did not complete: $out"
out=$(in_ns "$TACTUS" --json status --lcm-url "$URL") || fail "status: $out"
echo "$out" | grep -q '"state":"idle"' || fail "status not idle: $out"
# The Python bindings (generated at build time) talk to the same daemon.
if [ -n "${PYTHONPATH_TACTUS:-}" ] && python3 -c "import lcm" 2>/dev/null; then
  out=$(PYTHONPATH="$PYTHONPATH_TACTUS" in_ns python3 "$CLIENT_PY" status --url "$URL") || fail "python status: $out"
  echo "$out" | grep -q '"state": "idle"' || fail "python status not idle: $out"
  out=$(PYTHONPATH="$PYTHONPATH_TACTUS" in_ns python3 "$CLIENT_PY" send hold --url "$URL")
  echo "$out" | grep -q 'not allowed in the current state' || fail "python hold in idle: $out"
else
  echo "note: Python lcm module not installed; Python client part skipped"
fi
# A command illegal in this state is refused with a reason and exit code 1.
out=$(in_ns "$TACTUS" --json send resume --lcm-url "$URL")
[ $? -eq 1 ] || fail "resume in idle should be refused: $out"
echo "$out" | grep -q 'not allowed in the current state' || fail "no reason: $out"
# SIGTERM: controlled stop and exit 0.
kill -TERM "$PID"
wait "$PID"
rc=$?
PID=""
[ $rc -eq 0 ] || fail "tactusd exited $rc on SIGTERM"
grep -q "real-time:" "$LOG" || fail "no real-time report in the log"
# SIGHUP: the same controlled stop (no reload), after a latched e-stop whose
# reason status carries in fault_text.
ip netns exec "$NS" "$TACTUSD" --lcm-url "$URL" > "$LOG" 2>&1 &
PID=$!
sleep 1
out=$(in_ns "$TACTUS" --json send enable --lcm-url "$URL") || fail "enable (2nd daemon): $out"
in_ns "$TACTUS" --json send e-stop --lcm-url "$URL" > /dev/null || fail "e-stop"
out=$(in_ns "$TACTUS" --json status --lcm-url "$URL") || fail "status after e-stop: $out"
echo "$out" | grep -q '"fault_text":"e-stop' || fail "no fault_text after e-stop: $out"
kill -HUP "$PID"
wait "$PID"
rc=$?
PID=""
[ $rc -eq 0 ] || fail "tactusd exited $rc on SIGHUP"
grep -q "stopped in state fault on HUP" "$LOG" || fail "no controlled stop on SIGHUP in the log"
# Replay the recorded session: a client sees the daemon's status again.
if [ -n "$LOGGER_PID" ]; then
  kill -INT "$LOGGER_PID"; wait "$LOGGER_PID" 2>/dev/null; LOGGER_PID=""
  [ -s "$LCMLOG" ] || fail "lcm-logger recorded nothing"
  PLAYER=$(command -v /usr/bin/lcm-logplayer || command -v lcm-logplayer)
  ip netns exec "$NS" "$PLAYER" --lcm-url="$URL" "$LCMLOG" > /dev/null 2>&1 &
  out=$(in_ns "$TACTUS" --json status --lcm-url "$URL") || fail "no status from the replayed log: $out"
  echo "$out" | grep -q '"state"' || fail "replayed status unreadable: $out"
else
  echo "note: lcm-logger not installed; replay part skipped"
fi
echo "1 passed, 0 failed"
