# A stability sweep through the distributed path: `hopsweep run` with real worker processes,
# real DDS and a real database, [solver] stability on. The stored apex eigenvalues must be
# those `hopsweep sample` computes in-process, and every stability output reads back:
# optimum ID's stable columns, query on self_stable, the premium heatmap.
source "$(dirname "$0")/lib.sh"
db="$WORK/stability.db"

# 2 stiffnesses x 2 apex heights x 21 angles = 84 points; the Sec. V robot's boundaries
# (18.8 deg at h = 0.57 m, 24.2 deg at 0.70 m, docs/validation.md §9) lie inside 10..30 deg.
cat >"$WORK/stability.toml" <<'TOML'
name = "stability"
model = "slip"
[robot]
m = 10.0
k = [10000.0, 20000.0]
L = 0.5
b = 5.0
h = [0.57, 0.70]
theta0 = { from = 10.0, to = 30.0, step = 1.0 }
[motor]
km = 0.04
ge = 50.0
r = 4.0
[solver]
rtol = 1e-10
stability = true
TOML

"$HOPSWEEP" run "$WORK/stability.toml" --workers 2 --db "$db" >"$WORK/run.out" 2>"$WORK/run.log" ||
  fail "hopsweep run exited $?"
id=$(sql "$db" "SELECT id FROM sweeps")
[ "$(sweep_state "$db" "$id")" = done ] || fail "sweep not done"
check_exactly_once "$db" "$id" 84
computed=$(rows "$db" "SELECT count(*) FROM sample_rows WHERE sweep_id = '$id' AND stability_computed = 1")
[ "$computed" = 84 ] || fail "$computed of 84 stored samples carry an eigenvalue (every one of these gaits has one)"
pass "84 points stored once, $computed with an apex eigenvalue"

# The workers' lambda against the science core's at the same parameters. Both solve the same
# gait to the gait tolerance (the workers warm-started from their neighbours) and integrate the
# same variational equations; their step sequences may differ, so they agree to that
# integration's global error, which 100 x its rtol (1e-8) bounds: 1e-6 (tests/test_tolerances.h,
# kEigenvalueBound). Grid angles are stored in degrees after the radian decoding, a few ulps
# from the spec's values, hence the rounding to pick them (sample gets the stored value).
rows "$db" "SELECT k, h, theta0_deg, apex_eigenvalue FROM sample_rows WHERE sweep_id = '$id'
            AND round(theta0_deg, 9) IN (12, 19, 25, 29) AND stability_computed = 1" >"$WORK/stored.txt"
[ "$(wc -l <"$WORK/stored.txt")" = 16 ] || fail "expected the 16 chosen points, got $(wc -l <"$WORK/stored.txt")"
while IFS='|' read -r k h theta stored; do
  direct=$("$HOPSWEEP" sample --model slip --m 10 --k "$k" --L 0.5 --b 5 --h "$h" --theta0 "$theta" --json |
           python3 -c 'import json, sys; print(json.load(sys.stdin)["apex_eigenvalue"])')
  python3 -c "import sys; sys.exit(not abs($stored - $direct) <= 1e-6)" ||
    fail "k = $k, h = $h, theta0 = $theta: stored lambda $stored, hopsweep sample $direct"
done <"$WORK/stored.txt"
pass "stored apex eigenvalues equal hopsweep sample's to 1e-6 at $(wc -l <"$WORK/stored.txt") points"

# optimum ID: the stable columns after the existing ones, a boundary in every cell, and the
# boundary where the science core finds it, to the grid's resolution: |lambda| - 1 is
# interpolated linearly between 1 deg grid points, and |lambda| is smooth there (its slope
# changes by a few per cent over a degree), so 0.1 deg bounds the interpolation's error.
"$HOPSWEEP" optimum "$id" --db "$db" --format csv >"$WORK/opt.csv" || fail "optimum ID failed"
head -1 "$WORK/opt.csv" | grep -q ",points,theta0_stable_from_deg,theta0_opt_stable_deg,ehat_opt_stable,stable_premium_pct$" ||
  fail "optimum CSV header: $(head -1 "$WORK/opt.csv")"
