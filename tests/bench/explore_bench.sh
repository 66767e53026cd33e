#!/usr/bin/env bash
# The dashboard's interactive plots on a 10^6-point sweep (docs/benchmarks.md): how long the
# sweep page takes, in headless Chromium, from navigation to the first curves drawn by
# explore.js (heatmap and cell list included), and what /cells and /curves send. Needs root
# (private network namespace), chromium, chromium-driver, python3-selenium, libjs-dygraphs.
#   BENCH_DB=/tmp/serve-bench/bench.db bash tests/bench/explore_bench.sh [BUILD_DIR]
# BENCH_DB: the database of tests/bench/serve-bench.toml (serve_bench.sh makes it). Loads: 5.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
src=$(cd "$(dirname "$0")/../.." && pwd)
db=${BENCH_DB:-/tmp/serve-bench/bench.db}
[ -f "$db" ] || { echo "no database at $db: make it with tests/bench/serve_bench.sh" >&2; exit 2; }
work=$(mktemp -d /tmp/hopsweep-explore-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
unshare -n bash -s "$build" "$src" "$work" "$db" <<'INNER'
set -euo pipefail
build=$1 src=$2 work=$3 db=$4
ip link set lo up
"$build/client/hopsweep" serve --db "$db" --listen 127.0.0.1:0 --no-live >"$work/serve.out" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true; wait 2>/dev/null || true' EXIT
for _ in $(seq 100); do grep -q "^hopsweep serve: http" "$work/serve.out" && break; sleep 0.1; done
url=$(sed -nE 's|^hopsweep serve: (http://127.0.0.1:[0-9]+)/.*|\1|p' "$work/serve.out")
id=$(sqlite3 -batch -noheader "$db" "SELECT id FROM sweeps LIMIT 1")
# The views (and so /cells) are computed once in the background (~40 s at 10^6 points).
until curl -s "$url/api/sweeps/$id/cells" | grep -q '"status":"ready"'; do sleep 1; done
curl -s -o "$work/cells.json" -w 'cells: %{size_download} bytes in %{time_total} s\n' "$url/api/sweeps/$id/cells"
cells=$(python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["rows"]; print(",".join(str(x[0]) for x in r[:16]))' "$work/cells.json")
curl -s -o /dev/null -w 'curves of 16 cells: %{size_download} bytes in %{time_total} s\n' "$url/api/sweeps/$id/curves?cells=$cells&points=600"
/usr/bin/python3 - "$url" "$id" "$work" <<'PY'
import os, statistics, sys, time
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
url, sweep, work = sys.argv[1:4]
opts = webdriver.ChromeOptions()
opts.binary_location = "/usr/bin/chromium"
for f in ["--headless", "--no-sandbox", "--disable-gpu", "--window-size=1400,1000", "--user-data-dir=" + work + "/profile"]:
    opts.add_argument(f)
d = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
times = []
try:
    for _ in range(5):
        d.get(url + "/sweeps/" + sweep)
        deadline = time.time() + 30
        t = None
        while time.time() < deadline and t is None:
            t = d.execute_script("return window.hopsweepExplore && window.hopsweepExplore.interactiveAt")
            time.sleep(0.05)
        times.append(t)
    cells = d.execute_script("return window.hopsweepExplore.cells.rows.length")
finally:
    d.quit()
print("page to first curves (ms), 5 loads: median %.0f, min %.0f, max %.0f; %d cells" %
      (statistics.median(times), min(times), max(times), cells))
PY
INNER
