# `hopsweep export --format netcdf`: the paper's Fig. 3 sweep (model x h x theta0) and Table 1
# (a [[rows]] spec: a `cell` dimension with m and k as its coordinates) written as CF NetCDF-4,
# read back with Debian's xarray and compared point by point with `hopsweep query`; the same
# optimum per model and height computed in xarray and in pandas through the SQLite extension;
# a sweep with nothing stored yet exports as fill values only. Refusals: no --out, a --where.
source "$(dirname "$0")/lib.sh"
check() { /usr/bin/python3 "$HOPSWEEP_SOURCE_DIR/tests/integration/netcdf_check.py" "$@"; }
db="$WORK/results.db"
for example in paper-fig3 paper-table1; do
  "$HOPSWEEP" run "$HOPSWEEP_SOURCE_DIR/examples/$example.toml" --workers 2 --db "$db" >"$WORK/run-$example.log" 2>&1 ||
    fail "$example did not run: $(tail -5 "$WORK/run-$example.log")"
  id=$(sql "$db" "SELECT id FROM sweeps WHERE name = '$example'")
  "$HOPSWEEP" export "$id" --db "$db" --format netcdf --out "$WORK/$example.nc" >"$WORK/export-$example.out" ||
    fail "$example: export failed"
  total=$(sql "$db" "SELECT total FROM sweeps WHERE id = '$id'")
  grep -q "$total grid points, $total stored" "$WORK/export-$example.out" || fail "$example: $(cat "$WORK/export-$example.out")"
  # export csv: the exact text of every stored double (query rounds for reading)
  "$HOPSWEEP" export "$id" --db "$db" --format csv >"$WORK/$example.csv"
  check "$WORK/$example.nc" "$db" "$HOPSWEEP_SQLITE_EXTENSION" "$WORK/$example.csv" "$id" >"$WORK/check-$example.out" 2>&1 ||
    fail "$example: $(cat "$WORK/check-$example.out")"
  pass "$example: $(head -1 "$WORK/check-$example.out")"
done
grep -q "optimum full h=0.57" "$WORK/check-paper-fig3.out" || fail "no optimum compared: $(cat "$WORK/check-paper-fig3.out")"
pass "$(grep "optimum full h=0.57" "$WORK/check-paper-fig3.out")"

if "$HOPSWEEP" export "$id" --db "$db" --format netcdf >"$WORK/no-out.out" 2>&1; then fail "netcdf without --out was taken"; fi
grep -q "out" "$WORK/no-out.out" || fail "unclear refusal: $(cat "$WORK/no-out.out")"
if "$HOPSWEEP" export "$id" --db "$db" --format netcdf --out "$WORK/x.nc" --where "m = 5" >"$WORK/where.out" 2>&1; then
  fail "netcdf with --where was taken"
fi
[ ! -e "$WORK/x.nc" ] || fail "a refused export wrote a file"
pass "refused with the reason, nothing written: netcdf without --out, netcdf with --where"

# Nothing stored yet: a coordinator without workers, one submitted sweep.
start_coordinator "$WORK/empty.db"
empty=$("$HOPSWEEP" submit "$HOPSWEEP_SOURCE_DIR/examples/paper-fig3.toml" --timeout 20) || fail "submit failed"
"$HOPSWEEP" export "$empty" --db "$WORK/empty.db" --format netcdf --out "$WORK/empty.nc" >"$WORK/empty.out" || fail "export of an empty sweep failed"
grep -q "204 grid points, 0 stored" "$WORK/empty.out" || fail "$(cat "$WORK/empty.out")"
/usr/bin/python3 -c "
import sys, xarray as xr
ds = xr.open_dataset(sys.argv[1])
assert int(ds.ehat.count()) == 0 and int(ds.status.count()) == 0, (int(ds.ehat.count()), int(ds.status.count()))
assert ds.ehat.shape == (2, 2, 51), ds.ehat.shape
" "$WORK/empty.nc" || fail "an empty sweep's file is not all fill values"
pass "a sweep with nothing stored: 204 fill values in ehat and status, shape (2, 2, 51)"
