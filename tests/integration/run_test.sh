# hopsweep run: the README's main job end to end, with real worker processes, real DDS and a
# real database: every point stored once, nothing left running, results readable afterwards.
source "$(dirname "$0")/lib.sh"
spec="$HOPSWEEP_SOURCE_DIR/examples/paper-fig3.toml"
db="$WORK/run.db"

"$HOPSWEEP" run "$spec" --workers 2 --db "$db" >"$WORK/run.out" 2>"$WORK/run.log" &
first_run=$!
wait "$first_run" || fail "hopsweep run exited $?"
id=$(sql "$db" "SELECT id FROM sweeps")
[ "$(sweep_state "$db" "$id")" = done ] || fail "sweep not done"
check_exactly_once "$db" "$id" 204
grep -q "204 of 204 stored" "$WORK/run.out" || fail "summary does not report 204 of 204"
pass "204 points stored exactly once"

# No process of the run is left behind (its workers are named after its pid; other tests may
# run their own at the same time).
! pgrep -f "hopsweep-worker.*--id local-$first_run-" >/dev/null || fail "a worker process outlived hopsweep run"
pass "no process left behind"

# Provenance on every sample.
missing=$(rows "$db" "SELECT count(*) FROM sample_rows WHERE worker_id IS NULL OR worker_id = '' OR build_version = '' OR wall_time_us <= 0")
[ "$missing" = 0 ] || fail "$missing samples without provenance"
pass "provenance stored"

# The database is read directly afterwards, with no coordinator running.
"$HOPSWEEP" query "$id" --db "$db" --format csv --where "model = 'full' and h = 0.57" >"$WORK/q.csv"
head -1 "$WORK/q.csv" | grep -q "^idx,model,touchdown,m,k,L,h,theta0_deg," || fail "CSV header: $(head -1 "$WORK/q.csv")"
head -1 "$WORK/q.csv" | grep -q ",status,message,xdot0,stance_time,flight_time,x_s,x_f," || fail "CSV outputs header"
[ "$(($(wc -l <"$WORK/q.csv") - 1))" = 51 ] || fail "filtered query returned $(($(wc -l <"$WORK/q.csv") - 1)) rows, expected 51"
"$HOPSWEEP" list --db "$db" --format json | grep -q "\"id\":\"$id\"" || fail "list --db does not show the sweep"
pass "query and list read the database directly"

# Running the same spec again reuses every stored point instead of recomputing it.
"$HOPSWEEP" run "$spec" --workers 1 --db "$db" >"$WORK/run2.out" 2>>"$WORK/run.log" || fail "second run exited $?"
grep -q "204 reused" "$WORK/run2.out" || fail "second run did not reuse the points: $(cat "$WORK/run2.out")"
[ "$(sql "$db" "SELECT sum(rows) FROM blocks")" = 204 ] || fail "samples were recomputed"
pass "a repeated sweep reuses stored points"

# Analysis reads the same database: per-cell optima against the formulas, and a global factor.
"$HOPSWEEP" errors "$id" --db "$db" --format csv >"$WORK/errors.csv" || fail "errors failed"
header=$(head -1 "$WORK/errors.csv")
for column in model m k L h theta0_opt_deg ehat_min s_prefactor_free s_eq41 s_consistent s_fitted; do
  echo ",$header," | grep -q ",$column," || fail "errors CSV lacks column $column: $header"
done
[ "$(($(wc -l <"$WORK/errors.csv") - 1))" = 4 ] || fail "expected 4 cells (2 models x 2 heights)"
fit=$("$HOPSWEEP" fit "$id" --db "$db" --model global --json) || fail "fit failed"
echo "$fit" | grep -q '"c":1\.[12]' || fail "global factor out of the expected 1.1-1.3: $fit"
echo "$fit" | grep -q '"c_stderr":' || fail "no standard error: $fit"
pass "errors table and global fit from the stored sweep: $(echo "$fit" | grep -o '"c":[0-9.]*')"

