#!/usr/bin/env bash
# All set-up, then the main job: the paper's Fig. 3 sweep run locally by an embedded coordinator
# and two worker processes over DDS (shared memory / 127.0.0.1 only), its optima read back from
# the results database, and the paper's Table 1 and Fig. 6 beside hopsweep's numbers.
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHOPSWEEP_BUILD_TESTS=OFF >/dev/null
cmake --build build -j2 --target hopsweep hopsweep-worker hopsweep-coordinator >/dev/null
hopsweep=build/client/hopsweep
db=${HOPSWEEP_PAPER_DB:-paper.db}
rm -f "$db" "$db-wal" "$db-shm"

echo "== Fig. 3 sweep: SLIP and full model, h = 0.57 and 0.70 m, theta0 = 5..30 deg in 0.5 deg steps"
"$hopsweep" run examples/paper-fig3.toml --workers 2 --db "$db"
id=$(sqlite3 "$db" "SELECT id FROM sweeps ORDER BY created_at DESC LIMIT 1")
echo
echo "== Fig. 3 optima on the sweep's 0.5 deg grid (paper: 'about 15 deg' and 'about 20 deg')"
sqlite3 -header -column "$db" "SELECT s.model, s.h AS h_m, s.theta0_deg AS best_theta0_deg,
    printf('%.5f', min(s.ehat)) AS ehat_min_J_per_m
  FROM sweep_points p JOIN samples s USING (key) WHERE p.sweep_id = '$id' AND s.status = 'ok'
  GROUP BY s.model, s.h ORDER BY s.model, s.h"
echo
echo "== Fig. 3 continuous optima (Brent) beside the paper's formulas, full model"
for h in 0.57 0.70; do
  "$hopsweep" optimum --model full --h "$h" >"$db.optimum.txt"
  grep -E "apex height|numeric optimum|e_hat at" "$db.optimum.txt"
  grep -A1 -E "prefactor-free|Eq. \(41\)|consistent" "$db.optimum.txt" | grep -v -- "^--$"
  rm -f "$db.optimum.txt"
  echo
done
echo "== Table 1: h = 0.7 m, L = 0.5 m, full model; s against the prefactor-free formula"
printf "%6s %8s %14s %14s %8s %10s\n" "m_kg" "k_N/m" "theta_num_deg" "theta_an_deg" "s_%" "paper_s_%"
for row in "5 4000 19.5" "5 20000 15.8" "20 10000 17.7" "20 20000 19.6" "30 15000 17.8" "30 20000 17.7"; do
  set -- $row
  "$hopsweep" optimum --model full --m "$1" --k "$2" --h 0.7 --json |
    sed -E 's/.*"theta0_opt_deg":([^,]*).*"theta0_eq40_deg":([^,]*),"s_eq40":([^,]*).*/\1 \2 \3/' |
    awk -v m="$1" -v k="$2" -v p="$3" '{printf "%6g %8g %14.3f %14.3f %8.2f %10.1f\n", m, k, $1, $2, $3, p}'
done
echo
echo "== Fig. 6: torque-limited motor (g_e = 20 rad/m, V_max = 48 V), SLIP, h = 0.57 m"
"$hopsweep" optimum --model slip --h 0.57 --ge 20 --vmax 48 | grep -E "numeric optimum|unconstrained|constraint active|theta0,crit"
echo
echo "Results database: $db  (hopsweep query $id --db $db --format csv)"
