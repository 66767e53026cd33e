# [verify] against a worker that lies (docs/security.md, "Workers that lie"): one of three
# single-thread workers changes one output of each result batch by a relative 1e-9 (a plausible
# number no range check catches; tests/integration/poison_worker.cc --lie). With
# `[verify] fraction = 1` every job is computed twice by different workers and compared bit for
# bit: each job the liar touched is caught, both copies discarded, a third worker computes it,
# and the stored sweep equals an honest run exactly. The same run without [verify] stores the
# lie (the harm). `hopsweep invalidate --worker` then keeps a later sweep from reusing the liar's
# points. ~35 s on an idle machine.
source "$(dirname "$0")/lib.sh"
: "${HOPSWEEP_POISON_WORKER:?path of hopsweep_poison_worker}"
# 8 theta0 lines of 51 points: 8 jobs of one line each (fewer lines than the 16 jobs a sweep is
# cut into at least), so each of the three workers computes a few.
cat >"$WORK/plain.toml" <<'TOML'
name = "verify-test"
model = "slip"
[robot]
m = [8.0, 12.0]
k = [9000.0, 11000.0]
L = 0.5
h = [0.55, 0.65]
theta0 = { from = 5.0, to = 30.0, step = 0.5 }
[solver]
rtol = 1e-9
TOML
{ cat "$WORK/plain.toml"; printf '[verify]\nfraction = 1.0\n'; } >"$WORK/verified.toml"
total=408

# Every stored point's parameters and outputs, by idx, without the provenance columns (who
# computed it, when, how fast): what must be equal bit for bit (export prints numbers exactly).
values() {
  "$HOPSWEEP" export "$2" --db "$1" --format csv | python3 -c '
import csv, sys
rows = list(csv.reader(sys.stdin))
head = rows[0]
keep = [i for i, c in enumerate(head) if c not in ("worker_id", "host", "build_version", "model_version", "wall_time_us", "created_at")]
for r in rows[1:]:
    print(",".join(r[i] for i in keep))'
}
# differing FILE_A FILE_B: rows of A not in B.
differing() { comm -23 <(sort "$1") <(sort "$2") | wc -l; }

echo "reference run at ${SECONDS} s"
"$HOPSWEEP" run "$WORK/plain.toml" --workers 2 --db "$WORK/honest.db" --domain $((HOPSWEEP_DOMAIN + 1)) \
  >/dev/null 2>"$WORK/honest.log" || fail "the honest reference run failed"
values "$WORK/honest.db" "$(sql "$WORK/honest.db" "SELECT id FROM sweeps")" >"$WORK/honest.csv"
[ "$(wc -l <"$WORK/honest.csv")" = "$total" ] || fail "the reference run stored $(wc -l <"$WORK/honest.csv") points"

# run_with_liar DB SPEC -> sets SWEEP: one coordinator, the liar and two honest workers, until done.
run_with_liar() {
  start_coordinator "$1"
  "$HOPSWEEP_POISON_WORKER" liar --lie >>"$WORK/liar.log" 2>&1 &
  liar_pid=$!
  PIDS+=("$liar_pid")
  start_worker honest1; h1=$WORKER_PID
  start_worker honest2; h2=$WORKER_PID
  # All three asking before the submit, so each gets jobs at once: the sweep takes well under a
  # second, and a liar still being discovered would compute nothing (the harm run would show none).
  wait_until 30 eval '[ "$(status_counter "$(coordinator_status)" workers_alive)" = 3 ]'
  SWEEP=$("$HOPSWEEP" submit "$2" --timeout 20) || fail "submit failed"
  local started=$SECONDS
  wait_until 60 is_done "$1" "$SWEEP"
  echo "$2: done in $((SECONDS - started)) s"
  STATUS=$(coordinator_status) || fail "status"
  # Workers first: a worker stopping with no coordinator to publish to waits for one.
  kill "$liar_pid" "$h1" "$h2"
  wait "$liar_pid" "$h1" "$h2" 2>/dev/null || true
  kill "$COORDINATOR_PID"
  wait "$COORDINATOR_PID" 2>/dev/null || true
}

