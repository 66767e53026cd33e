# The CLI over DDS: a clear error when no coordinator answers; then submit, watch, status, list,
# query (streamed, filtered, every format), cancel and an unknown id against real processes.
source "$(dirname "$0")/lib.sh"
if out=$("$HOPSWEEP" status --timeout 2 2>&1); then fail "status succeeded with no coordinator"; fi
echo "$out" | grep -q "^hopsweep: error: no coordinator reachable on DDS domain $HOPSWEEP_DOMAIN within 2" \
  || fail "unreachable coordinator message: $out"
pass "unreachable coordinator is a clear error after a bounded wait"

db="$WORK/results.db"
start_coordinator "$db"
start_worker w1
start_worker w2
id=$("$HOPSWEEP" submit "$HOPSWEEP_SOURCE_DIR/examples/paper-fig3.toml" --timeout 20) || fail "submit failed"
"$HOPSWEEP" watch "$id" --timeout 30 >"$WORK/watch.out" 2>"$WORK/watch.log" || fail "watch failed: $(cat "$WORK/watch.log")"
grep -q "$id done: 204/204 points" "$WORK/watch.out" || fail "watch end: $(cat "$WORK/watch.out")"
pass "submit + watch to completion"

"$HOPSWEEP" status "$id" --json | grep -q '"state":"done"' || fail "status does not show done"
"$HOPSWEEP" list --format csv | grep -q "^$id,paper-fig3,done,204,204,0," || fail "list: $("$HOPSWEEP" list --format csv)"
pass "status and list over DDS"

"$HOPSWEEP" query "$id" --format csv --where "model = 'slip' and h = 0.7" >"$WORK/q.csv" || fail "query failed"
[ "$(($(wc -l <"$WORK/q.csv") - 1))" = 51 ] || fail "filtered query over DDS returned $(($(wc -l <"$WORK/q.csv") - 1)) rows"
"$HOPSWEEP" query "$id" --format json >"$WORK/q.json"
[ "$(grep -c '"idx"' "$WORK/q.json")" = 204 ] || fail "json query rows"
"$HOPSWEEP" query "$id" --db "$db" --format csv --where "model = 'slip' and h = 0.7" >"$WORK/q-db.csv"
cmp -s "$WORK/q.csv" "$WORK/q-db.csv" || fail "query over DDS differs from query --db"
pass "query over DDS equals query --db"

for args in "query no-such-id" "watch no-such-id" "status no-such-id" "cancel no-such-id"; do
  if out=$("$HOPSWEEP" $args --timeout 20 2>&1); then fail "$args succeeded"; fi
  echo "$out" | grep -q "^hopsweep: error: .*no-such-id" || fail "$args: $out"
done
if out=$("$HOPSWEEP" query "$id" --where "ehat <" 2>&1); then fail "bad filter accepted"; fi
echo "$out" | grep -q "^hopsweep: error: bad filter at position 6" || fail "bad filter: $out"
pass "unknown ids and bad filters are clear errors"

write_long_spec "$WORK/big.toml"
big=$("$HOPSWEEP" submit "$WORK/big.toml" --timeout 20)
wait_until 20 at_least "$db" "$big" 1  # the workers are busy with it
out=$("$HOPSWEEP" cancel "$big" --timeout 20 2>&1) || fail "cancel: $out"
echo "$out" | grep -q "cancelled $big" || fail "cancel: $out"
at_cancel=$(done_points "$db" "$big")
[ "$at_cancel" -lt "$LONG_TOTAL" ] || fail "the sweep had finished before the cancel; the test proved nothing"
is_cancelled() { [ "$(sweep_state "$db" "$big")" = cancelled ]; }
wait_until 20 is_cancelled
# The workers hear of the end from the coordinator's progress: each drops its queued job and
# stops its running one at the next point, discarding the samples it had not sent. Each holds
# jobs of the big sweep when it is cancelled (a one-thread worker holds one running and one
# queued while the sweep has jobs left), so each logs one of the two.
for w in w1 w2; do
  wait_until 10 grep -q "of $big: the sweep has ended" "$WORK/$w.log"
done
sleep 1
before=$(done_points "$db" "$big")
sleep 2
[ "$(done_points "$db" "$big")" = "$before" ] || fail "cancelled sweep kept being stored"
# What landed after the cancel was already sent: at most one job per worker. Without the
# workers stopping, their queued jobs (2 per worker) landed too.
[ "$before" -le $((at_cancel + 2 * LONG_JOB)) ] || fail "cancelled sweep: $((before - at_cancel)) points after the cancel"
pass "cancel stops a running sweep"
