# Per-owner quotas, set by the coordinator's operator and checked where a submit enters: a submit
# over a quota is refused with the quota, the count and the limit, and writes nothing; a resend of
# a submit already carried out is still answered with its sweep. No worker runs, so sweeps stay
# running (the state the quotas count). The same submits to a coordinator without the quota flags
# are all accepted: the harm.
source "$(dirname "$0")/lib.sh"
write_big_spec "$WORK/a.toml"   # 40,400 points
sed -e 's/^name = .*/name = "second"/' "$WORK/a.toml" >"$WORK/b.toml"
db="$WORK/results.db"

start_coordinator "$db" --max-running-sweeps 1
first=$("$HOPSWEEP" submit "$WORK/a.toml" --timeout 20) || fail "the first submit was refused"
if "$HOPSWEEP" submit "$WORK/b.toml" --timeout 20 >"$WORK/b.out" 2>&1; then fail "a second running sweep was accepted"; fi
grep -q "quota: this coordinator (unsecured: one owner for all) has 1 running sweep(s), at most 1 allowed (hopsweep-coordinator --max-running-sweeps)" "$WORK/b.out" ||
  fail "unexpected refusal: $(cat "$WORK/b.out")"
[ "$(sql "$db" "SELECT count(*) FROM sweeps")" = 1 ] || fail "the refused submit wrote a sweep"
"$HOPSWEEP" cancel "$first" --timeout 20 >/dev/null || fail "cancel failed"
"$HOPSWEEP" submit "$WORK/b.toml" --timeout 20 >/dev/null || fail "with the first cancelled the second was still refused"
pass "--max-running-sweeps 1: the second running sweep refused, nothing written; accepted once the first ended"
kill "$COORDINATOR_PID"; wait "$COORDINATOR_PID" 2>/dev/null || true

start_coordinator "$WORK/points.db" --max-queued-points 60000
"$HOPSWEEP" submit "$WORK/a.toml" --timeout 20 >/dev/null || fail "40,400 points under 60,000 refused"
if "$HOPSWEEP" submit "$WORK/b.toml" --timeout 20 >"$WORK/points.out" 2>&1; then fail "80,800 queued points accepted"; fi
grep -q "quota: this sweep's 40400 points beside the 40400 still to compute .* exceed the 60000 allowed (hopsweep-coordinator --max-queued-points)" "$WORK/points.out" ||
  fail "unexpected refusal: $(cat "$WORK/points.out")"
[ "$(sql "$WORK/points.db" "SELECT count(*) FROM sweeps")" = 1 ] || fail "the refused submit wrote a sweep"
pass "--max-queued-points 60000: a second 40,400-point sweep refused, nothing written"
kill "$COORDINATOR_PID"; wait "$COORDINATOR_PID" 2>/dev/null || true

# The harm the quotas prevent: the same coordinator without them takes a second, third and
# fourth running sweep from the one owner, 161,600 queued points, far past either limit above.
start_coordinator "$WORK/open.db"
for n in 1 2 3 4; do
  sed -e "s/^name = .*/name = \"flood-$n\"/" "$WORK/a.toml" >"$WORK/flood-$n.toml"
  "$HOPSWEEP" submit "$WORK/flood-$n.toml" --timeout 20 >/dev/null || fail "without quotas submit $n was refused"
done
running=$(sql "$WORK/open.db" "SELECT count(*) FROM sweeps WHERE state = 'running'")
queued=$(sql "$WORK/open.db" "SELECT sum(total) FROM sweeps WHERE state = 'running'")
[ "$running" = 4 ] && [ "$queued" = 161600 ] || fail "without quotas: $running running sweeps, $queued points queued"
pass "without the quota flags one owner queues $running running sweeps, $queued points (the limits above: 1 sweep, 60,000 points)"