python3 - "$WORK/opt.csv" "$HOPSWEEP" <<'PY' || fail "stored stability columns (boundary, e_hat, premium) differ from the science core's"
import csv, json, subprocess, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 4, f"{len(rows)} cells"
for r in rows:
    direct = json.loads(subprocess.run([sys.argv[2], "optimum", "--model", "slip", "--m", "10", "--k", r["k"], "--L", "0.5",
                                        "--b", "5", "--h", r["h"], "--json"], capture_output=True, text=True).stdout)
    stored = float(r["theta0_stable_from_deg"])
    assert abs(stored - direct["theta0_stable_from_deg"]) <= 0.1, (r["k"], r["h"], stored, direct["theta0_stable_from_deg"])
    assert float(r["theta0_opt_stable_deg"]) >= stored, r
    # The cheapest stable grid point's e_hat is the science core's at that angle: both solve the
    # same gait and integrate its stance to rtol 1e-10, so they agree to that integral's global
    # error, 100 x rtol relative (seen: ~1e-11).
    at = json.loads(subprocess.run([sys.argv[2], "sample", "--model", "slip", "--m", "10", "--k", r["k"], "--L", "0.5",
                                    "--b", "5", "--h", r["h"], "--theta0", r["theta0_opt_stable_deg"], "--json"],
                                   capture_output=True, text=True).stdout)
    ehat_stable = float(r["ehat_opt_stable"])
    assert abs(ehat_stable - at["ehat"]) <= 1e-8 * at["ehat"], (r["k"], r["h"], ehat_stable, at["ehat"])
    # The stored minimum is the vertex of the parabola through the 1 deg grid's three lowest
    # points; the science core's is the continuous optimum: the parabola's cubic error on a 1 deg
    # grid is below 1e-4 relative (seen: 1e-5 to 4e-5).
    ehat_min = float(r["ehat_min"])
    assert abs(ehat_min - direct["ehat_min"]) <= 1e-4 * direct["ehat_min"], (r["k"], r["h"], ehat_min, direct["ehat_min"])
    # So the premium is the science core's e_hat at the stored stable angle over its e_hat_min:
    # 100 (1 + p) x 1e-4 <= 0.011 percentage points apart (premiums here are below 5 %).
    premium = float(r["stable_premium_pct"])
    expected = 100 * (at["ehat"] / direct["ehat_min"] - 1)
    assert abs(premium - expected) <= 0.011, (r["k"], r["h"], premium, expected)
    print(f"k = {r['k']}, h = {r['h']}: stable from {stored:.3f} deg (science core {direct['theta0_stable_from_deg']:.3f}),"
          f" premium {premium:.4f} % (science core's e_hat there over its minimum: {expected:.4f} %)")
PY
pass "optimum ID has the stable columns, the science core's boundaries within 0.1 deg, its e_hat and premiums"

# query on the stored flag: the rows it returns are exactly the stored self-stable ones.
"$HOPSWEEP" query "$id" --db "$db" --format csv --where "self_stable = 1" >"$WORK/stable.csv" || fail "query failed"
returned=$(($(wc -l <"$WORK/stable.csv") - 1))
expected=$(rows "$db" "SELECT count(*) FROM sample_rows WHERE sweep_id = '$id' AND abs(apex_eigenvalue) < 1")
[ "$returned" -gt 0 ] && [ "$returned" = "$expected" ] || fail "query self_stable = 1 returned $returned rows, expected $expected"
pass "query --where \"self_stable = 1\" returns the $returned self-stable points"

# The premium heatmap over k and h, and the report that includes it.
"$HOPSWEEP" plot "$id" premium --db "$db" --out "$WORK/premium.png" >"$WORK/plot.out" 2>>"$WORK/run.log" ||
  fail "plot premium failed"
[ "$(stat -c %s "$WORK/premium.png")" -gt 5000 ] || fail "premium.png is $(stat -c %s "$WORK/premium.png") bytes"
"$HOPSWEEP" report "$id" --db "$db" --out "$WORK/report" >/dev/null 2>>"$WORK/run.log" || fail "report failed"
grep -q "premium of the cheapest self-stable gait" "$WORK/report/index.html" || fail "the report has no premium figure"
pass "plot premium and the report's premium figure"

# The adaptive mode with [optimize] stable = true: each cell's search also locates its stable
# set, and its extra samples near |lambda| = 1 are stored with its others; the stored optimum's
# stable columns are those of the single-robot `optimum`. Both locate the boundary with the same
# root finder to 1e-6 deg (the stored value interpolates between its two bracketing samples,
# closer than that), so 1e-4 deg is a wide margin that a coarse scan-only estimate (7.5 deg
# steps) would still miss by degrees.
cat >"$WORK/adaptive.toml" <<'TOML'
name = "adaptive-stable"
model = "full"
[robot]
m = 10.0
k = 10000.0
h = [0.57, 0.70]
theta0 = "optimize"
[optimize]
stable = true
TOML
"$HOPSWEEP" run "$WORK/adaptive.toml" --workers 2 --db "$WORK/adaptive.db" >"$WORK/run-adaptive.out" 2>>"$WORK/run.log" ||
  fail "adaptive stable run exited $?"
aid=$(sql "$WORK/adaptive.db" "SELECT id FROM sweeps")
"$HOPSWEEP" optimum "$aid" --db "$WORK/adaptive.db" --format csv >"$WORK/adaptive-opt.csv" || fail "optimum of the adaptive sweep"
for h in 0.57 0.7; do
  stored=$(awk -F, -v h="$h" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
                              $col["h"] == h { print $col["theta0_stable_from_deg"] }' "$WORK/adaptive-opt.csv")
  direct=$("$HOPSWEEP" optimum --model full --h "$h" --json | sed -E 's/.*"theta0_stable_from_deg":([^,]*).*/\1/')
  [ -n "$stored" ] || fail "h = $h: the adaptive sweep stored no stability boundary"
  awk -v a="$stored" -v b="$direct" 'BEGIN { d = a - b; exit !(d < 1e-4 && d > -1e-4) }' ||
    fail "h = $h: adaptive stable-from $stored deg vs science core $direct deg"
done
pass "adaptive sweep with [optimize] stable: each cell's stability boundary as the science core finds it"
