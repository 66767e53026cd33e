# The DDS profile of the Kubernetes pods (deploy/k8s/render-udp-profile.sh) against the
# failure it exists for. Pods on one node share the host but not /dev/shm, and Fast DDS offers
# shared memory to every participant on the same host: data sent that way never arrives. Here
# each process (discovery server, coordinator, two workers, the client) gets a /dev/shm of its
# own (a mount namespace with a fresh tmpfs), as in such pods. With the discovery-client
# profile's transports put back to Fast DDS's builtin ones (SHM among them) the coordinator
# never answers; with the pods' profile (UDPv4 only) the sweep completes, every point once.
source "$(dirname "$0")/lib.sh"

# own_shm CMD...: becomes CMD (exec all the way down, so `own_shm ... &` gives CMD's pid in $!),
# in a mount namespace of its own with an empty /dev/shm. In the foreground, call it in a
# subshell: ( own_shm ... ).
own_shm() { exec unshare -m sh -c 'mount -t tmpfs -o size=64m hopsweep-shm /dev/shm && exec "$@"' own_shm "$@"; }
# start_cluster PROFILE TAG: discovery server, coordinator and two workers, each in own_shm.
start_cluster() {
  local profile=$1 tag=$2
  own_shm fast-discovery-server -i 0 -l 127.0.0.1 -p 11811 >"$WORK/$tag-discovery.log" 2>&1 &
  PIDS+=($!)
  sleep 1  # let the server bind before its clients announce themselves to it
  own_shm "$HOPSWEEP_COORDINATOR" --db "$WORK/$tag.db" --dds-profile "$profile" >"$WORK/$tag-coordinator.log" 2>&1 &
  PIDS+=($!)
  for w in 1 2; do
    own_shm "$HOPSWEEP_WORKER" --threads 1 --id "$tag-w$w" --dds-profile "$profile" >"$WORK/$tag-w$w.log" 2>&1 &
    PIDS+=($!)
  done
}
stop_cluster() {
  for pid in "${PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do wait "$pid" 2>/dev/null || true; done
  PIDS=()
}

# fast-discovery-server serves DDS domain 0 only; this network namespace is private.
export HOPSWEEP_DOMAIN=0
# Sized by work (a few seconds on two workers), so both workers join before it ends however fast
# they compute: a small sweep can be done by the first worker discovered.
spec="$WORK/spec.toml"
write_big_spec "$spec"
total=$BIG_TOTAL

# The same profile with Fast DDS's builtin transports (shared memory and UDPv4) instead of UDPv4 only.
bash "$HOPSWEEP_SOURCE_DIR/deploy/dds/render-discovery-profile.sh" 127.0.0.1 11811 |
  sed -e '/<userTransports>/d' -e 's|<useBuiltinTransports>false<|<useBuiltinTransports>true<|' >"$WORK/with-shm.xml"
grep -q '<useBuiltinTransports>true<' "$WORK/with-shm.xml" || fail "the builtin-transports profile was not made"
start_cluster "$WORK/with-shm.xml" shm
# The harm must be the transport's, not a cluster that never came up: the coordinator has
# opened its database, and every process is still running when the submit gives up.
wait_until 20 test -f "$WORK/shm.db"
if (own_shm "$HOPSWEEP" submit "$spec" --dds-profile "$WORK/with-shm.xml" --timeout 15 >"$WORK/shm-submit.log" 2>&1); then
  fail "with shared memory offered across separate /dev/shm, the coordinator still answered"
fi
grep -q "the coordinator did not answer 'submit' within" "$WORK/shm-submit.log" ||
  fail "the submit failed for another reason than no answer: $(cat "$WORK/shm-submit.log")"
for pid in "${PIDS[@]}"; do
  kill -0 "$pid" 2>/dev/null || fail "process $pid of the cluster had exited before the submit gave up"
done
stop_cluster
pass "with the SHM transport on and no /dev/shm in common, the submit gets no answer (the harm), the cluster up"

# A host name, as the pods give the discovery Service's: resolved by the renderer.
bash "$HOPSWEEP_SOURCE_DIR/deploy/k8s/render-udp-profile.sh" localhost 11811 >"$WORK/pod.xml"
start_cluster "$WORK/pod.xml" pod
id=$(own_shm "$HOPSWEEP" submit "$spec" --dds-profile "$WORK/pod.xml" --timeout 30) || fail "submit with the pods' profile failed"
wait_until 120 is_done "$WORK/pod.db" "$id"
check_exactly_once "$WORK/pod.db" "$id" "$total"
hosts=$(sql "$WORK/pod.db" "SELECT group_concat(DISTINCT worker_id) FROM (SELECT w.worker_id FROM blocks b JOIN provenance w ON w.id = b.provenance ORDER BY w.worker_id)")
[ "$hosts" = "pod-w1,pod-w2" ] || fail "results came from '$hosts', expected both workers"
stop_cluster
pass "with the pods' UDPv4-only profile the sweep completes across separate /dev/shm; results from $hosts"
