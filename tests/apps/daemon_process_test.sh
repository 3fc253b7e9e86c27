#!/usr/bin/env bash
# tactusd as a process under the faults of its own life, each with the recovery asserted:
# a malformed config at start (exit 2, naming file and key), SIGINT while disabled, SIGTERM
# while moving (a controlled stop), a client killed with SIGKILL mid-motion (hold; the holder's
# lease passes to a new client after supervisor.holding_lease_s), SIGHUP while holding,
# SIGTERM while stopping and in fault, SIGINT while aborted, a stalled control loop (hold), and
# refused real-time privileges (as user nobody: it runs and says what it was refused). In a
# network namespace the test creates; exits 77 (skipped) without root, 1 instead under
# TACTUS_REQUIRE_NETNS=1.
set -u
TACTUSD=$1
TACTUS=$2
CONFIG_DIR=$3
. "$(dirname "$0")/netns.sh"
URL='udpm://239.255.76.67:7667?ttl=0'
LOG=$(mktemp)
BAD="$CONFIG_DIR/.test_process_bad_$$.yaml"
SHORT="$CONFIG_DIR/.test_process_short_lease_$$.yaml"
PID=""
CLI_PID=""
fail() { echo "FAIL: $*"; echo "--- tactusd log:"; cat "$LOG"; exit 1; }
cleanup() {
  [ -n "$PID" ] && kill "$PID" 2>/dev/null
  [ -n "$CLI_PID" ] && kill -9 "$CLI_PID" 2>/dev/null
  netns_down; rm -f "$LOG" "$BAD" "$SHORT"
}
trap cleanup EXIT
netns_up "tactus-proc-$$"
cli() { in_ns "$TACTUS" --json "$@" --lcm-url "$URL"; }
state() { cli status | sed -n 's/.*"state":"\([^"]*\)".*/\1/p'; }
start() {  # start [WRAPPER...]: tactusd in the namespace on $CONF
  ip netns exec "$NS" "$@" "$TACTUSD" --config "$CONF" --lcm-url "$URL" > "$LOG" 2>&1 &
  PID=$!
  for _ in $(seq 50); do
    [ -n "$(state 2>/dev/null)" ] && return 0
    kill -0 "$PID" 2>/dev/null || fail "tactusd exited at start"
    sleep 0.1
  done
  fail "tactusd did not publish status"
}
stop() {  # stop SIGNAL STATE: the signal, exit 0, and the log's last word
  kill -"$1" "$PID"; wait "$PID"; local rc=$?; PID=""
  [ $rc -eq 0 ] || fail "tactusd exited $rc on SIG$1 in state $2"
  grep -q "stopped in state .* on $1" "$LOG" || fail "no controlled stop on SIG$1 in the log"
  echo "SIG$1 while $2: exit 0, $(grep -o 'stopped in state .*' "$LOG")"
}

# Enable, then an acquire whose client (CLI_PID) heart-beats: moving 0.6 s later.
acquire_with_a_live_client() {
  cli send enable > /dev/null || fail "enable"
  ip netns exec "$NS" "$TACTUS" --json send acquire --wait-s 60 --lcm-url "$URL" > /dev/null 2>&1 &  # $! must be the CLI
  CLI_PID=$!
  sleep 0.6
  [ "$(state)" = moving ] || fail "acquire is not moving"
}

# A malformed config at start: exit 2, the file and the key named, for both entry points.
sed 's/^seed: 1 /seed: 1\nbakend: galil /' "$CONFIG_DIR/tactusd.yaml" > "$BAD"
for args in "--config $BAD --check-config" "--config $BAD --lcm-url $URL"; do
  out=$(in_ns "$TACTUSD" $args 2>&1); rc=$?
  [ $rc -eq 2 ] || fail "tactusd $args: exit $rc, expected 2 ($out)"
  echo "$out" | grep -q "$BAD:[0-9]*: bakend: unknown field" || fail "no file, line and key: $out"
done
echo "malformed config: exit 2, '$(echo "$out" | tail -1)'"

# SIGINT while disabled.
CONF="$CONFIG_DIR/tactusd.yaml"
start
[ "$(state)" = disabled ] || fail "a fresh daemon is not disabled"
stop INT disabled

# SIGTERM while moving (its client heart-beating): a controlled stop (ramped), exit 0.
start
acquire_with_a_live_client
stop TERM moving
kill "$CLI_PID" 2>/dev/null; wait "$CLI_PID" 2>/dev/null; CLI_PID=""

