#!/usr/bin/env bash
# `pip install ./python` into a fresh virtual environment made from Debian's python3, with no
# CMake build folder in sight (the LCM types are generated from src/comms/lcmtypes by the
# package's own build): then `import tactus`, the types round-trip, and the console scripts
# run. pip's cache (filled by scripts/bootstrap.sh) keeps it quick.
set -u
SRC=$(cd "$(dirname "$0")/../.." && pwd)
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
BASE=/usr/bin/python3
[ -x "$BASE" ] || BASE=$(command -v python3)
"$BASE" -m venv "$WORK/venv" || fail "python3 -m venv (Debian: python3-venv)"
cp -r "$SRC/python" "$WORK/python"  # a copy: no build folder of the tree is reachable from it
rm -rf "$WORK/python/build" "$WORK/python"/*.egg-info
# Debian's lcm-gen (1.3.1), as the bootstrap meets it, not one a venv on PATH may bring.
PATH=/usr/bin:/bin TACTUS_LCM_TYPES="$SRC/src/comms/lcmtypes" "$WORK/venv/bin/pip" install -q \
  --disable-pip-version-check "$WORK/python" || fail "pip install ./python"
"$WORK/venv/bin/python" - <<'PY' || fail "import tactus"
import tactus, tactus.log, tactus.types as t
m = t.command_t(); m.kind = t.COMMAND_KINDS.index("rotate"); m.angle = 0.5
assert t.command_t.decode(m.encode()).angle == 0.5
assert "tactus_lcm" in t.status_t.__module__
s = t.status_t(); s.in_contact = [True, False, True, False]
got = t.status_t.decode(s.encode()).in_contact  # lcm-gen 1.3.1 made this a map (setup.py)
assert got == [True, False, True, False], got
print("import tactus", tactus.__version__, "with", len(t.COMMAND_KINDS), "command kinds")
PY
"$WORK/venv/bin/tactus-client" --help > /dev/null || fail "tactus-client --help"
"$WORK/venv/bin/tactus-log" --help > /dev/null || fail "tactus-log --help"
out=$("$WORK/venv/bin/tactus-log" "$WORK/none.lcmlog" 2>&1); [ $? -eq 1 ] || fail "tactus-log on a missing file: $out"
echo "$out" | grep -q "no such log" || fail "tactus-log's message: $out"
echo "1 passed, 0 failed"
