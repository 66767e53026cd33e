#!/usr/bin/env bash
# Dashboard benchmark (issue 13 §5): `hopsweep serve` on a 10^6-point sweep. Needs root (private
# network namespace) and Debian's chromium, chromium-driver and python3-selenium. Usage, from the
# repository root:
#   bash tests/bench/serve_bench.sh [BUILD_DIR]      (default build/)
# Environment:
#   BENCH_DB=/tmp/serve-bench/bench.db   the 10^6-point database; made once with
#                         `hopsweep run tests/bench/serve-bench.toml --workers 2` when missing
#                         (~2-3 min), then reused
#   BENCH_REPS=15         requests per endpoint (interleaved round-robin); medians are reported
#   BENCH_PAGE_LOADS=7    full page loads in headless Chromium
# Prints one line per measurement: what, median, min, max (ms), and the server's memory.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
src=$(cd "$(dirname "$0")/../.." && pwd)
db=${BENCH_DB:-/tmp/serve-bench/bench.db}
work=$(mktemp -d /tmp/hopsweep-serve-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
env BENCH_REPS="${BENCH_REPS:-15}" BENCH_PAGE_LOADS="${BENCH_PAGE_LOADS:-7}" \
  unshare -n bash -s "$build" "$src" "$work" "$db" <<'INNER'
set -euo pipefail
build=$1 src=$2 work=$3 db=$4
ip link set lo up
source "$src/tests/dds_domain.sh"
export HOPSWEEP_DOMAIN=$(dds_domain bench.serve)
hopsweep=$build/client/hopsweep
started=()
cleanup() { for p in "${started[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
median() { sort -g | awk '{v[NR] = $1} END {m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.1f %.1f %.1f", m, v[1], v[NR]}'; }

make_db() {  # make_db SPEC DB: the sweep, run once
  mkdir -p "$(dirname "$2")"
  echo "making $2 from $1 (once)"
  HOPSWEEP_WORKER_BIN=$build/worker/hopsweep-worker "$hopsweep" run "$1" --workers 2 --db "$2" --domain $((HOPSWEEP_DOMAIN + 1)) >"$work/run.log" 2>&1
}
[ -f "$db" ] || make_db "$src/tests/bench/serve-bench.toml" "$db"
small=${db%.db}-1e5.db  # the same 10^4 cells with 10 angles each: 10^5 points
if [ ! -f "$small" ]; then
  sed 's/^theta0 = .*/theta0 = { from = 10.0, to = 28.0, step = 2.0 }/; s/^name = .*/name = "serve-bench-1e5"/' \
    "$src/tests/bench/serve-bench.toml" >"$work/small.toml"
  make_db "$work/small.toml" "$small"
fi

serve() {  # serve DB -> sets url, pid
  "$hopsweep" serve --db "$1" --listen 127.0.0.1:0 --no-live >"$work/serve.out" 2>"$work/serve.log" &
  pid=$!; started+=("$pid")
  for _ in $(seq 100); do grep -q "^hopsweep serve: http" "$work/serve.out" 2>/dev/null && break; sleep 0.1; done
  url=$(sed -nE 's|^hopsweep serve: (http://127.0.0.1:[0-9]+)/.*|\1|p' "$work/serve.out")
  # A database of another schema (made by an older build) is refused: say so, and how to remake it.
  [ -n "$url" ] || { echo "serve_bench: hopsweep serve did not start on $1: $(cat "$work/serve.log") (delete it to remake it)" >&2; exit 1; }
}
sweep_of() { sqlite3 -batch -noheader "$1" "SELECT id FROM sweeps LIMIT 1"; }
ttfb() { curl -s -o /dev/null -w '%{time_starttransfer}' "$1" | awk '{print $1 * 1000}'; }
wait_views() {  # until the views of sweep $1 are computed; prints how long that took, s
  local t0=$SECONDS
  until curl -s "$url/api/sweeps/$1" | grep -q '"status":"ready"'; do sleep 0.5; done
  echo $((SECONDS - t0))
}
rss() { awk '/VmRSS/ {rss = $2} /VmHWM/ {hwm = $2} END {printf "RSS %.0f MB, peak %.0f MB", rss / 1024, hwm / 1024}' "/proc/$1/status"; }

measure() {  # measure DB LABEL
  local id; id=$(sweep_of "$1")
  serve "$1"
  local cold; cold=$(ttfb "$url/sweeps/$id")  # nothing computed or counted yet
  echo "== $2 ($id): sweep page before any view is computed: first byte $cold ms"
  echo "views computed in ~$(wait_views "$id") s (in the background)"
  sleep 2  # the counts (DatabaseProgress) too
  local -a names=(page_html api_sweeps api_sweep optima optima_sorted errors fits plots plot_svg samples samples_filtered samples_after workers)
  local -a urls=("/sweeps/$id" "/api/sweeps" "/api/sweeps/$id" "/api/sweeps/$id/optima" "/api/sweeps/$id/optima?sort=ehat_min&order=desc"
                 "/api/sweeps/$id/errors" "/api/sweeps/$id/fits" "/api/sweeps/$id/plots" "/api/sweeps/$id/plots/optimum-1.svg"
                 "/api/sweeps/$id/samples" "/api/sweeps/$id/samples?where=h%20%3E%200.69%20and%20ehat%20%3C%2010"
                 "/api/sweeps/$id/samples?after=900000" "/api/sweeps/$id/workers")
  rm -f "$work"/t.*
  for _ in $(seq "$BENCH_REPS"); do
    for i in "${!urls[@]}"; do ttfb "$url${urls[$i]}" >>"$work/t.$i"; done
  done
  for i in "${!urls[@]}"; do printf '%-18s first byte median/min/max ms: %s\n' "${names[$i]}" "$(median <"$work/t.$i")"; done
  # Fully rendered: navigation start to the load event (every SVG <img> loaded), in Chromium.
  /usr/bin/python3 - "$url/sweeps/$id" "$BENCH_PAGE_LOADS" "$work" >"$work/loads" <<'PY'
import sys
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
url, n, work = sys.argv[1], int(sys.argv[2]), sys.argv[3]
o = webdriver.ChromeOptions()
o.binary_location = "/usr/bin/chromium"
for f in ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
          "--disable-component-update", "--disable-sync", "--window-size=1400,1000", "--user-data-dir=" + work + "/chrome"]:
    o.add_argument(f)
d = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)
d.set_script_timeout(120)
for _ in range(n):
    d.get("about:blank")
    d.get(url)  # returns after the load event
    t = d.execute_script("const n = performance.getEntriesByType('navigation')[0]; return [n.responseStart, n.domContentLoadedEventEnd, n.loadEventEnd, document.images.length]")
    # Then every figure: scrolled into view, until the last one is decoded.
    all_loaded = d.execute_async_script("""
        const done = arguments[arguments.length - 1];
        const imgs = Array.from(document.images);
        imgs.forEach(i => { i.loading = 'eager'; });
        Promise.all(imgs.map(i => i.decode().catch(() => null))).then(() => done(performance.now()));""")
    print("%.1f %.1f %.1f %d %.1f" % (tuple(t) + (all_loaded,)))
d.quit()
PY
  echo "page in Chromium, ms median/min/max: first byte $(cut -d' ' -f1 "$work/loads" | median); DOM ready $(cut -d' ' -f2 "$work/loads" | median); load event $(cut -d' ' -f3 "$work/loads" | median); all $(head -1 "$work/loads" | cut -d' ' -f4) figures loaded $(cut -d' ' -f5 "$work/loads" | median)"
  echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
  curl -s -o "$work/all.csv" "$url/api/sweeps/$id/samples.csv"
  echo "CSV download: $(($(wc -l <"$work/all.csv") - 1)) rows streamed; server $(rss "$pid")"
  kill "$pid"; wait "$pid" 2>/dev/null || true
}
measure "$db" "10^6 points"
measure "$small" "10^5 points, same cells"