# An adaptive sweep (theta0 = "optimize"): one job per cell, the optimum searched by the workers;
# it must agree with the science core's own search to the spec's tolerance.
cat >"$WORK/adaptive.toml" <<'TOML'
name = "adaptive"
model = "full"
[robot]
h = [0.57, 0.70]
theta0 = "optimize"
[optimize]
tol = 0.01
TOML
"$HOPSWEEP" run "$WORK/adaptive.toml" --workers 2 --db "$db" >"$WORK/run3.out" 2>>"$WORK/run.log" || fail "adaptive run exited $?"
aid=$(sql "$db" "SELECT id FROM sweeps WHERE name = 'adaptive'")
check_exactly_once "$db" "$aid" 2
evaluations=$(sql "$db" "SELECT sum(evaluations) FROM searches WHERE sweep_id = '$aid'")
[ "$evaluations" -ge 10 ] || fail "only $evaluations search samples stored"
"$HOPSWEEP" optimum "$aid" --db "$db" --format csv >"$WORK/opt.csv" || fail "optimum ID failed"
for h in 0.57 0.7; do
  stored=$(awk -F, -v h="$h" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
                              $col["h"] == h { print $col["theta0_opt_deg"] }' "$WORK/opt.csv")
  direct=$("$HOPSWEEP" optimum --model full --h "$h" --json | sed -E 's/.*"theta0_opt_deg":([^,]*).*/\1/')
  # 0.01 deg: the spec's tolerance (the direct search is far tighter, ~1e-6 deg).
  awk -v a="$stored" -v b="$direct" 'BEGIN { d = a - b; exit !(d < 0.01 && d > -0.01) }' ||
    fail "h = $h: adaptive optimum $stored deg vs science core $direct deg"
done
grep -q ",adaptive," "$WORK/opt.csv" || fail "optimum ID does not say the cells were searched"
pass "adaptive sweep: optima within 0.01 deg of the science core, $evaluations search samples stored"

# A run whose sweep is cancelled from another shell ends at once, says so (exit 3) and leaves
# no process behind; before, it waited for a sweep that no longer reported progress.
write_long_spec "$WORK/big.toml"
"$HOPSWEEP" run "$WORK/big.toml" --workers 1 --db "$WORK/cancel.db" --domain "$HOPSWEEP_DOMAIN" \
  >"$WORK/run4.out" 2>>"$WORK/run.log" &
run=$!
PIDS+=("$run")
has_points() { [ "$(sql "$WORK/cancel.db" "SELECT coalesce(sum(points), 0) FROM blocks" 2>/dev/null || echo 0)" -gt 0 ]; }
wait_until 30 has_points
bid=$(sql "$WORK/cancel.db" "SELECT id FROM sweeps")
"$HOPSWEEP" cancel "$bid" --timeout 20 | grep -q "cancelled $bid" || fail "cancel of a hopsweep run's sweep"
code=0
wait "$run" || code=$?
[ "$code" = 3 ] || fail "hopsweep run of a cancelled sweep exited $code, expected 3"
grep -q "^state      cancelled" "$WORK/run4.out" || fail "summary: $(cat "$WORK/run4.out")"
! pgrep -f "hopsweep-worker.*--id local-$run-" >/dev/null || fail "a worker outlived the cancelled run"
pass "a run cancelled from another shell ends with exit 3 and nothing left running"

# run --secure: the run's processes authenticate with identities made for it alone, which are
# deleted afterwards; the user's own $HOPSWEEP_IDENTITY (here a folder that does not exist) is
# not the run's, so it cannot break it. The same run on a private TMPDIR so that its identity
# folder can be looked for.
mkdir -p "$WORK/tmp"
HOPSWEEP_IDENTITY="$WORK/no-such-identity" TMPDIR="$WORK/tmp" \
  "$HOPSWEEP" run "$spec" --secure --workers 2 --db "$WORK/secure.db" >"$WORK/run5.out" 2>>"$WORK/run.log" ||
  fail "hopsweep run --secure exited $?"
sid=$(sql "$WORK/secure.db" "SELECT id FROM sweeps")
check_exactly_once "$WORK/secure.db" "$sid" 204
[ -z "$(ls -A "$WORK/tmp")" ] || fail "run --secure left $(ls "$WORK/tmp") behind"
pass "run --secure: 204 points once, its throw-away identities deleted"

# export: every point of the sweep, streamed, each number the exact stored double (checked
# against the same rows read through the SQLite extension by Python's own sqlite3).
"$HOPSWEEP" export "$id" --db "$db" --out "$WORK/export.csv" || fail "export to CSV exited $?"
"$HOPSWEEP" export "$id" --db "$db" --format jsonl --where "h = 0.57" >"$WORK/export.jsonl" || fail "export jsonl exited $?"
[ "$(($(wc -l <"$WORK/export.csv") - 1))" = 204 ] || fail "export wrote $(($(wc -l <"$WORK/export.csv") - 1)) rows, expected 204"
/usr/bin/python3 - "$db" "$HOPSWEEP_SQLITE_EXTENSION" "$id" "$WORK/export.csv" "$WORK/export.jsonl" <<'PY' || fail "export does not match the stored values"
import csv, json, sqlite3, sys
db, ext, sweep, csv_path, jsonl_path = sys.argv[1:]
con = sqlite3.connect(db)
con.enable_load_extension(True)
con.load_extension(ext)
stored = {r[0]: r[1:] for r in con.execute(
    "SELECT idx, ehat, xdot0, b_tot FROM sample_rows WHERE sweep_id = ? ORDER BY idx", (sweep,))}
rows = list(csv.DictReader(open(csv_path)))
assert len(rows) == len(stored), (len(rows), len(stored))
for r in rows:
    want = stored[int(r["idx"])]
    got = tuple(float(r[c]) if r[c] != "" else None for c in ("ehat", "xdot0", "b_tot"))
    assert got == want, (r["idx"], got, want)  # equality of doubles: exact, not close
lines = [json.loads(l) for l in open(jsonl_path)]
assert lines and all(l["h"] == 0.57 for l in lines), "jsonl filter"
assert all(isinstance(l["idx"], int) for l in lines)
for l in lines:
    assert (l["ehat"], l["xdot0"], l["b_tot"]) == stored[l["idx"]], l["idx"]
print(len(rows), len(lines))
PY
pass "export: CSV and JSON lines read back bit for bit equal to the stored doubles"
