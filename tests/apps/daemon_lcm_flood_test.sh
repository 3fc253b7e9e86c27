#!/usr/bin/env bash
# Hostile packets on the LCM URL cannot grow tactusd's memory or lock a client out: a burst
# of crafted udpm packets (fragments claiming 256 MB, orphans scattered over 256 MB, garbage)
# on the command channel must raise neither VmRSS nor VmLck by more than 16 MB, and enable,
# e-stop and reset from a new client must work afterwards. In a network namespace the test
# creates (no packet leaves it); exits 77 (skipped) without root.
set -u
TACTUSD=$1
TACTUS=$2
COMMS_TEST=$3
FLOOD="$(dirname "$0")/lcm_flood.py"
. "$(dirname "$0")/netns.sh"
URL='udpm://239.255.76.67:7667?ttl=0'
LOG=$(mktemp)
PID=""
fail() { echo "FAIL: $*"; echo "--- tactusd log:"; cat "$LOG"; exit 1; }
cleanup() { [ -n "$PID" ] && kill "$PID" 2>/dev/null; netns_down; rm -f "$LOG"; }
trap cleanup EXIT
netns_up "tactus-flood-$$"
# The receiver against LCM's own sender, whole and fragmented (skipped outside a namespace).
out=$(TACTUS_MULTICAST_OK=1 in_ns "$COMMS_TEST" --gtest_filter='UdpmReceiverTest.*' 2>&1)
echo "$out" | grep -q '\[  PASSED  \] 1 test' || fail "UdpmReceiverTest in the namespace: $out"
kb() { awk -v k="$1:" '$1 == k { print $2 }' "/proc/$PID/status"; }

ip netns exec "$NS" "$TACTUSD" --lcm-url "$URL" > "$LOG" 2>&1 &
PID=$!
sleep 1
kill -0 "$PID" 2>/dev/null || fail "tactusd did not start"
out=$(in_ns "$TACTUS" --json send enable --lcm-url "$URL") || fail "enable: $out"
rss0=$(kb VmRSS); lck0=$(kb VmLck)
in_ns python3 "$FLOOD" 239.255.76.67 7667 TACTUS_COMMAND 30000 || fail "flood script"
sleep 1
kill -0 "$PID" 2>/dev/null || fail "tactusd died under the flood"
rss1=$(kb VmRSS); lck1=$(kb VmLck)
echo "VmRSS ${rss0} -> ${rss1} kB, VmLck ${lck0} -> ${lck1} kB"
[ $((rss1 - rss0)) -le 16384 ] || fail "VmRSS grew by $((rss1 - rss0)) kB (> 16 MB)"
[ $((lck1 - lck0)) -le 16384 ] || fail "VmLck grew by $((lck1 - lck0)) kB (> 16 MB)"
# A well-behaved client is still served: e-stop, then reset from another new client.
out=$(in_ns "$TACTUS" --json send e-stop --lcm-url "$URL") || fail "e-stop after the flood: $out"
out=$(in_ns "$TACTUS" --json send reset --lcm-url "$URL") || fail "reset after the flood: $out"
echo "$out" | grep -q '"accepted":true' || fail "reset not accepted: $out"
out=$(in_ns "$TACTUS" --json status --lcm-url "$URL") || fail "status after the flood: $out"
echo "$out" | grep -q '"state":"disabled"\|"state":"idle"' || fail "not recovered: $out"
kill -TERM "$PID"; wait "$PID"; rc=$?; PID=""
[ $rc -eq 0 ] || fail "tactusd exited $rc on SIGTERM after the flood"
echo "1 passed, 0 failed"
