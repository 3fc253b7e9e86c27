#!/usr/bin/env bash
# The soak (docs/reliability.md, "Soak"): tactusd in real time at 1 kHz on the Galil path
# (tactus-galil-sim over TCP), for DURATION seconds, while a client issues randomised valid
# and invalid commands, garbage floods the command channel and the simulated boards stall.
# Every minute it samples tactusd's VmRSS and VmLck; at the end it reports memory, missed
# ticks, faults by kind, what the comms thread dropped, and unhandled exceptions (must be 0).
#
#   scripts/soak.sh [--duration-s 3600] [--build build] [--out build/soak] [--seed 1]
#
# Runs in a private network namespace (needs root; no packet leaves it). Writes memory.csv,
# tactusd.log, actions.csv and summary.md in --out; exits 1 if a bound is broken (final RSS
# more than 10 % over the first minute's, an unhandled exception, tactusd died or did not
# exit 0).
set -u
DURATION=3600
BUILD=build
OUT=""
SEED=1
while [ $# -gt 0 ]; do
  case $1 in
    --duration-s) DURATION=$2; shift 2 ;;
    --build) BUILD=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --seed) SEED=$2; shift 2 ;;
    -h|--help) sed -n 2,13p "$0"; exit 0 ;;
    *) echo "soak.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=${OUT:-$BUILD/soak}
TACTUSD=$BUILD/apps/tactusd/tactusd
TACTUS=$BUILD/apps/tactus/tactus
SIM=$BUILD/apps/tactus-galil-sim/tactus-galil-sim
for b in "$TACTUSD" "$TACTUS" "$SIM"; do
  [ -x "$b" ] || { echo "soak.sh: $b not built (cmake --build $BUILD)" >&2; exit 2; }
done
mkdir -p "$OUT"
. "$ROOT/tests/apps/netns.sh"
URL='udpm://239.255.76.67:7667?ttl=0'
LOG=$OUT/tactusd.log
PID=""
SIM_PID=""
cleanup() {
  [ -n "$SIM_PID" ] && kill -CONT "$SIM_PID" 2>/dev/null && kill "$SIM_PID" 2>/dev/null
  [ -n "$PID" ] && kill "$PID" 2>/dev/null
  netns_down
}
trap cleanup EXIT
netns_up "tactus-soak-$$"
RANDOM=$SEED

ip netns exec "$NS" "$SIM" --port 5023 > "$OUT/galil-sim.log" 2>&1 &
SIM_PID=$!
sleep 1
ip netns exec "$NS" "$TACTUSD" --backend galil --lcm-url "$URL" > "$LOG" 2>&1 &
PID=$!
sleep 1.5
kill -0 "$PID" 2>/dev/null || { echo "soak.sh: tactusd did not start"; cat "$LOG"; exit 1; }

# A CLI call; its exit code on stdout, and its last line in failures.log when it fails (a
# refusal is expected; "no answer" is what the summary counts).
cli() {
  local out rc
  out=$(timeout 30 ip netns exec "$NS" "$TACTUS" --json "$@" --lcm-url "$URL" 2>&1); rc=$?
  [ $rc -eq 0 ] || echo "$(( $(date +%s) - start )) $1 $2: $(echo "$out" | tail -1)" >> "$OUT/failures.log"
  echo $rc
}
kb() { awk -v k="$1:" '$1 == k { print $2 }' "/proc/$PID/status"; }
echo "minute,elapsed_s,vm_rss_kb,vm_lck_kb,actions" > "$OUT/memory.csv"
echo "elapsed_s,action,exit" > "$OUT/actions.csv"
: > "$OUT/failures.log"
start=$(date +%s)
next_sample=$start
minute=0
actions=0
echo "soak: $DURATION s, seed $SEED, writing $OUT"
while :; do
  now=$(date +%s)
  elapsed=$((now - start))
  [ $elapsed -ge "$DURATION" ] && break
  kill -0 "$PID" 2>/dev/null || { echo "soak.sh: tactusd died after $elapsed s"; break; }
  if [ "$now" -ge "$next_sample" ]; then
    echo "$minute,$elapsed,$(kb VmRSS),$(kb VmLck),$actions" >> "$OUT/memory.csv"
    echo "  minute $minute: VmRSS $(kb VmRSS) kB, VmLck $(kb VmLck) kB, $actions actions"
    minute=$((minute + 1))
    next_sample=$((next_sample + 60))
  fi
  r=$((RANDOM % 100))
  case $r in
    [0-9]) a="enable"; rc=$(cli send enable) ;;
    1[0-9]) a="acquire"; rc=$(cli send acquire --wait-s 20) ;;
    2[0-4]) a="home"; rc=$(cli send home --wait-s 20) ;;
    2[5-9]) a="acquire-no-heartbeat"; rc=$(cli send acquire --no-wait) ;;
    3[0-4]) a="resume"; rc=$(cli send resume --wait-s 20) ;;
    3[5-9]) a="hold"; rc=$(cli send hold) ;;
    4[0-4]) a="e-stop"; rc=$(cli send e-stop) ;;
    4[5-9]|5[0-4]) a="reset"; rc=$(cli send reset) ;;
    5[5-9]) a="status"; rc=$(cli status) ;;
    6[0-4]) a="move-out-of-range"; rc=$(cli send move --joints 9,9,9,9,9,9 --fingers 1) ;;
    6[5-9]) a="move-small"; rc=$(cli send move --joints 0.05,0,0,0,0,0 --fingers 1 --wait-s 20) ;;
    7[0-4]) a="abort"; rc=$(cli send abort) ;;
    7[5-9]) a="garbage"; timeout 30 ip netns exec "$NS" python3 "$ROOT/tests/apps/lcm_flood.py" \
              239.255.76.67 7667 TACTUS_COMMAND 2000 > /dev/null 2>&1; rc=$? ;;
    8[0-9])
      ms=$((50 + RANDOM % 450))  # a board stall of 50..500 ms
      a="stall-${ms}ms"
      kill -STOP "$SIM_PID"; sleep "0.$(printf '%03d' $ms)"; kill -CONT "$SIM_PID"; rc=0 ;;
    *) a="idle-1s"; sleep 1; rc=0 ;;
  esac
  actions=$((actions + 1))
  echo "$elapsed,$a,$rc" >> "$OUT/actions.csv"
