# container_test.sh BUILD_DIR: the fleet in containers, run for real. The image is built with
# podman from deploy/container/Containerfile (its `prebuilt` target, from this build's installed
# tree, on a local Debian base: deploy/container/build-local.sh), then twice over -- an unsecured
# domain with a discovery server, then a secured domain with unicast peers (Fast DDS 2.9.1's
# discovery server has no DDS-Security, docs/deploy.md) -- every program runs in a container of
# its own, each container in a network namespace this test made, joined by veth pairs to a
# bridge in one more namespace (10.98.0.0/24, addresses only inside them; never a podman
# network). The coordinator keeps its database on a podman volume. Three workers start; one is
# killed mid-sweep and two more join; the coordinator is killed and started again on the same
# volume; every point must be stored exactly once, and every worker that ran must have stored
# some (the two that joined, together). Every container, volume, image and namespace it made is
# removed by name at the end, also on failure.
# Exit 77 (skipped) only when podman is absent.
set -euo pipefail
BUILD=$(cd "${1:?usage: container_test.sh BUILD_DIR}" && pwd)
command -v podman >/dev/null || { echo "SKIP: podman is not installed (deploy/install-deps.sh)"; exit 77; }
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/secure_lib.sh"

tag="hc$$"
image="localhost/hopsweep-test:$tag"
base=""
CONTAINERS=() VOLUMES=() NAMESPACES=()
# runc: crun fails on this kind of machine's hybrid cgroup hierarchy. Explicit ulimits: podman's
# defaults and `--ulimit host` both ask for more than the runtime may set without
# CAP_SYS_RESOURCE; these are far above what the programs use (nproc counts per uid, and every
# container runs as uid 10001).
pm() { podman --runtime runc "$@"; }
run_opts=(--ulimit nofile=16384:16384 --ulimit nproc=16384:16384)

# save_and_remove NAME...: the container's output into $WORK/NAME.log (lib.sh's cleanup shows
# the logs of a failed test), then the container removed.
save_and_remove() {
  local c
  for c in "$@"; do
    pm container exists "$c" || continue  # the client removed itself; its output went to ours
    pm logs "$c" >"$WORK/$c.log" 2>&1 || true
    pm rm -f -t 0 "$c" >/dev/null 2>&1 || true
  done
}
teardown() {
  local rc=$? ns v
  save_and_remove "${CONTAINERS[@]:-}"
  for v in "${VOLUMES[@]:-}"; do [ -n "$v" ] && pm volume rm -f "$v" >/dev/null 2>&1 || true; done
  pm rmi -f "$image" >/dev/null 2>&1 || true
  [ -z "$base" ] || pm rmi -f "$base" >/dev/null 2>&1 || true
  for ns in "${NAMESPACES[@]:-}"; do [ -n "$ns" ] && ip netns del "$ns" 2>/dev/null || true; done
  cleanup "$rc"
}
trap teardown EXIT

# The hosts: the hub namespace holds only the bridge; host N is namespace $tag-N at 10.98.0.N.
hub="$tag-hub"
ip netns add "$hub"; NAMESPACES+=("$hub")
ip -n "$hub" link add br0 type bridge
ip -n "$hub" link set br0 up
add_host() {
  local n=$1 ns="$tag-$1"
  ip netns add "$ns"; NAMESPACES+=("$ns")
  ip -n "$ns" link set lo up
  ip link add "$tag-$n" type veth peer name "$tag-p$n"
  ip link set "$tag-$n" netns "$ns"
  ip link set "$tag-p$n" netns "$hub"
  ip -n "$hub" link set "$tag-p$n" master br0 up
  ip -n "$ns" addr add "10.98.0.$n/24" dev "$tag-$n"
  ip -n "$ns" link set "$tag-$n" up
}
# 1 discovery server, 2 coordinator, 3 client, 11..15 workers.
for n in 1 2 3 11 12 13 14 15; do add_host "$n"; done
[ "$(ip -n "$tag-13" -br addr show "$tag-13" | awk '{print $3}')" = 10.98.0.13/24 ] || fail "host 13 has no address"

started=$SECONDS
base=$(bash "$HOPSWEEP_SOURCE_DIR/deploy/container/build-local.sh" "$BUILD" "$image") || fail "the image did not build"
size=$(pm image inspect --format '{{.Size}}' "$image")
pass "image $image built on $base in $((SECONDS - started)) s, $((size / 1000000)) MB"

