#!/usr/bin/env bash
# The cost of [verify] at 1 % (issue 22 item 6): the same 202,000-point SLIP sweep (100 jobs of
# 2,020 points) by `hopsweep run --workers 3` (a verified sweep needs three: run refuses fewer), without [verify] (a) and with fraction = 0.01 (b),
# alternating, each run starting every process afresh, in a private network namespace. Each line:
# repetition, variant, wall s, jobs verified (the verifications rows: each a second copy of 2,020
# samples), the load. Which jobs are verified depends on the (random) sweep id: over runs the
# mean is 1 per 100.
#   bash tests/bench/verify_cost.sh [BUILD_DIR]     (default build/; BENCH_REPS=5; needs root)
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
src=$(cd "$(dirname "$0")/../.." && pwd)
source "$src/tests/dds_domain.sh"
work=$(mktemp -d /tmp/hopsweep-verify-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
cat >"$work/a.toml" <<'TOML'
name = "verify-bench"
model = "slip"
[robot]
m = { linspace = [8.0, 12.0, 10] }
k = { linspace = [9000.0, 11000.0, 10] }
L = 0.5
h = { linspace = [0.55, 0.75, 20] }
theta0 = { from = 5.0, to = 30.0, step = 0.25 }
[solver]
rtol = 1e-9
TOML
{ cat "$work/a.toml"; printf '[verify]\nfraction = 0.01\n'; } >"$work/b.toml"
unshare -n bash -s "$build/client/hopsweep" "$work" "$(dds_domain bench.verify)" "${BENCH_REPS:-5}" \
  "$src/deploy/dds/hopsweep-local.xml" <<'INNER'
set -euo pipefail
ip link set lo up
hopsweep=$1 work=$2 domain=$3 reps=$4
export HOPSWEEP_DDS_PROFILE=$5
for ((rep = 1; rep <= reps; rep++)); do
  for v in a b; do
    rm -f "$work/$v.db"*
    start=$(date +%s.%N)
    "$hopsweep" run "$work/$v.toml" --workers 3 --db "$work/$v.db" --domain "$domain" >/dev/null 2>"$work/$v.log"
    end=$(date +%s.%N)
    checked=$(sqlite3 "$work/$v.db" "SELECT count(*) FROM verifications")
    echo "$rep $v $(echo "$end - $start" | bc) $checked $(cut -d' ' -f1 /proc/loadavg)"
  done
done
INNER