echo "verified run at ${SECONDS} s"
run_with_liar "$WORK/verified.db" "$WORK/verified.toml"
mismatches=$(status_counter "$STATUS" verify_mismatches)
verified=$(status_counter "$STATUS" verified_jobs)
jobs=$(sql "$WORK/verified.db" "SELECT count(*) FROM verifications WHERE sweep_id = '$SWEEP'")
echo "verified: $verified jobs matched, $mismatches mismatched, $jobs rows"
[ "$mismatches" -gt 0 ] || fail "no mismatch found: did the liar compute nothing?"
[ "$(sql "$WORK/verified.db" "SELECT count(*) FROM verifications WHERE outcome = 'mismatch'
      AND NOT (stored_by = 'liar' OR checked_by = 'liar')")" = 0 ] || fail "a mismatch that does not name the liar"
[ "$(points_from "$WORK/verified.db" "$SWEEP" liar)" = 0 ] || fail "the liar's points are stored"
check_exactly_once "$WORK/verified.db" "$SWEEP" "$total"
values "$WORK/verified.db" "$SWEEP" >"$WORK/verified.csv"
[ "$(differing "$WORK/verified.csv" "$WORK/honest.csv")" = 0 ] || fail "the verified sweep's values differ from the honest run"
pass "verification caught the liar in $mismatches job(s), recomputed them elsewhere: the stored sweep equals the honest run bit for bit"

# The harm: the same liar, no [verify].
run_with_liar "$WORK/plain.db" "$WORK/plain.toml"
lied=$(points_from "$WORK/plain.db" "$SWEEP" liar)
values "$WORK/plain.db" "$SWEEP" >"$WORK/plain.csv"
wrong=$(differing "$WORK/plain.csv" "$WORK/honest.csv")
echo "without verification: $lied points from the liar stored, $wrong differ from the honest run"
[ "$lied" -gt 0 ] && [ "$wrong" -gt 0 ] || fail "without verification the lie was not stored ($lied, $wrong): the test shows nothing"
[ "$(status_counter "$STATUS" verify_samples)" = 0 ] || fail "verification ran without [verify]"
pass "without [verify] the lie is stored: $wrong point(s) differ from the honest run"

# After the fact: the liar's points are reused by no later sweep.
"$HOPSWEEP" invalidate --worker liar --db "$WORK/plain.db" >"$WORK/invalidate.out" || fail "invalidate failed"
grep -q "worker liar: $lied stored point(s) are now excluded from reuse" "$WORK/invalidate.out" ||
  fail "unexpected: $(cat "$WORK/invalidate.out")"
start_coordinator "$WORK/plain.db"
start_worker honest1
again=$("$HOPSWEEP" submit "$WORK/plain.toml" --timeout 20) || fail "submit failed"
wait_until 60 is_done "$WORK/plain.db" "$again"
linked_lies=$(sql "$WORK/plain.db" "SELECT count(*) FROM links l JOIN blocks b ON b.id = l.block
                  JOIN provenance p ON p.id = b.provenance WHERE l.sweep_id = '$again' AND p.worker_id = 'liar'")
[ "$linked_lies" = 0 ] || fail "$linked_lies of the liar's points were reused after invalidate"
[ "$(sql "$WORK/plain.db" "SELECT count(*) FROM links WHERE sweep_id = '$again'")" -gt 0 ] || fail "nothing reused at all: the test shows nothing"
values "$WORK/plain.db" "$again" >"$WORK/again.csv"
[ "$(differing "$WORK/again.csv" "$WORK/honest.csv")" = 0 ] || fail "the sweep after invalidate differs from the honest run"
pass "after invalidate: the liar's $lied points were computed again, the honest workers' reused; the sweep equals the honest run"
