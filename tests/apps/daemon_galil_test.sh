#!/usr/bin/env bash
# The Galil path as real processes: tactusd --backend galil against tactus-galil-sim over TCP,
# and the CLI over UDP multicast, all in a network namespace the test creates. Enable, acquire,
# board stalls of 0.1 / 0.3 / 2 s (SIGSTOP on the simulator), the simulator killed and
# restarted, e-stop, and corrupted replies of each kind (through tests/apps/dmc_proxy.py); after
# each fault the recovery is `reset` from a new client, and the boards' own position record
# (TP) shows that no axis moved meanwhile. Exits 77 (skipped)
# without root, 1 instead under TACTUS_REQUIRE_NETNS=1.
set -u
TACTUSD=$1
TACTUS=$2
SIM=$3
CONFIG_DIR=$4
PROXIED="$CONFIG_DIR/.test_galil_relay_$$.yaml"
CONTROL=$(mktemp -u /tmp/tactus-relay-XXXXXX)
PROXY_PID=""
. "$(dirname "$0")/netns.sh"
URL='udpm://239.255.76.67:7667?ttl=0'
LOG=$(mktemp)
SIMLOG=$(mktemp)
PID=""
SIM_PID=""
fail() {
  echo "FAIL: $*"; echo "--- tactusd log:"; cat "$LOG"; echo "--- tactus-galil-sim log:"; cat "$SIMLOG"
  exit 1
}
cleanup() {
  [ -n "$SIM_PID" ] && kill -CONT "$SIM_PID" 2>/dev/null && kill "$SIM_PID" 2>/dev/null
  [ -n "$PID" ] && kill "$PID" 2>/dev/null
  [ -n "$PROXY_PID" ] && kill "$PROXY_PID" 2>/dev/null
  netns_down; rm -f "$LOG" "$SIMLOG" "$PROXIED" "$CONTROL"
}
trap cleanup EXIT
netns_up "tactus-galil-$$"