done
echo "$minute,$(( $(date +%s) - start )),$(kb VmRSS),$(kb VmLck),$actions" >> "$OUT/memory.csv"

alive=1
kill -0 "$PID" 2>/dev/null || alive=0
rc=1
if [ $alive = 1 ]; then kill -TERM "$PID"; wait "$PID"; rc=$?; fi
PID=""
first_rss=$(awk -F, 'NR == 3 { print $3 }' "$OUT/memory.csv")  # after the first minute
first_rss=${first_rss:-$(awk -F, 'NR == 2 { print $3 }' "$OUT/memory.csv")}
last_rss=$(awk -F, 'END { print $3 }' "$OUT/memory.csv")
max_lck=$(awk -F, 'NR > 1 && $4 > m { m = $4 } END { print m }' "$OUT/memory.csv")
min_lck=$(awk -F, 'NR > 1 && (m == "" || $4 < m) { m = $4 } END { print m }' "$OUT/memory.csv")
loop=$(grep -o 'loop: .*' "$LOG" | tail -1)
comms=$(grep -o 'comms: .*' "$LOG" | tail -1)
exceptions=$(echo "$comms" | sed -n 's/.* \([0-9]*\) handler exceptions.*/\1/p')
terminate=$(grep -c "terminate called\|Aborted\|uncaught" "$LOG")
{
  echo "# Soak, $(date -u +%Y-%m-%d), $DURATION s, seed $SEED, commit $(git -C "$ROOT" rev-parse --short HEAD)"
  echo
  echo "- actions: $actions ($(cut -d, -f2 "$OUT/actions.csv" | tail -n +2 | sed 's/-[0-9]*ms$//' | sort | uniq -c | awk '{printf "%s %s, ", $2, $1}' | sed 's/, $//'))"
  echo "- VmRSS: $first_rss kB after the first minute, $last_rss kB at the end" \
       "($(awk -v a="$first_rss" -v b="$last_rss" 'BEGIN { printf "%+.1f %%", (b - a) * 100 / a }'))"
  echo "- VmLck: $min_lck to $max_lck kB"
  echo "- $loop"
  echo "- $comms"
  echo "- faults by kind:"
  grep -o -- '-> fault: .*' "$LOG" | sed 's/-> fault: //; s/[0-9]\+ counts/N counts/; s/[0-9.]\+ N$/F N/' |
    sort | uniq -c | sort -rn | sed 's/^ */  - /'
  echo "- commands without an answer within the CLI's 2 s: $(grep -c 'no answer from tactusd' "$OUT/failures.log")" \
       "($(grep 'no answer from tactusd' "$OUT/failures.log" | awk '{sub(/:$/, "", $3); print $3}' | sort | uniq -c | awk '{printf "%s %s, ", $2, $1}' | sed 's/, $//'))"
  echo "- unhandled exceptions: ${exceptions:-?} in handlers, $terminate terminations"
  echo "- tactusd: $([ $alive = 1 ] && echo "alive at the end, exit $rc on SIGTERM" || echo "DIED")"
} > "$OUT/summary.md"
cat "$OUT/summary.md"
ok=1
[ $alive = 1 ] && [ $rc -eq 0 ] || ok=0
[ "${exceptions:-1}" = 0 ] && [ "$terminate" = 0 ] || ok=0
awk -v a="$first_rss" -v b="$last_rss" 'BEGIN { exit !(b <= a * 1.10) }' || { echo "FAIL: RSS grew more than 10 %"; ok=0; }
[ $ok = 1 ] && echo "soak: passed" || { echo "soak: FAILED"; exit 1; }
