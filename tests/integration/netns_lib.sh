# Three simulated hosts for the multi-host tests (sourced after lib.sh): network namespaces
# A, B, C joined by veth pairs on a bridge in A, with addresses that exist only inside them
# (A 10.99.0.1, B 10.99.0.2, C 10.99.0.3 on 10.99.0.0/24). B's and C's ends are $tag-2 and
# $tag-3. Every process left in them is killed and the namespaces are removed at exit.

three_hosts() {
  tag="hs$$"
  A="$tag-a" B="$tag-b" C="$tag-c"
  # Keep the test's exit status through the namespace removal for cleanup to report (passed
  # on: a failing `(exit $rc)` would end the trap under set -e before cleanup ran).
  trap 'rc=$?; remove_namespaces; cleanup "$rc"' EXIT
  for ns in "$A" "$B" "$C"; do ip netns add "$ns"; ip -n "$ns" link set lo up; done
  ip -n "$A" link add br0 type bridge
  ip -n "$A" addr add 10.99.0.1/24 dev br0
  ip -n "$A" link set br0 up
  local n=2 ns
  for ns in "$B" "$C"; do
    ip link add "$tag-$n" type veth peer name "$tag-p$n"
    ip link set "$tag-$n" netns "$ns"
    ip link set "$tag-p$n" netns "$A"
    ip -n "$A" link set "$tag-p$n" master br0 up
    ip -n "$ns" addr add "10.99.0.$n/24" dev "$tag-$n"
    ip -n "$ns" link set "$tag-$n" up
    n=$((n + 1))
  done
  [ "$(ip -n "$B" -br addr show "$tag-2" | awk '{print $3}')" = 10.99.0.2/24 ] || fail "host B has no address"
  [ "$(ip -n "$C" -br addr show "$tag-3" | awk '{print $3}')" = 10.99.0.3/24 ] || fail "host C has no address"
  pass "three hosts on 10.99.0.0/24"
}

remove_namespaces() {
  local ns
  for ns in "$A" "$B" "$C"; do ip netns pids "$ns" 2>/dev/null | xargs -r kill -9 2>/dev/null || true; done
  for ns in "$A" "$B" "$C"; do ip netns del "$ns" 2>/dev/null || true; done
}

# peer_profiles: $WORK/host1.xml .. host3.xml, discovery by unicast initial peers
# (deploy/dds/render-peers-profile.sh), as little as it needs: hosts B and C list host A (the
# coordinator's), host A lists no other (it answers whoever announces itself).
peer_profiles() {
  local render="$HOPSWEEP_SOURCE_DIR/deploy/dds/render-peers-profile.sh"
  bash "$render" 10.99.0.1 >"$WORK/host1.xml"
  bash "$render" 10.99.0.2 10.99.0.1 >"$WORK/host2.xml"
  bash "$render" 10.99.0.3 10.99.0.1 >"$WORK/host3.xml"
}
