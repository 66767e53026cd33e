#!/usr/bin/env bash
# Every command's output and every dashboard JSON endpoint on the paper sweep, written to one
# folder, so two builds can be compared byte for byte (a refactor of client/ must not change what
# the user sees): `diff -r OLD NEW` is empty when nothing visible changed.
#
#   tests/client/outputs_snapshot.sh BUILD_DIR OUT_DIR [DB]
#
# BUILD_DIR holds the programs (client/hopsweep, ...). Without DB the paper sweep is run first
# (`hopsweep run examples/paper.toml --workers 2`, under a minute; SNAPSHOT_KEEP_DB=FILE keeps
# its database); with DB (a paper.db made earlier)
# the stored sweep is read as it is, so one run serves several builds. Runs inside a private
# network namespace (loopback only) on DDS domain $HOPSWEEP_DOMAIN (default: `snapshot` in
# tests/dds_domains.txt). What legitimately varies is left out or normalised, and said where:
# run's timings and the PNG/SVG/HTML files' build stamps (see normalise below).
set -euo pipefail
if [ -z "${HOPSWEEP_SNAPSHOT_NETNS:-}" ]; then
  export HOPSWEEP_SNAPSHOT_NETNS=1
  exec unshare -n bash -c 'ip link set lo up && exec bash "$@"' snapshot "$0" "$@"
