# A sweep with a quarantined job never reads done: it ends `incomplete` everywhere a state shows
# (database, status, list, watch's exit code 3); `hopsweep retry` runs the job again, after a
# coordinator restart too, and the sweep ends done with every point stored once. The poison job
# crashes every worker that starts it (hopsweep_poison_worker).
source "$(dirname "$0")/lib.sh"
# CLI calls wait up to 60 s: while its crashed poison workers' leases run out, a loaded
# coordinator can take longer than 20 s to answer (seen once in CI beside two other tests).
: "${HOPSWEEP_INJECT:?path of hopsweep_inject}"
db="$WORK/results.db"
# 4 theta0 lines of 11 points: 4 jobs of one line each (a small sweep is cut into lines).
printf 'name = "poisoned"\nmodel = "slip"\n[robot]\nh = [0.55, 0.6, 0.65, 0.7]\ntheta0 = { from = 10.0, to = 20.0, step = 1.0 }\n' \
  >"$WORK/spec.toml"
total=44
start_coordinator "$db"; coordinator=$COORDINATOR_PID
id=$("$HOPSWEEP" submit "$WORK/spec.toml" --timeout 60) || fail "submit failed"

# The poison: a worker that aborts whenever it starts job 1 (tests/integration/poison_worker.cc,
# a test program), started again under its id each time it dies, so that each crash is reported
# by the restarted worker from its crash journal: the evidence the coordinator counts (a worker
# merely lost is none). It computes the other jobs.
: "${HOPSWEEP_POISON_WORKER:?path of hopsweep_poison_worker}"
export TMPDIR="$WORK"  # the crash journals: this test's alone
poison=1
declare -A pid_of
start_poison() { "$HOPSWEEP_POISON_WORKER" "$1" "$poison" >>"$WORK/$1.log" 2>&1 & pid_of[$1]=$!; PIDS+=("$!"); }
sweep_field() { "$HOPSWEEP" status "$id" --json --timeout 60 | python3 -c "import json,sys; print(json.load(sys.stdin)$1)"; }
quarantined() { [ "$(sweep_field '["sweeps"][0]["quarantined_jobs"]')" -ge 1 ]; }
# Two of them: a job that crashed a worker is given to another one next.
start_poison p1
start_poison p2
crashes=0
deadline=$((SECONDS + 120))
until quarantined; do
  [ "$SECONDS" -lt "$deadline" ] || fail "the poison job is not quarantined after $crashes crashes in 120 s"
  for w in p1 p2; do
    if ! kill -0 "${pid_of[$w]}" 2>/dev/null; then
      crashes=$((crashes + 1))
      start_poison "$w"
    fi
  done
  sleep 0.3
done
kill -TERM "${pid_of[p1]}" "${pid_of[p2]}"; wait "${pid_of[p1]}" "${pid_of[p2]}" 2>/dev/null || true
grep -q "crashed computing job $poison" "$WORK"/p*.log || fail "no restarted worker reported its crash: $(tail -5 "$WORK/p1.log")"
[ "$(sql "$db" "SELECT job FROM quarantine WHERE sweep_id = '$id'")" = "$poison" ] || fail "another job was quarantined"
pass "a job that crashes every worker that starts it is quarantined ($crashes crashes, each reported by the restarted worker)"

start_worker w1; worker=$WORKER_PID
is_incomplete() { [ "$(sweep_state "$db" "$id")" = incomplete ]; }
wait_until 60 is_incomplete
[ "$(done_points "$db" "$id")" = $((total - 11)) ] || fail "$(done_points "$db" "$id") points stored, expected $((total - 11))"
set +e
"$HOPSWEEP" watch "$id" --timeout 60 >"$WORK/watch.out" 2>"$WORK/watch.log"; code=$?
set -e
[ "$code" = 3 ] || fail "watch of an incomplete sweep exited $code: $(cat "$WORK/watch.out" "$WORK/watch.log")"
grep -q "$id incomplete: $((total - 11))/$total points" "$WORK/watch.out" || fail "watch end: $(cat "$WORK/watch.out")"
"$HOPSWEEP" status "$id" --timeout 60 | grep -q "^$id  *poisoned  *incomplete " || fail "status: $("$HOPSWEEP" status "$id" --timeout 60)"
"$HOPSWEEP" list --format csv --timeout 60 | grep -q "^$id,poisoned,incomplete,$total,$((total - 11))," ||
  fail "list: $("$HOPSWEEP" list --format csv --timeout 60)"
"$HOPSWEEP" list --db "$db" --format csv | grep -q "^$id,poisoned,incomplete," || fail "list --db: $("$HOPSWEEP" list --db "$db" --format csv)"
message=$(sql "$db" "SELECT message FROM sweeps WHERE id = '$id'")
echo "$message" | grep -q "1 job(s) quarantined .*hopsweep retry $id" || fail "message: $message"
pass "the sweep ends incomplete: database, status, list, and watch exits 3 ($message)"

# A restart in between: the retry reads the ended sweep back from the database.
kill -TERM "$coordinator"; wait "$coordinator" || true
start_coordinator "$db"; coordinator=$COORDINATOR_PID
"$HOPSWEEP" retry "$id" --timeout 60 >"$WORK/retry.out" 2>&1 || fail "retry failed: $(cat "$WORK/retry.out")"
grep -q "retrying 1 quarantined job(s) of $id" "$WORK/retry.out" || fail "retry: $(cat "$WORK/retry.out")"
wait_until 60 is_done "$db" "$id"
"$HOPSWEEP" watch "$id" --timeout 60 >"$WORK/watch2.out" 2>"$WORK/watch2.log" ||
  fail "watch of the retried sweep exited $?: $(cat "$WORK/watch2.out" "$WORK/watch2.log")"
grep -q "$id done: $total/$total points" "$WORK/watch2.out" || fail "watch end: $(cat "$WORK/watch2.out")"
check_exactly_once "$db" "$id" "$total"
[ "$(sql "$db" "SELECT count(*) FROM quarantine WHERE sweep_id = '$id'")" = 0 ] || fail "the job is still listed as quarantined"
[ -z "$(sql "$db" "SELECT message FROM sweeps WHERE id = '$id'")" ] || fail "a done sweep keeps a message"
kill -0 "$worker" || fail "the worker died"
pass "retry (after a coordinator restart) completes it: done, watch exits 0, every point stored once"

if out=$("$HOPSWEEP" retry "$id" --timeout 60 2>&1); then fail "a second retry succeeded: $out"; fi
echo "$out" | grep -q "^hopsweep: error: sweep $id has no quarantined job to retry" || fail "second retry: $out"
if out=$("$HOPSWEEP" retry no-such-id --timeout 60 2>&1); then fail "retry of an unknown sweep succeeded"; fi
echo "$out" | grep -q "^hopsweep: error: unknown sweep id no-such-id" || fail "unknown retry: $out"
pass "retry of a sweep with nothing to retry, or of an unknown one, is a clear error"
