# Three simulated hosts: network namespaces joined by veth pairs on a bridge, with addresses
# that exist only inside them (10.99.0.0/24). Host A runs a Fast DDS discovery server and the
# coordinator, hosts B and C one worker each; every participant uses the discovery-client
# profile rendered for its host. A sweep runs to completion; the namespaces are removed.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/netns_lib.sh"
three_hosts

# fast-discovery-server serves DDS domain 0 only; the namespaces are private, so 0 is safe here.
export HOPSWEEP_DOMAIN=0
render="$HOPSWEEP_SOURCE_DIR/deploy/dds/render-discovery-profile.sh"
bash "$render" 10.99.0.1 11811 >"$WORK/profile.xml"
for n in 1 2 3; do cp "$WORK/profile.xml" "$WORK/host$n.xml"; done  # one profile serves every host

ip netns exec "$A" fast-discovery-server -i 0 -l 10.99.0.1 -p 11811 >"$WORK/discovery.log" 2>&1 &
PIDS+=($!)
sleep 1  # let the server bind before its clients start announcing to it
db="$WORK/results.db"
ip netns exec "$A" "$HOPSWEEP_COORDINATOR" --db "$db" --dds-profile "$WORK/host1.xml" >"$WORK/coordinator.log" 2>&1 &
PIDS+=($!)
ip netns exec "$B" "$HOPSWEEP_WORKER" --threads 1 --id worker-b --dds-profile "$WORK/host2.xml" >"$WORK/worker-b.log" 2>&1 &
PIDS+=($!)
ip netns exec "$C" "$HOPSWEEP_WORKER" --threads 1 --id worker-c --dds-profile "$WORK/host3.xml" >"$WORK/worker-c.log" 2>&1 &
PIDS+=($!)

# Sized by work (write_big_spec: a few seconds for two workers), so both take part however fast
# they compute.
write_big_spec "$WORK/spec.toml"
id=$(ip netns exec "$A" "$HOPSWEEP" submit "$WORK/spec.toml" \
       --dds-profile "$WORK/host1.xml" --timeout 30) || { for f in "$WORK"/*.log; do echo "== $f"; tail -n 5 "$f"; done; fail "submit over the discovery server failed"; }
wait_until 120 is_done "$db" "$id"
check_exactly_once "$db" "$id" "$BIG_TOTAL"
hosts=$(sql "$db" "SELECT group_concat(DISTINCT worker_id) FROM (SELECT w.worker_id FROM blocks b JOIN provenance w ON w.id = b.provenance ORDER BY w.worker_id)")
[ "$hosts" = "worker-b,worker-c" ] || fail "results came from '$hosts', expected both remote workers"
pass "sweep completed across three hosts; results from $hosts"
