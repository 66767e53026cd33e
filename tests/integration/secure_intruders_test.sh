# Intruders on a secured domain across three simulated hosts (tests/integration/netns_lib.sh):
# host A runs the coordinator, host B a worker (started last), host C the intruders. One
# intruder has no identity, one an identity from another CA (a real `hopsweep certs` CA that is
# not this domain's). Each listens on every topic, submits, cancels and forges results, and
# asks `hopsweep status`: it discovers nothing, finds no coordinator, stores nothing. A viewer
# of the real CA on the same host, listening the same way, does discover the coordinator and
# hear its progress (the listening check can fail), and the sweep then completes untouched.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/secure_lib.sh"
source "$(dirname "$0")/netns_lib.sh"
three_hosts
peer_profiles

ca="$WORK/ca" other="$WORK/other-ca"
"$HOPSWEEP" certs init "$ca" >/dev/null
"$HOPSWEEP" certs init "$other" >/dev/null
issue "$ca" coordinator coordinator-a
issue "$ca" worker worker-b
issue "$ca" client alice
issue "$ca" viewer val
# Same layout, signed by the other CA, and allowed everything by it (so each attempt below is
# made, not refused by mallory's own permissions).
allow_all "$other" mallory client
export HOPSWEEP_INJECT_WAIT_S=4

db="$WORK/results.db"
ip netns exec "$A" "$HOPSWEEP_COORDINATOR" --db "$db" --dds-profile "$WORK/host1.xml" \
  --identity "$ca/coordinator-a" >"$WORK/coordinator.log" 2>&1 &
PIDS+=($!)
write_big_spec "$WORK/spec.toml"
id=$(ip netns exec "$A" env HOPSWEEP_IDENTITY="$ca/alice" "$HOPSWEEP" submit "$WORK/spec.toml" \
       --dds-profile "$WORK/host1.xml" --timeout 30) || fail "alice's submit failed"
pass "alice submitted $id; no worker yet, so it stays running with nothing stored"

# on_c WHO COMMAND...: COMMAND on host C as WHO (none | mallory | val).
on_c() {
  local who=$1; shift
  case $who in
    none) ip netns exec "$C" env -u HOPSWEEP_IDENTITY HOPSWEEP_DDS_PROFILE="$WORK/host3.xml" "$@" ;;
    mallory) ip netns exec "$C" env HOPSWEEP_IDENTITY="$other/mallory" HOPSWEEP_DDS_PROFILE="$WORK/host3.xml" "$@" ;;
    val) ip netns exec "$C" env HOPSWEEP_IDENTITY="$ca/val" HOPSWEEP_DDS_PROFILE="$WORK/host3.xml" "$@" ;;
  esac
}

# Both intruders at once (each attempt waits out its own timeout): first listening, then the
# rest (the listener would hear an unsecured intruder's own forged results).
attempts=()
for who in none mallory; do on_c "$who" "$HOPSWEEP_INJECT" listen 4 >"$WORK/$who-listen.out" 2>&1 & attempts+=($!); done
PIDS+=("${attempts[@]}")
wait "${attempts[@]}" || true
attempts=()
for who in none mallory; do
  on_c "$who" "$HOPSWEEP" status --timeout 4 >"$WORK/$who-status.out" 2>&1 & attempts+=($!)
  on_c "$who" "$HOPSWEEP_INJECT" submit "$WORK/spec.toml" >"$WORK/$who-submit.out" 2>&1 & attempts+=($!)
  on_c "$who" "$HOPSWEEP_INJECT" cancel "$id" >"$WORK/$who-cancel.out" 2>&1 & attempts+=($!)
  on_c "$who" "$HOPSWEEP_INJECT" results "$id" >"$WORK/$who-results.out" 2>&1 & attempts+=($!)
done
PIDS+=("${attempts[@]}")
wait "${attempts[@]}" || true
for who in none mallory; do
  grep -q "listen: 6 endpoints, matched 0, samples 0" "$WORK/$who-listen.out" || fail "$who discovered something: $(cat "$WORK/$who-listen.out")"
  grep -q "no coordinator reachable" "$WORK/$who-status.out" || fail "$who's status found a coordinator: $(cat "$WORK/$who-status.out")"
  grep -q "^reply" "$WORK/$who-submit.out" && fail "$who's submit was answered: $(cat "$WORK/$who-submit.out")"
  grep -q "cancel: no coordinator matched" "$WORK/$who-cancel.out" || fail "$who's cancel matched: $(cat "$WORK/$who-cancel.out")"
  grep -q "results: no reader matched" "$WORK/$who-results.out" || fail "$who's results matched: $(cat "$WORK/$who-results.out")"
done
[ "$(sql "$db" "SELECT count(*) FROM sweeps")" = 1 ] || fail "an intruder created a sweep"
[ "$(sweep_state "$db" "$id")" = running ] || fail "an intruder changed $id: $(sweep_state "$db" "$id")"
[ "$(sql "$db" "SELECT count(*) FROM blocks")" = 0 ] || fail "an intruder stored samples"
pass "no identity, and an identity of another CA: matched nothing, heard nothing, found no coordinator, stored nothing"

on_c val "$HOPSWEEP_INJECT" listen 4 >"$WORK/val-listen.out" 2>&1 || fail "the viewer's listener failed"
read -r matched samples < <(sed -n 's/^listen: [0-9]* endpoints, matched \([0-9]*\), samples \([0-9]*\)$/\1 \2/p' "$WORK/val-listen.out")
[ "${matched:-0}" -ge 2 ] && [ "${samples:-0}" -ge 1 ] || fail "a real viewer on host C heard nothing: $(cat "$WORK/val-listen.out")"
on_c val "$HOPSWEEP" status --timeout 20 >"$WORK/val-status.out" 2>&1 || fail "a real viewer's status failed: $(cat "$WORK/val-status.out")"
grep -q "$id" "$WORK/val-status.out" || fail "a real viewer's status does not show $id"
pass "a viewer of this domain's CA on host C matched $matched endpoints and heard $samples progress messages"

ip netns exec "$B" "$HOPSWEEP_WORKER" --threads 1 --id worker-b --dds-profile "$WORK/host2.xml" \
  --identity "$ca/worker-b" >"$WORK/worker-b.log" 2>&1 &
PIDS+=($!)
wait_until 90 is_done "$db" "$id"
check_exactly_once "$db" "$id" "$BIG_TOTAL"
pass "the sweep completed with worker-b, every point once"