fi
build=$(cd "$1" && pwd); out=$2; db_in=${3:-}
src=$(cd "$(dirname "$0")/../.." && pwd)
source "$src/tests/dds_domain.sh"
export HOPSWEEP_DOMAIN=${HOPSWEEP_DOMAIN:-$(dds_domain snapshot)}
hs="$build/client/hopsweep"
rm -rf "$out"; mkdir -p "$out"
work=$(mktemp -d /tmp/hopsweep-snapshot.XXXXXX)
serve_pid=
cleanup() { [ -n "$serve_pid" ] && kill "$serve_pid" 2>/dev/null; wait 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
db="$work/paper.db"

# A command's standard output and exit code; standard error separately (messages are output too).
record() {
  local name=$1; shift
  local code=0
  (cd "$work" && "$hs" "$@") >"$out/$name.out" 2>"$out/$name.err" || code=$?
  echo "$code" >"$out/$name.code"
}

if [ -z "$db_in" ]; then
  record run run "$src/examples/paper.toml" --workers 2 --db "$db"
  # What varies from run to run: the timings and rates (lines with them are dropped), the new
  # sweep's id, the workers' pids in their names, and the order the two workers' lines interleave
  # (standard error is sorted). The samples' worker ids, hosts and times vary too, so only the
  # run.* files of two runs compare; everything else compares on one database (DB).
  new_id=$(sqlite3 -batch -noheader "$db" "SELECT id FROM sweeps LIMIT 1")
  sed -i -E -e '/[0-9.]+ ?(s|ms|points\/s)\b/d' -e '/samples\/s/d' -e "s/$new_id/SWEEP/g" -e 's/local-[0-9]+-/local-PID-/g' \
    "$out/run.out" "$out/run.err"
  sort -o "$out/run.err" "$out/run.err"
  # Kept for the next builds' snapshots (the third argument).
  [ -n "${SNAPSHOT_KEEP_DB:-}" ] && cp "$db" "$SNAPSHOT_KEEP_DB"
else
  cp "$db_in" "$db"
fi
id=$(sqlite3 -batch -noheader "$db" "SELECT id FROM sweeps ORDER BY created_at LIMIT 1")
echo "$id" >"$out/sweep_id"

record help --help
record list list --db "$db"
record list_json list --db "$db" --format json
record list_csv list --db "$db" --format csv
for fmt in table csv json; do
  record "query_$fmt" query "$id" --db "$db" --format "$fmt" --where "m = 10 and h = 0.57 and theta0 < 8"
  record "optimum_$fmt" optimum "$id" --db "$db" --format "$fmt"
  record "optimum_by_$fmt" optimum "$id" --db "$db" --format "$fmt" --by m,k
  record "errors_$fmt" errors "$id" --db "$db" --format "$fmt"
  record "errors_by_$fmt" errors "$id" --db "$db" --format "$fmt" --by h
done
record export_csv export "$id" --db "$db" --where "model = 'slip' and m = 5"
record export_jsonl export "$id" --db "$db" --format jsonl --where "model = 'full' and m = 30"
for model in global powerlaw; do
  for target in opt stable_from opt_stable; do
    record "fit_${model}_$target" fit "$id" --db "$db" --model "$model" --target "$target"
    record "fit_${model}_${target}_json" fit "$id" --db "$db" --model "$model" --target "$target" --json
  done
done
record fit_dense fit "$id" --db "$db" --solver dense
record fit_surface fit "$id" --db "$db" --model surface --out "$work/surface.fit"
record fit_surface_lambda fit "$id" --db "$db" --model surface --lambda 0.01 --json
record fit_global_out fit "$id" --db "$db" --out "$work/global.fit"
# The paper's 8 cells per physics model cannot determine a surface (fit_surface.err says so):
# the surface's plots and the report are also made from the global fit file, which they refuse.
for f in surface global; do [ -f "$work/$f.fit" ] && cp "$work/$f.fit" "$out/$f.fit"; done
record predict predict --fit "$work/global.fit" --h 0.6
record predict_json predict --fit "$work/global.fit" --h 0.7 --m 20 --k 15000 --json
for kind in curves optimum errors motor premium; do
  record "plot_$kind" plot "$id" "$kind" --db "$db" --out "$work/$kind.svg"
  cp "$work/$kind.svg" "$out/plot_$kind.svg" 2>/dev/null || true
done
for kind in surface residuals; do
  record "plot_$kind" plot "$id" "$kind" --db "$db" --fit "$work/global.fit" --out "$work/$kind.svg"
  cp "$work/$kind.svg" "$out/plot_$kind.svg" 2>/dev/null || true
done
record plot_bad plot "$id" nonsense --db "$db" --out "$work/x.svg"
record report report "$id" --db "$db" --out "$work/report"
cp -r "$work/report" "$out/report"
record report_fit report "$id" --db "$db" --out "$work/report_fit" --fit "$work/global.fit"
cp -r "$work/report_fit" "$out/report_fit"
record status status --timeout 1
record sample sample --theta0 20
record sample_json sample --theta0 20 --json
record optimum_core optimum
record curve curve --from 10 --to 12 --step 0.5 --csv
record plan plan "$src/examples/paper.toml" --json
record errors_unknown errors nosuchsweep --db "$db"

# The dashboard's JSON (and CSV and SVG) routes, from the database only.
"$hs" serve --db "$db" --listen 127.0.0.1:0 --no-live >"$work/serve.out" 2>"$work/serve.log" &
serve_pid=$!
for _ in $(seq 100); do grep -q "^hopsweep serve: http://" "$work/serve.out" && break; sleep 0.2; done
url=$(sed -nE 's|^hopsweep serve: (http://127.0.0.1:[0-9]+)/.*|\1|p' "$work/serve.out")
get() {  # get NAME PATH: the body and the status line
  curl -s -o "$out/serve_$1" -w '%{http_code} %{content_type}\n' "$url$2" >"$out/serve_$1.status"
}
# The tables and plots are computed in the background: wait until they are ready (bounded).
for _ in $(seq 300); do
  curl -s "$url/api/sweeps/$id/plots" | grep -q '"status":"ready"' && break
  sleep 0.2
done
get server.json /api/server
get sweeps.json /api/sweeps
get sweep.json "/api/sweeps/$id"
get optima.json "/api/sweeps/$id/optima"
get errors.json "/api/sweeps/$id/errors"
get fits.json "/api/sweeps/$id/fits"
get samples.json "/api/sweeps/$id/samples?where=m%20%3D%2010%20and%20theta0%20%3C%207"
get samples_page.json "/api/sweeps/$id/samples?limit=5&offset=10"
get samples.csv "/api/sweeps/$id/samples.csv?where=m%20%3D%2020"
get workers.json "/api/sweeps/$id/workers"
get plots.json "/api/sweeps/$id/plots"
for name in $(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(" ".join(p["name"] for p in (d if isinstance(d, list) else d.get("plots", []))))' "$out/serve_plots.json" 2>/dev/null); do
  get "plot_$name.svg" "/api/sweeps/$id/plots/$name.svg"
done
get missing.json /api/sweeps/nosuch
get sweeps_page.html /
get sweep_page.html "/sweeps/$id"
get query_page.html "/sweeps/$id/query"
kill "$serve_pid"; wait "$serve_pid" 2>/dev/null || true; serve_pid=

# What varies from build to build or run to run: the server's start time and version, the
# database path under a temporary folder, and when the dashboard computed its views (the
# "computed_at"/"compute_s" fields, the page's stamp and the plots' cache-busting ?v=).
normalise() {
  sed -i -E -e "s|$work|WORK|g" \
    -e 's#"(started_at|uptime_s|version|build_version|computed_at|compute_s)": ?[^,}]*#"\1":X#g' \
    -e 's#data-stamp="([0-9]+):[0-9.]+"#data-stamp="\1:X"#g' -e 's#\?v=[0-9.]+#?v=X#g' \
    -e 's#computed from ([0-9]+) stored points at [0-9: -]+ UTC#computed from \1 stored points at X UTC#g' "$@"
}
normalise $(grep -rlI . "$out" || true)
echo "snapshot of $(ls "$out" | wc -l) outputs in $out"
