#!/usr/bin/env bash
# All set-up, then the main job: reproduce the paper's Fig. 3 curves, optima and Fig. 6 limit
# on this machine and print them as tables.
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHOPSWEEP_BUILD_TESTS=OFF > /dev/null
cmake --build build -j2 --target hopsweep > /dev/null
hopsweep=build/client/hopsweep

for h in 0.57 0.70; do
  echo "== Fig. 3: e_hat vs theta0, full model, h = $h m (Sec. V robot)"
  "$hopsweep" curve --model full --h "$h" --from 5 --to 30 --step 1
  echo
  echo "== Optimum, full model, h = $h m"
  "$hopsweep" optimum --model full --h "$h"
  echo
done
echo "== Fig. 6: motor-limited optimum, SLIP, g_e = 20 rad/m, V_max = 48 V, h = 0.57 m"
"$hopsweep" optimum --model slip --h 0.57 --ge 20 --vmax 48
