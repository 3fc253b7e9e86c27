#!/usr/bin/env bash
# The shipped systemd unit is sandboxed: systemd-analyze's offline security
# exposure at most 3.0 (it was 9.6 UNSAFE as root with no sandbox), its own user,
# only CAP_SYS_NICE and CAP_IPC_LOCK. Exits 77 (skipped) without systemd-analyze.
set -u
UNIT=$(realpath "$1")
MAX=${2:-3.0}
command -v systemd-analyze > /dev/null || { echo "systemd-analyze not installed: skipped"; exit 77; }
out=$(cd /tmp && systemd-analyze security --offline=true "$UNIT" 2>&1)
level=$(echo "$out" | sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p')
[ -n "$level" ] || { echo "FAIL: no exposure level in:"; echo "$out"; exit 1; }
awk -v l="$level" -v m="$MAX" 'BEGIN { exit !(l <= m) }' ||
  { echo "FAIL: exposure $level > $MAX"; echo "$out" | grep '✗'; exit 1; }
for want in 'DynamicUser=yes' 'NoNewPrivileges=yes' 'AmbientCapabilities=CAP_SYS_NICE CAP_IPC_LOCK' \
            'CapabilityBoundingSet=CAP_SYS_NICE CAP_IPC_LOCK'; do
  grep -qx "$want" "$UNIT" || { echo "FAIL: $UNIT lacks '$want'"; exit 1; }
done
echo "exposure $level (at most $MAX); 1 passed, 0 failed"