# A 323,200-point SLIP sweep at rtol 1e-11, sized by work (a faster core keeps shortening a sweep
# sized by points): well over ten seconds on two cores, so that the faults below land mid-sweep
# (each is checked to have done so), with room for the newcomers' first results before they are
# held (two newcomers with nothing else to wait for once finished a 101,000-point sweep before
# both had been seen storing).
sed -e 's/^m = .*/m = { linspace = [8.0, 12.0, 80] }/' -e 's/^rtol = 1e-9$/rtol = 1e-11/' \
  "$HOPSWEEP_SOURCE_DIR/tests/integration/fault-sweep.toml" >"$WORK/spec.toml"
grep -q "^rtol = 1e-11$" "$WORK/spec.toml" || fail "fault-sweep.toml no longer has the rtol this test tightens"
total=323200
chmod 644 "$WORK/spec.toml"
chmod 755 "$WORK"  # the containers' uid 10001 reads the profiles and the spec mounted from here

# lib.sh's queries read the database inside the running coordinator container, as its own user:
# a sqlite3 run as root on the volume would create -wal/-shm files the coordinator then refuses
# (they must be its own), and the container's sqlite3 loads the image's extension.
db=/var/lib/hopsweep/hopsweep.db
export HOPSWEEP_SQLITE_EXTENSION=/usr/local/lib/hopsweep/libhopsweep_sqlite.so
sqlite3() { pm exec "$COORDINATOR" sqlite3 "$@"; }
stored_by() { [ "$(points_from "$db" "$1" "$2")" -gt 0 ]; }
# One query (each is a `podman exec`, ~0.3 s): the newcomers are stopped as soon as they stored.
newcomers_stored() {
  [ "$(sql "$db" "SELECT count(*) FROM blocks b JOIN provenance w ON w.id = b.provenance
                   WHERE b.sweep_id = '$1' AND w.worker_id IN ('w4-$2', 'w5-$2')" 2>/dev/null || echo 0)" -gt 0 ]
}

# opts_for MODE NAME HOST: into the array OPTS, podman's options for container NAME on host HOST:
# MODE's profile for that host, MODE's domain, and (secured) its identity $WORK/MODE/ca/NAME,
# read-only.
opts_for() {
  local mode=$1 name=$2 n=$3
  OPTS=(--name "$tag-$name" --network "ns:/run/netns/$tag-$n" "${run_opts[@]}"
        -v "$WORK/$mode/host$n.xml:/etc/hopsweep/dds.xml:ro" -e HOPSWEEP_DDS_PROFILE=/etc/hopsweep/dds.xml
        -e HOPSWEEP_DOMAIN="$DOMAIN")
  [ "$mode" != secured ] ||
    OPTS+=(-v "$WORK/$mode/ca/$name:/etc/hopsweep/identity:ro" -e HOPSWEEP_IDENTITY=/etc/hopsweep/identity)
  CONTAINERS+=("$tag-$name")
}
# start MODE NAME HOST IMAGE_ARGS...: container NAME, detached.
start() {
  opts_for "$1" "$2" "$3"
  local name=$2; shift 3
  pm run -d "${OPTS[@]}" "$@" >/dev/null || fail "container $name did not start"
}
running() { [ "$(pm inspect --format '{{.State.Running}}' "$tag-$1" 2>/dev/null)" = true ]; }
start_coordinator_container() {
  start "$1" "$2" 2 -v "$VOLUME:/var/lib/hopsweep" "$image" hopsweep-coordinator --db "$db"
  COORDINATOR="$tag-$2"
}
start_worker_container() { start "$1" "$2" "$3" "$image" hopsweep-worker --threads 1 --id "$2"; }

