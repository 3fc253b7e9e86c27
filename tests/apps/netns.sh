# Sourced by the end-to-end scripts: a private network namespace with
# multicast on its loopback, so that no packet can leave it. Needs root and
# iproute2.
#   netns_up NAME   create it, or exit 77 (ctest: skipped) when not allowed; exit 1
#                   instead when TACTUS_REQUIRE_NETNS=1 (as .ci/run sets)
#   in_ns CMD...    run CMD inside it
#   netns_down      delete it (call it from the EXIT trap)
NS=""
netns_up() {
  if ! ip netns add "$1" 2>/dev/null; then
    if [ "${TACTUS_REQUIRE_NETNS:-0}" = 1 ]; then  # .ci/run: a skip would hide a failure
      echo "FAIL: cannot create a network namespace (needs root and iproute2) and TACTUS_REQUIRE_NETNS=1"
      exit 1
    fi
    echo "SKIP: cannot create a network namespace here (needs root and iproute2)"
    exit 77
  fi
  NS=$1
  ip -n "$NS" link set lo up
  ip -n "$NS" route add 224.0.0.0/4 dev lo
}
in_ns() { ip netns exec "$NS" "$@"; }
netns_down() { [ -n "$NS" ] && ip netns del "$NS" 2>/dev/null; }
