"""Reads a hopsweep NetCDF export with xarray and the same sweep with pandas through the
hopsweep SQLite extension, and checks both against `hopsweep export --format csv` (the exact text of every stored double).

usage: netcdf_check.py NC DB EXTENSION QUERY_CSV SWEEP_ID
Prints one line per check; exits 1 on the first mismatch."""
import csv
import math
import sqlite3
import sys

import matplotlib
matplotlib.use("Agg")
import pandas as pd
import xarray as xr

nc, db, extension, query_csv, sweep_id = sys.argv[1:6]


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


ds = xr.open_dataset(nc)
rows = list(csv.DictReader(open(query_csv)))
if not rows:
    fail("the query printed no rows")
swept = list(ds.ehat.dims)

# Every stored point: the same double in the file as in the exact CSV export.
checked = 0
for row in rows:
    # Labels exactly; numbers to the nearest grid value: the file's theta0 coordinate is the
    # spec's degrees as written (6.0), the database's column the degrees of the radians used
    # (6.000000000000001).
    point = ds
    for dim in swept:
        if dim == "cell":
            continue
        if ds[dim].dtype == object:
            point = point.sel({dim: row[dim]})
        else:
            point = point.sel({dim: float(row[dim])}, method="nearest")
    if "cell" in swept:
        # A [[rows]] spec: the cell whose coordinates are this row's parameters.
        match = [i for i in range(ds.sizes["cell"])
                 if all(float(ds[c].values[i]) == float(row[c]) for c in ("m", "k") if c in ds)]
        if len(match) != 1:
            fail(f"row idx {row['idx']} matches {len(match)} cells")
        point = point.isel(cell=match[0])
    for name in ("ehat", "xdot0", "apex_eigenvalue"):
        stored = row[name]
        value = float(point[name].values)
        if stored == "":
            if not math.isnan(value):
                fail(f"{name} at idx {row['idx']}: null in the database, {value} in the file")
        elif value != float(stored):
            fail(f"{name} at idx {row['idx']}: {stored} stored, {value!r} in the file")
    checked += 1
print(f"xarray: {checked} points bit-equal to hopsweep export csv (ehat, xdot0, apex_eigenvalue), dims {swept}")

if "model" in swept and "h" in swept:
    # The line, as written.
    xr.open_dataset(nc).ehat.sel(model="full", h=0.57).plot()
    # One analysis both ways: the energy-optimal theta0 on the grid for each model and height.
    by_xarray = ds.ehat.idxmin("theta0_deg")
    connection = sqlite3.connect(db)
    connection.enable_load_extension(True)
    connection.load_extension(extension)
    frame = pd.read_sql_query(
        "SELECT model, h, theta0_deg, ehat FROM sample_rows WHERE sweep_id = ? AND ehat IS NOT NULL",
        connection, params=(sweep_id,))
    best = frame.loc[frame.groupby(["model", "h"]).ehat.idxmin()]
    for _, r in best.iterrows():
        from_xarray = float(by_xarray.sel(model=r.model, h=r.h))
        from_csv = min((float(q["ehat"]), float(q["theta0_deg"])) for q in rows
                       if q["model"] == r.model and float(q["h"]) == r.h and q["ehat"] != "")[1]
        if not (from_xarray == r.theta0_deg == from_csv):
            fail(f"optimum {r.model} h={r.h}: xarray {from_xarray}, pandas {r.theta0_deg}, csv {from_csv}")
        print(f"optimum {r.model} h={r.h}: theta0 {r.theta0_deg} deg (xarray = pandas = csv)")
print("netcdf_check: ok")
