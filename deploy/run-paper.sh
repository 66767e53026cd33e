#!/usr/bin/env bash
# All set-up, then the main job: the paper reproduced by one sweep (examples/paper.toml: Fig. 3,
# Table 1 and Fig. 6, SLIP and full model) run here by an embedded coordinator and two worker
# processes over DDS (shared memory / 127.0.0.1 only), then its optima, errors, fitted factor and
# motor limit read back from the results database beside the paper's numbers, and an HTML report
# with every table and plot.
set -euo pipefail
cd "$(dirname "$0")/.."

# One line per set-up step, with how long it took; everything the tools print goes to one log.
log=${HOPSWEEP_SETUP_LOG:-$PWD/run-paper-setup.log}
: >"$log"
echo "set-up: full output in $log"
# step NAME COMMAND...: runs COMMAND with its output in the log; prints NAME, its time, and on
# failure the log's last lines.
step() {
  local name=$1; shift
  local start=$SECONDS
  printf '   %-28s' "$name"
  if ! "$@" >>"$log" 2>&1; then
    printf 'failed after %d s; the end of %s:\n' $((SECONDS - start)) "$log"
    tail -20 "$log" | sed 's/^/     /'
    exit 1
  fi
  printf '%4d s\n' $((SECONDS - start))
}
# build: the compiler's progress on one line as it goes.
build() {
  cmake --build build -j2 --target hopsweep hopsweep-worker hopsweep-coordinator 2>&1 |
    tee -a "$log" | grep --line-buffered -o '^\[ *[0-9]*%\]' |
    while read -r percent; do printf '\r   %-28s%s' "build (2 jobs)" "$percent" >/dev/tty 2>/dev/null || true; done
  [ "${PIPESTATUS[0]}" -eq 0 ]
}
missing=$(bash deploy/install-deps.sh --count-missing)
step "packages ($missing to install)" bash deploy/install-deps.sh
step "configure" cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHOPSWEEP_BUILD_TESTS=OFF
step "build (2 jobs)" build
hopsweep=build/client/hopsweep
db=${HOPSWEEP_PAPER_DB:-paper.db}
report=${HOPSWEEP_PAPER_REPORT:-paper-report}
rm -f "$db" "$db-wal" "$db-shm"

echo "== examples/paper.toml: 2 models x 8 robots x 2 motors x 121 touchdown angles"
"$hopsweep" run examples/paper.toml --workers 2 --db "$db"
id=$(sqlite3 "$db" "SELECT id FROM sweeps ORDER BY created_at DESC LIMIT 1")
"$hopsweep" optimum "$id" --db "$db" --format csv >"$db.optima.csv"
"$hopsweep" errors "$id" --db "$db" --format csv >"$db.errors.csv"
# Column of a CSV by name, so this script does not depend on column order.
col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }

echo
echo "== Fig. 3 (m = 10 kg, k = 10 kN/m, g_e = 50): numeric optimum on the 0.25 deg grid, refined"
echo "   paper: 'about 15 deg' (h = 0.57 m) and 'about 20 deg' (h = 0.70 m); Eq. (41) printed 15.6 / 20.4 deg"
f=$db.errors.csv
awk -F, -v M="$(col "$f" model)" -v m="$(col "$f" m)" -v k="$(col "$f" k)" -v h="$(col "$f" h)" \
    -v ge="$(col "$f" ge)" -v t="$(col "$f" theta0_opt_deg)" -v e41="$(col "$f" theta0_eq41_deg)" '
  BEGIN { printf "   %-5s %6s %16s %14s\n", "model", "h_m", "theta0_opt_deg", "eq41_deg" }
  NR > 1 && $m == 10 && $k == 10000 && $ge == 50 { printf "   %-5s %6.2f %16.2f %14.2f\n", $M, $h, $t, $e41 }' "$f"

echo
echo "== Table 1 (full model, h = 0.7 m, L = 0.5 m): s = relative error of the prefactor-free formula"
awk -F, -v M="$(col "$f" model)" -v m="$(col "$f" m)" -v k="$(col "$f" k)" -v h="$(col "$f" h)" \
    -v ge="$(col "$f" ge)" -v t="$(col "$f" theta0_opt_deg)" -v an="$(col "$f" theta0_prefactor_free_deg)" \
    -v s="$(col "$f" s_prefactor_free)" '
  BEGIN {
    paper["5,4000"] = 19.5; paper["5,20000"] = 15.8; paper["20,10000"] = 17.7
    paper["20,20000"] = 19.6; paper["30,15000"] = 17.8; paper["30,20000"] = 17.7
    printf "   %6s %8s %14s %14s %8s %10s\n", "m_kg", "k_N/m", "theta_num_deg", "theta_an_deg", "s_%", "paper_s_%"
  }
  NR > 1 && $M == "full" && $h == 0.7 && $ge == 50 && (($m "," $k) in paper) {
    printf "   %6g %8g %14.3f %14.3f %8.2f %10.1f\n", $m, $k, $t, $an, $s, paper[$m "," $k]
    sum += $s; ps += paper[$m "," $k]; n++
  }
  END { printf "   mean s: hopsweep %.1f %%, paper %.1f %% (paper: \"about 18 %%\")\n", sum / n, ps / n }' "$f"

echo
echo "== Correction factor: theta_num = c * (m g h_d / (k L^2))^(1/4), full model (paper: c = 1.2, Eq. 41)"
"$hopsweep" fit "$id" --db "$db" --model global --physics full --out "$db.fit.json" | sed 's/^/   /'

echo
echo "== Fig. 6 (SLIP, h = 0.57 m, g_e = 20 rad/m, V_max = 48 V): the motor-limited optimum"
f=$db.optima.csv
awk -F, -v M="$(col "$f" model)" -v h="$(col "$f" h)" -v v="$(col "$f" vmax)" -v t="$(col "$f" theta0_opt_deg)" \
    -v a="$(col "$f" active_constraint)" '
  NR > 1 && $M == "slip" && $h == 0.57 && $v == 48 {
    printf "   best feasible grid angle %.2f deg (constraint: %s)\n", $t, $a }' "$f"
"$hopsweep" optimum --model slip --h 0.57 --ge 20 --vmax 48 --json |
  sed -E 's/.*"theta0_opt_unconstrained_deg":([^,]*).*"theta0_crit_eq36_deg":([^,]*),"theta0_crit_sim_deg":([^,]*),.*/\1 \2 \3/' |
  awk '{ printf "   theta0,crit simulated %.2f deg; Eqs. (36)+(48) give %.2f deg; unconstrained optimum %.2f deg\n", $3, $2, $1 }'

echo
"$hopsweep" report "$id" --db "$db" --out "$report" --fit "$db.fit.json"
rm -f "$db.optima.csv" "$db.errors.csv"
echo "Results database: $db  (hopsweep query $id --db $db --format csv); report: $report/index.html"
echo "Dashboard: $hopsweep serve --db $db   then open http://127.0.0.1:8080/sweeps/$id"
