# A secured sweep across three simulated hosts (tests/integration/netns_lib.sh): host A runs the
# coordinator and the client, hosts B and C one worker each, every participant with its own
# identity from `hopsweep certs`, discovery by unicast initial peers (Fast DDS 2.9.1's discovery
# server has no DDS-Security: docs/deploy.md). The sweep completes, every point exactly once,
# with results from both remote workers. Meanwhile tcpdump records the UDP traffic of host B's
# link: the sweep's name, a random string sent in every assignment and progress message, is in
# none of its packets; nor is host B's host name (a random one, in a UTS namespace of its own:
# every work request carries it) or any client id (`client-` and 128 random bits, which the
# client's filtered reply reader announces in discovery). The same sweep without identities is
# captured too, and there all three are found: the check can fail.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/secure_lib.sh"
source "$(dirname "$0")/netns_lib.sh"
three_hosts
peer_profiles

ca="$WORK/ca"
"$HOPSWEEP" certs init "$ca" >/dev/null
issue "$ca" coordinator coordinator-a
issue "$ca" worker worker-b
issue "$ca" worker worker-c
issue "$ca" client alice
canary="canary-$(od -An -N8 -tx1 /dev/urandom | tr -d ' \n')"
# The big sweep (write_big_spec), sized by work: a few seconds for two workers, so both take part
# however fast they compute.
write_big_spec "$WORK/big.toml"
sed -e "s/^name = .*/name = \"$canary\"/" "$WORK/big.toml" >"$WORK/spec.toml"
total=$BIG_TOTAL
grep -q "^name = \"$canary\"" "$WORK/spec.toml" || fail "the spec has no canary name"
host_canary="host-$(od -An -N6 -tx1 /dev/urandom | tr -d ' \n')"
client_ids='client-[0-9a-f]{32}'  # control_client.cc: "client-" and 32 hex digits

# identity_of NAME MODE: the --identity argument of NAME in MODE (secured | plain).
identity_of() { [ "$2" = secured ] && echo "--identity $ca/$1" || true; }

# sweep MODE: one sweep in MODE with host B's link captured to $WORK/MODE.pcap; sets SWEEP_ID.
sweep() {
  local mode=$1 db="$WORK/$1.db" capture procs=() id
  ip netns exec "$B" tcpdump -i "$tag-2" -n -U -w "$WORK/$mode.pcap" udp 2>"$WORK/tcpdump-$mode.log" &
  capture=$!
  PIDS+=("$capture")
  wait_until 10 grep -q "listening on" "$WORK/tcpdump-$mode.log"
  # shellcheck disable=SC2046  # identity_of prints two words or none
  ip netns exec "$A" "$HOPSWEEP_COORDINATOR" --db "$db" --dds-profile "$WORK/host1.xml" \
    $(identity_of coordinator-a "$mode") >"$WORK/coordinator-$mode.log" 2>&1 &
  procs+=($!)
  # shellcheck disable=SC2016  # $0 and $@ are the inner shell's
  ip netns exec "$B" unshare -u sh -c 'hostname "$0" && exec "$@"' "$host_canary" "$HOPSWEEP_WORKER" --threads 1 --id worker-b --dds-profile "$WORK/host2.xml" \
    $(identity_of worker-b "$mode") >"$WORK/worker-b-$mode.log" 2>&1 &
  procs+=($!)
  ip netns exec "$C" "$HOPSWEEP_WORKER" --threads 1 --id worker-c --dds-profile "$WORK/host3.xml" \
    $(identity_of worker-c "$mode") >"$WORK/worker-c-$mode.log" 2>&1 &
  procs+=($!)
  PIDS+=("${procs[@]}")
  local client=()
  [ "$mode" = secured ] && client=(env "HOPSWEEP_IDENTITY=$ca/alice")
  # Both workers known to the coordinator first: the sweep takes a second or two, and a late
  # worker would find it done.
  both_workers() {
    ip netns exec "$A" "${client[@]}" "$HOPSWEEP" status --json --dds-profile "$WORK/host1.xml" --timeout 5 \
      2>/dev/null | grep -q '"workers_alive":2'
  }
  wait_until 30 both_workers
  id=$(ip netns exec "$A" "${client[@]}" "$HOPSWEEP" submit "$WORK/spec.toml" --dds-profile "$WORK/host1.xml" \
         --timeout 30) || fail "$mode submit failed"
  # A client that lives for the sweep (the submit and status clients end within milliseconds of
  # their reply, often before host B's participants have discovered them): its participant and
  # its reply reader, whose filter names its client id, are announced to host B's workers too.
  ip netns exec "$A" "${client[@]}" "$HOPSWEEP" watch "$id" --dds-profile "$WORK/host1.xml" --timeout 30 \
    >"$WORK/watch-$mode.log" 2>&1 &
  local watcher=$!
  PIDS+=("$watcher")
  wait_until 90 is_done "$db" "$id"
  wait "$watcher" || fail "$mode: hopsweep watch failed: $(tail -n 3 "$WORK/watch-$mode.log")"
  check_exactly_once "$db" "$id" "$total"
  local hosts
  hosts=$(sql "$db" "SELECT group_concat(DISTINCT worker_id) FROM (SELECT w.worker_id FROM blocks b
                     JOIN provenance w ON w.id = b.provenance ORDER BY w.worker_id)")
  [ "$hosts" = "worker-b,worker-c" ] || fail "$mode results came from '$hosts', expected both remote workers"
  kill -9 "${procs[@]}"
  wait "${procs[@]}" 2>/dev/null || true
  kill -INT "$capture"  # tcpdump writes out what it holds on SIGINT
  wait "$capture" 2>/dev/null || true
  SWEEP_ID=$id
}

sweep secured
pass "secured sweep $SWEEP_ID completed across three hosts, every point once, from worker-b and worker-c"
packets=$(tcpdump -r "$WORK/secured.pcap" -n 2>/dev/null | wc -l)
# The sweep is hundreds of packets on B's link (discovery, handshakes,
# assignments, results, progress); far fewer would mean the capture missed the sweep.
[ "$packets" -ge 100 ] || fail "only $packets packets captured on host B's link during the secured sweep"
found=$(grep -a -c "$canary" "$WORK/secured.pcap" || true)
[ "$found" = 0 ] || fail "the secured capture shows the spec's name in clear ($found packets)"
found=$(grep -a -c "$host_canary" "$WORK/secured.pcap" || true)
[ "$found" = 0 ] || fail "the secured capture shows host B's host name in clear ($found packets)"
found=$(grep -a -c -E "$client_ids" "$WORK/secured.pcap" || true)
[ "$found" = 0 ] || fail "the secured capture shows a client id in clear ($found packets)"
pass "$packets UDP packets on host B's link, none with the spec's name, host B's host name or a client id in clear"

sweep plain
found=$(grep -a -c "$canary" "$WORK/plain.pcap" || true)
[ "$found" -gt 0 ] || fail "the unsecured capture does not show the spec's name: the check above proves nothing"
hosts=$(grep -a -c "$host_canary" "$WORK/plain.pcap" || true)
[ "$hosts" -gt 0 ] || fail "the unsecured capture does not show host B's host name: the check above proves nothing"
clients=$(grep -a -c -E "$client_ids" "$WORK/plain.pcap" || true)
[ "$clients" -gt 0 ] || fail "the unsecured capture shows no client id: the check above proves nothing"
pass "the same sweep unsecured ($SWEEP_ID): the spec's name is in $found packets of host B's link, its host name in $hosts, a client id in $clients"