# A client killed with SIGKILL mid-motion: the hand holds; the holder's lease passes to a new
# client after holding_lease_s (1 s here), which resumes and finishes the motion.
sed 's/^  holding_lease_s: 10 /  holding_lease_s: 1 /' "$CONFIG_DIR/tactusd.yaml" > "$SHORT"
grep -q "holding_lease_s: 1 " "$SHORT" || fail "could not shorten holding_lease_s"
CONF="$SHORT"
start
acquire_with_a_live_client
kill -9 "$CLI_PID"; wait "$CLI_PID" 2>/dev/null; CLI_PID=""
for _ in $(seq 30); do [ "$(state)" = holding ] && break; sleep 0.1; done
[ "$(state)" = holding ] || fail "no hold after the client was killed: $(state)"
out=$(cli send resume); [ $? -eq 1 ] || fail "resume from another client within the holding lease: $out"
echo "$out" | grep -q '"code":9' || fail "not refused as lease held: $out"
sleep 1.2
out=$(cli send resume --wait-s 60) || fail "resume after the holding lease: $out"
echo "$out" | grep -q '"final_state":"idle"' || fail "the resumed acquire did not finish: $out"
echo "client killed mid-motion: holding, resume refused (code 9) for 1 s, then a new client resumed to idle"

# SIGHUP while holding: a motion whose client never heart-beats (--no-wait) holds by itself.
kill -TERM "$PID"; wait "$PID"; PID=""
start
cli send enable > /dev/null || fail "enable (for the hold)"
cli send acquire --no-wait > /dev/null || fail "acquire --no-wait"
for _ in $(seq 30); do [ "$(state)" = holding ] && break; sleep 0.1; done
[ "$(state)" = holding ] || fail "no hold without heartbeats: $(state)"
stop HUP holding

# SIGTERM while stopping (an e-stop's ramp), SIGINT while aborted, SIGTERM in fault.
start
acquire_with_a_live_client
cli send e-stop > /dev/null || fail "e-stop while moving"
s=$(state)
[ "$s" = stopping ] || [ "$s" = fault ] || fail "after an e-stop while moving: $s"
stop TERM "$s (an e-stop's ramp)"
kill "$CLI_PID" 2>/dev/null; wait "$CLI_PID" 2>/dev/null; CLI_PID=""
start
cli send enable > /dev/null || fail "enable (for abort)"
cli send abort > /dev/null || fail "abort"
[ "$(state)" = aborted ] || fail "abort did not leave the daemon aborted: $(state)"
stop INT aborted
start
cli send enable > /dev/null || fail "enable (for the fault)"
cli send e-stop > /dev/null || fail "e-stop in idle"
[ "$(state)" = fault ] || fail "e-stop in idle did not latch a fault: $(state)"
stop TERM fault

# A stalled control loop (tactusd stopped 0.2 s with SIGSTOP while an acquire moves, as a CPU
# taken by others would): every deadline missed counts, so the 200 missed in a row are past
# control.overrun_hold_after (50): the hand holds, the event says why, and the daemon serves.
start
acquire_with_a_live_client
kill -STOP "$PID"; sleep 0.2; kill -CONT "$PID"
for _ in $(seq 30); do [ "$(state)" = holding ] && break; sleep 0.1; done
[ "$(state)" = holding ] || fail "no hold after a stalled loop: $(state)"
grep -q "hold: control ticks overran their deadlines" "$LOG" || fail "the hold does not say why"
overruns=$(cli status | sed -n 's/.*"overruns":\([0-9]*\).*/\1/p')
kill "$CLI_PID" 2>/dev/null; wait "$CLI_PID" 2>/dev/null; CLI_PID=""
out=$(cli send e-stop) || fail "e-stop after the stall: $out"
[ "$(state)" = fault ] || fail "e-stop after the stall did not latch: $(state)"
echo "control loop stalled 0.2 s while moving: held ('hold: control ticks overran their deadlines', $overruns overruns), e-stop served"
stop TERM "fault (after a stall)"

# Refused real-time privileges: as nobody, no capabilities. It runs, serves, and says so.
CONF="$CONFIG_DIR/tactusd.yaml"
start setpriv --reuid=65534 --regid=65534 --clear-groups --inh-caps=-all --bounding-set=-all
out=$(cli send enable) || fail "enable without real-time privileges: $out"
grep -q "SCHED_FIFO refused" "$LOG" || fail "the refusal is not in the log at start"
grep -m1 "real-time:" "$LOG" | sed 's/^/  /'
stop TERM "idle (unprivileged)"
echo "1 passed, 0 failed"
