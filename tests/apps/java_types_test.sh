#!/usr/bin/env bash
# The Java types for lcm-spy match the Python (and so the C++) ones: every fingerprint equal,
# and a status encoded by Python decoded by Java with its fields. Needs the jar (built when
# a JDK and Debian's liblcm-java are there: scripts/bootstrap.sh --java).
set -u
JAR=$1
PYTHON=$2
HERE=$(cd "$(dirname "$0")" && pwd)
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$PYTHON" - "$WORK/status.bin" > "$WORK/python.txt" <<'PY' || fail "python side"
import sys
import tactus.types as t
for name in ("command_t", "command_ack_t", "status_t", "event_t", "trajectory_t",
             "object_estimate_t", "skill_t", "sim_truth_t"):
    fp = getattr(t, name)._get_packed_fingerprint()
    print(name, int.from_bytes(fp, "big", signed=True))
s = t.status_t(); s.tick = 4242; s.joints[3][5] = -0.125; s.loop_overruns = 7
open(sys.argv[1], "wb").write(s.encode())
PY
echo "decoded 4242 -0.125 7" >> "$WORK/python.txt"
javac -nowarn -cp "/usr/share/java/lcm.jar:$JAR" -d "$WORK" "$HERE/../java/TypesMatch.java" || fail "javac"
java -cp "/usr/share/java/lcm.jar:$JAR:$WORK" TypesMatch "$WORK/status.bin" > "$WORK/java.txt" || fail "java"
diff "$WORK/python.txt" "$WORK/java.txt" || fail "the Java types differ from the Python ones"
cat "$WORK/java.txt"
echo "1 passed, 0 failed"
