# Malformed and wrong-version messages on every hopsweep topic: ignored and counted, answered
# with an error where a reply is due, and no process dies.
source "$(dirname "$0")/lib.sh"
db="$WORK/results.db"
start_coordinator "$db"; coordinator=$COORDINATOR_PID

# A stranger's well-formed result for point 0, at its exact grid angle, sent before any worker
# holds the job: only the holder check stands between it and the store. The stored point 0 must
# be the worker's, i.e. what `hopsweep sample` computes at its parameters.
printf 'name = "forged"\nmodel = "slip"\n[robot]\nh = 0.65\ntheta0 = { from = 10.0, to = 20.0, step = 1.0 }\n' >"$WORK/forged.toml"
forged=$("$HOPSWEEP" submit "$WORK/forged.toml" --timeout 20) || fail "submit failed"
"$HOPSWEEP_INJECT" forge-point0 "$forged" "$WORK/forged.toml" >"$WORK/forge.out" 2>&1 || fail "forge failed: $(cat "$WORK/forge.out")"
start_worker w1; worker=$WORKER_PID
wait_until 60 is_done "$db" "$forged"
check_exactly_once "$db" "$forged" 11
IFS='|' read -r m k L b h theta stored < <(rows "$db" "SELECT m, k, L, b, h, theta0_deg, ehat FROM sample_rows
                                                       WHERE sweep_id = '$forged' AND idx = 0")
direct=$("$HOPSWEEP" sample --model slip --m "$m" --k "$k" --L "$L" --b "$b" --h "$h" --theta0 "$theta" --json |
         python3 -c 'import json, sys; print(json.load(sys.stdin)["ehat"])')
# Both solve the same gait to the gait solver's tolerance (the worker's line starts cold at point
# 0 as sample does), so they agree far inside 1e-6 relative; the forgery's e_hat is 1.0.
python3 -c "import sys; sys.exit(not abs($stored - $direct) <= 1e-6 * abs($direct))" ||
  fail "point 0 stored with e_hat $stored, hopsweep sample computes $direct: the forged result replaced it"
[ "$(status_counter "$(coordinator_status)" not_holder)" -ge 1 ] || fail "the forged result was not counted as not_holder"
pass "a stranger's result for point 0 was refused: stored e_hat $stored = hopsweep sample's $direct"

id=$("$HOPSWEEP" submit "$HOPSWEEP_SOURCE_DIR/examples/paper-fig6.toml" --timeout 20) || fail "submit failed"
"$HOPSWEEP_INJECT" coordinator "$id" >"$WORK/inject.out" 2>&1 || fail "injector failed: $(cat "$WORK/inject.out")"
grep -q "reply r1 ok=0 error=unknown command 'frobnicate'" "$WORK/inject.out" || fail "no error reply to a bad command"
grep -q "reply r2 ok=0 error=.*(syntax)" "$WORK/inject.out" || fail "no error reply to a bad spec"
grep -q "reply r3 ok=0 error=bad filter" "$WORK/inject.out" || fail "no error reply to a bad filter"
pass "bad control requests get error replies"

wait_until 60 is_done "$db" "$id"
check_exactly_once "$db" "$id" 202
kill -0 "$coordinator" || fail "the coordinator died"
kill -0 "$worker" || fail "the worker died"
pass "sweep completed; coordinator and worker alive"

status=$(coordinator_status)
echo "$status" | grep -q '"wrong_version":[1-9]' || fail "wrong-version messages not counted: $status"
echo "$status" | grep -q '"malformed":[1-9]' || fail "malformed messages not counted: $status"
echo "$status" | grep -q '"stale":[1-9]' || fail "results for unknown sweeps not counted: $status"
[ "$(rows "$db" "SELECT count(*) FROM sample_rows WHERE status NOT IN ('ok','motor_saturates','falls','no_periodic_gait','integrator_failed')")" = 0 ] \
  || fail "a malformed sample was stored"
pass "malformed messages ignored and counted: $(echo "$status" | grep -o '"ignored_messages":{[^}]*}')"

# Bad assignments to the worker: a wrong protocol version and an empty range, both carrying a
# valid spec of a sweep the coordinator does not know, one whose spec is not TOML, and one
# well-formed but from a participant that is not the coordinator w1 serves (the injector). Had
# the worker computed any, its results would reach the coordinator as results of an unknown
# sweep ("stale"). The worker logs its count of ignored messages when it stops: those four.
# First the coordinator idles longer than it announces a finished sweep (5 s) and than a bound
# worker waits before it takes another's assignments (1.5 s, worker_core.h): idle is not gone,
# so its heartbeat keeps w1 bound (without it, w1 computes the forged assignment below).
sleep 7
status=$(coordinator_status)
stale_before=$(status_counter "$status" stale)
malformed_before=$(status_counter "$status" malformed)
printf 'name = "small"\nmodel = "slip"\n[robot]\nh = 0.6\ntheta0 = { from = 10.0, to = 20.0, step = 1.0 }\n' >"$WORK/small.toml"
"$HOPSWEEP_INJECT" worker w1 "$WORK/small.toml" >>"$WORK/inject.out" 2>&1 || fail "worker injector failed"
"$HOPSWEEP_INJECT" assign w1 "$WORK/small.toml" forged-valid >>"$WORK/inject.out" 2>&1 || fail "assign injector failed"
# A real sweep afterwards flushes the path: its results reach the coordinator behind any batch
# the worker had computed for a forged assignment.
after=$("$HOPSWEEP" submit "$WORK/small.toml" --timeout 20) || fail "submit after the bad assignments failed"
wait_until 60 is_done "$db" "$after"
check_exactly_once "$db" "$after" 11
kill -0 "$worker" || fail "the worker died"
status=$(coordinator_status)
[ "$(status_counter "$status" stale)" = "$stale_before" ] || fail "the worker computed a bad or forged assignment: $status"
[ "$(status_counter "$status" malformed)" = "$malformed_before" ] || fail "the worker sent malformed results: $status"
grep -q "skipped job 0 of garbage" "$WORK/w1.log" && fail "the worker parsed a stranger's spec"
pass "bad and forged assignments computed nothing; the worker completes a real sweep"

kill -TERM "$worker"
wait_until 20 grep -q "w1: stopped; " "$WORK/w1.log"
grep -q "w1: stopped; 4 message(s) ignored" "$WORK/w1.log" || fail "the worker did not count the 4 bad assignments: $(grep stopped "$WORK/w1.log")"
pass "the worker counted exactly the 4 bad assignments as ignored"

# What protected w1 is that it serves one coordinator: a fresh worker that has not yet been
# assigned work binds to whoever assigns first, so the same forged assignment is computed and
# its results reach the coordinator as stale (docs/security.md: why roles need DDS-Security).
start_worker w3
"$HOPSWEEP_INJECT" assign w3 "$WORK/small.toml" forged-fresh >>"$WORK/inject.out" 2>&1 || fail "assign injector failed"
stale_moved() { [ "$(status_counter "$(coordinator_status)" stale)" -gt "$stale_before" ]; }
wait_until 30 stale_moved
pass "an unbound worker computes a forged assignment: the binding is what refused it"