# fleet MODE: the whole scenario on MODE's domain (discovery | secured).
checked=0
fleet() {
  local mode=$1 n
  mkdir -p "$WORK/$mode"
  if [ "$mode" = discovery ]; then
    DOMAIN=0  # fast-discovery-server serves domain 0; these namespaces are the test's own
    bash "$HOPSWEEP_SOURCE_DIR/deploy/k8s/render-udp-profile.sh" 10.98.0.1 11811 >"$WORK/$mode/udp.xml"
    for n in 1 2 3 11 12 13 14 15; do cp "$WORK/$mode/udp.xml" "$WORK/$mode/host$n.xml"; done
  else
    DOMAIN=$HOPSWEEP_DOMAIN
    # Each host lists the coordinator's; the coordinator answers whoever announces itself.
    bash "$HOPSWEEP_SOURCE_DIR/deploy/dds/render-peers-profile.sh" 10.98.0.2 >"$WORK/$mode/host2.xml"
    for n in 3 11 12 13 14 15; do
      bash "$HOPSWEEP_SOURCE_DIR/deploy/dds/render-peers-profile.sh" "10.98.0.$n" 10.98.0.2 >"$WORK/$mode/host$n.xml"
    done
    "$HOPSWEEP" certs init "$WORK/$mode/ca" >/dev/null
    issue "$WORK/$mode/ca" coordinator "coordinator-1-$mode"
    issue "$WORK/$mode/ca" client "client-$mode"
    for n in 1 2 3 4 5; do issue "$WORK/$mode/ca" worker "w$n-$mode"; done
    # The restarted coordinator is the same service: the same identity.
    cp -a "$WORK/$mode/ca/coordinator-1-$mode" "$WORK/$mode/ca/coordinator-2-$mode"
    # Mounted read-only into containers that run as uid 10001: their owner must be that user.
    chown -R 10001:10001 "$WORK/$mode/ca"
  fi
  chmod -R a+rX "$WORK/$mode"/*.xml
  VOLUME="$tag-db-$mode"
  pm volume create "$VOLUME" >/dev/null; VOLUMES+=("$VOLUME")

  [ "$mode" = secured ] ||
    start "$mode" "discovery-$mode" 1 "$image" fast-discovery-server -i 0 -l 10.98.0.1 -p 11811
  start_coordinator_container "$mode" "coordinator-1-$mode"
  for n in 1 2 3; do start_worker_container "$mode" "w$n-$mode" "1$n"; done

  local id
  opts_for "$mode" "client-$mode" 3
  # --timeout 60: the client waits for the coordinator's container to start and be discovered.
  id=$(pm run --rm "${OPTS[@]}" -v "$WORK/spec.toml:/sweep.toml:ro" "$image" \
         hopsweep submit /sweep.toml --timeout 60) || fail "$mode: submit from the client container failed"
  # 120 s: three containers start and are discovered on a machine shared with other tests.
  for n in 1 2 3; do wait_until 120 stored_by "$id" "w$n-$mode"; done
  [ "$(done_points "$db" "$id")" -lt "$total" ] || fail "$mode: the sweep ended before a worker was killed"
  pm kill "$tag-w1-$mode" >/dev/null
  save_and_remove "$tag-w1-$mode"
  # w2 and w3 held still while w4 and w5 join, so that the newcomers find work left.
  pm kill --signal STOP "$tag-w2-$mode" "$tag-w3-$mode" >/dev/null
  start_worker_container "$mode" "w4-$mode" 14
  start_worker_container "$mode" "w5-$mode" 15
  # Together: the first to ask may take every job left (a worker asks for several at once).
  wait_until 120 newcomers_stored "$id" "$mode"
  pm kill --signal STOP "$tag-w4-$mode" "$tag-w5-$mode" >/dev/null
  local at_kill; at_kill=$(done_points "$db" "$id")
  [ "$at_kill" -lt "$total" ] || fail "$mode: the sweep ended before the coordinator was killed"
  pm kill "$tag-coordinator-1-$mode" >/dev/null
  save_and_remove "$tag-coordinator-1-$mode"
  # Same volume: the dead coordinator's database and its released writer lock.
  start_coordinator_container "$mode" "coordinator-2-$mode"
  for n in 2 3 4 5; do pm kill --signal CONT "$tag-w$n-$mode" >/dev/null; done
  # 180 s: the rest of the sweep after a restart, discovery again, on two shared cores.
  wait_until 180 is_done "$db" "$id"
  running "coordinator-2-$mode" || fail "$mode: the restarted coordinator is not running"
  check_exactly_once "$db" "$id" "$total"
  for n in 1 2 3; do stored_by "$id" "w$n-$mode" || fail "$mode: worker w$n stored nothing"; done
  newcomers_stored "$id" "$mode" || fail "$mode: the workers that joined stored nothing"
  pass "$mode: $total points exactly once after a worker killed at mid-sweep, two joining, the coordinator killed at $at_kill and restarted on its volume"
  checked=$((checked + total))
  save_and_remove "$tag-discovery-$mode" "$tag-coordinator-2-$mode" "$tag-w2-$mode" "$tag-w3-$mode" \
    "$tag-w4-$mode" "$tag-w5-$mode"
}

fleet discovery
fleet secured
echo "containers: ${#CONTAINERS[@]} containers, $checked points, exactly once: yes"
