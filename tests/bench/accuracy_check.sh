#!/usr/bin/env bash
# Issue 19's exactness figure: a warm sweep at the default tolerance against the same sweep at
# rtol 1e-13 (the reference), both run by `hopsweep run` of BUILD (or the reference by REF_BUILD),
# compared point by point from `hopsweep query --format csv`. Prints the largest relative error
# in e_hat and the largest error in lambda over every point with a gait in both.
#   bash tests/bench/accuracy_check.sh BUILD_DIR [REF_BUILD_DIR]
# Needs root: the runs are inside a private network namespace, on DDS domain 45.
set -euo pipefail
build=$(cd "$1" && pwd)
ref_build=$(cd "${2:-$1}" && pwd)
work=$(mktemp -d /tmp/hopsweep-accuracy.XXXXXX)
trap 'rm -rf "$work"' EXIT

# 1,278 points: both models, three springs, three apex heights, theta0 5..40 deg.
cat >"$work/default.toml" <<'SPEC'
name = "accuracy-default"
model = ["slip", "full"]
[robot]
k = [5000.0, 10000.0, 20000.0]
h = [0.57, 0.7, 1.0]
theta0 = { from = 5.0, to = 40.0, step = 0.5 }
SPEC
sed -e 's/accuracy-default/accuracy-reference/' "$work/default.toml" >"$work/reference.toml"
printf '[solver]\nrtol = 1e-13\ngait_tol = 1e-14\n' >>"$work/reference.toml"

run() {  # run BUILD SPEC CSV
  local hs=$1/client/hopsweep db=$work/$(basename "$2" .toml).db
  unshare -n bash -c 'ip link set lo up && HOPSWEEP_DOMAIN=45 exec "$@"' run \
    "$hs" run "$2" --workers 2 --db "$db" >/dev/null 2>>"$work/run.log"
  "$hs" query "$("$hs" list --db "$db" --format csv | tail -1 | cut -d, -f1)" --db "$db" \
    --format csv >"$3"
}
run "$ref_build" "$work/reference.toml" "$work/reference.csv"
run "$build" "$work/default.toml" "$work/default.csv"

python3 - "$work/reference.csv" "$work/default.csv" <<'PY'
import csv, sys
def load(path):
    return {(r['model'], r['k'], r['h'], r['theta0_deg']): r for r in csv.DictReader(open(path))}
ref, got = load(sys.argv[1]), load(sys.argv[2])
worst_e = worst_l = 0.0
n = 0
for key, r in got.items():
    b = ref[key]
    if r['status'] != 'ok' or b['status'] != 'ok':
        continue
    worst_e = max(worst_e, abs(float(r['ehat']) - float(b['ehat'])) / abs(float(b['ehat'])))
    if r['apex_eigenvalue'] and b['apex_eigenvalue']:
        worst_l = max(worst_l, abs(float(r['apex_eigenvalue']) - float(b['apex_eigenvalue'])))
    n += 1
print(f"{n} samples with a gait: max relative error in ehat {worst_e:.2e}, max error in lambda {worst_l:.2e}")
PY