start_sim() {
  ip netns exec "$NS" "$SIM" --port 5023 >> "$SIMLOG" 2>&1 &
  SIM_PID=$!
  for _ in $(seq 50); do
    in_ns bash -c 'exec 3<>/dev/tcp/127.0.0.1/5025' 2>/dev/null && return 0
    sleep 0.1
  done
  fail "tactus-galil-sim did not listen on 5023..5025"
}
# Board 1's position record (TP, encoder counts of its axes), from the simulator itself.
tp() {
  in_ns bash -c 'exec 3<>/dev/tcp/127.0.0.1/5023; printf "TP\r" >&3; IFS= read -r -d ":" -t 2 r <&3; echo "$r" | tr -d "\r\n "'
}
# Every axis of board 1 within $3 counts of the record $1 (after $2).
same_tp() {
  local a b i
  IFS=, read -r -a a <<< "$1"; IFS=, read -r -a b <<< "$2"
  [ ${#a[@]} -gt 0 ] && [ ${#a[@]} -eq ${#b[@]} ] || fail "TP records differ in shape: '$1' vs '$2'"
  for i in "${!a[@]}"; do
    local d=$(( ${a[$i]%.*} - ${b[$i]%.*} ))
    [ ${d#-} -le "$3" ] || fail "axis $i of board 1 moved ${d} counts while faulted: '$1' -> '$2'"
  done
}
cli() { in_ns "$TACTUS" --json "$@" --lcm-url "$URL"; }
status_field() { cli status | sed -n "s/.*\"$1\":\"\\([^\"]*\\)\".*/\\1/p"; }
# Reset from a new client until accepted (the board back within the reconnect backoff).
reset_until_accepted() {
  for _ in $(seq 40); do
    cli send reset 2>/dev/null | grep -q '"accepted":true' && return 0
    sleep 0.25
  done
  fail "reset not accepted within 10 s after $1"
}
# Stall the simulator for $1 s; expect a latched fault naming a board when $2 = fault.
stall() {
  local before after
  before=$(tp)
  kill -STOP "$SIM_PID"; sleep "$1"; kill -CONT "$SIM_PID"
  sleep 0.5
  local state text
  state=$(status_field state); text=$(status_field fault_text)
  if [ "$2" = fault ]; then
    [ "$state" = fault ] || fail "a $1 s stall: state '$state', expected fault"
    echo "$text" | grep -q "board [1-3] stopped answering" || fail "a $1 s stall: fault_text '$text' names no board"
    after=$(tp); same_tp "$before" "$after" 20
    reset_until_accepted "a $1 s stall"
    after=$(tp); same_tp "$before" "$after" 20
    echo "stall $1 s: fault '$text', reset accepted, board 1 still (TP $after)"
  else
    [ "$state" != fault ] || fail "a $1 s stall (under the 0.2 s reply timeout) faulted: '$text'"
    echo "stall $1 s: no fault (state $state)"
  fi
}

start_sim
ip netns exec "$NS" "$TACTUSD" --backend galil --lcm-url "$URL" > "$LOG" 2>&1 &
PID=$!
sleep 1.5
kill -0 "$PID" 2>/dev/null || fail "tactusd --backend galil did not start"
out=$(cli send enable) || fail "enable: $out"
echo "$out" | grep -q '"accepted":true' || fail "enable not accepted: $out"
out=$(cli send acquire --wait-s 60) || fail "acquire over the Galil link: $out"
echo "$out" | grep -q '"final_state":"idle"' || fail "acquire did not complete: $out"
stall 0.1 none
stall 0.3 fault
stall 2 fault
# The simulator killed and restarted: the link comes back by itself, reset clears the fault.
kill -KILL "$SIM_PID"; wait "$SIM_PID" 2>/dev/null; SIM_PID=""
sleep 0.5
[ "$(status_field state)" = fault ] || fail "a killed board did not fault the daemon"
out=$(cli send reset)
echo "$out" | grep -q '"accepted":true' && fail "reset accepted while a board is down: $out"
start_sim
reset_until_accepted "the simulator restarted"
echo "board killed and restarted: reset accepted"
# Reset holds where the boards are (servo here) and waits for a command; then e-stop.
[ "$(status_field state)" = idle ] || fail "after reset: state '$(status_field state)', expected idle"
out=$(cli send e-stop) || fail "e-stop: $out"
[ "$(status_field fault_text)" = "e-stop" ] || fail "fault_text after e-stop: $(status_field fault_text)"
reset_until_accepted "e-stop"
kill -TERM "$PID"; wait "$PID"; rc=$?; PID=""
[ $rc -eq 0 ] || fail "tactusd exited $rc on SIGTERM"

# Corrupted replies, each kind, through a relay that spoils one reply of board 2 on demand:
# a protocol error (or a dropped link) is a lost board, named; reset recovers it.
sed 's/"127.0.0.1:5023", "127.0.0.1:5024", "127.0.0.1:5025"/"127.0.0.1:5033", "127.0.0.1:5034", "127.0.0.1:5035"/' \
  "$CONFIG_DIR/tactusd.yaml" > "$PROXIED"
grep -q 5034 "$PROXIED" || fail "could not point the config at the relay"
ip netns exec "$NS" python3 "$(dirname "$0")/dmc_proxy.py" 5033 5023 3 "$CONTROL" > /dev/null 2>&1 &
PROXY_PID=$!
sleep 0.5
ip netns exec "$NS" "$TACTUSD" --config "$PROXIED" --backend galil --lcm-url "$URL" > "$LOG" 2>&1 &
PID=$!
sleep 1.5
out=$(cli send enable) || fail "enable through the relay: $out"
for kind in garbage truncated extra number binary; do
  before=$(tp)
  echo "$kind 2" > "$CONTROL"
  for _ in $(seq 30); do [ "$(status_field state)" = fault ] && break; sleep 0.1; done
  text=$(status_field fault_text)
  [ "$(status_field state)" = fault ] || fail "a $kind reply from board 2 did not fault the daemon"
  echo "$text" | grep -q "board 2 stopped answering" || fail "a $kind reply: fault_text '$text'"
  [ ! -e "$CONTROL" ] || fail "the relay never spoiled a reply ($kind)"
  reset_until_accepted "a $kind reply"
  after=$(tp); same_tp "$before" "$after" 20
  echo "corrupted reply ($kind): '$text', reset accepted, board 1 still"
done
kill -TERM "$PID"; wait "$PID"; rc=$?; PID=""
[ $rc -eq 0 ] || fail "tactusd (through the relay) exited $rc on SIGTERM"
echo "1 passed, 0 failed"