# Live updates while a sweep runs: a coordinator, two workers and serve on one DDS domain; the
# events of one stream are counted over 10 s.
"$build/coordinator/hopsweep-coordinator" --db "$work/live.db" >"$work/c.log" 2>&1 & started+=($!)
for w in 1 2; do "$build/worker/hopsweep-worker" --threads 1 --id "b$w" >"$work/w$w.log" 2>&1 & started+=($!); done
sleep 1.5
id=$("$hopsweep" submit "$src/tests/bench/serve-bench.toml" --timeout 20)
"$hopsweep" serve --db "$work/live.db" --listen 127.0.0.1:0 >"$work/serve.out" 2>"$work/serve.log" & started+=($!)
for _ in $(seq 100); do grep -q "^hopsweep serve: http" "$work/serve.out" 2>/dev/null && break; sleep 0.1; done
url=$(sed -nE 's|^hopsweep serve: (http://127.0.0.1:[0-9]+)/.*|\1|p' "$work/serve.out")
sleep 3
timeout 10 curl -s -N "$url/api/sweeps/$id/events" >"$work/events" || true
events=$(grep -c '^event: progress' "$work/events")
live=$(grep -c '"source":"live"' "$work/events")
first=$(grep -m1 -o '"done":[0-9]*' "$work/events"); last=$(grep -o '"done":[0-9]*' "$work/events" | tail -1)
echo "== live: $events progress events in 10 s ($live from the coordinator's topic); $first -> $last"
INNER
