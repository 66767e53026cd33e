#!/usr/bin/env bash
# Whole-process start-up of `hopsweep` commands: wall time and CPU time (task-clock) of each
# command, the builds given interleaved round by round (this machine is shared and its speed
# drifts), medians over the rounds. Usage, from the repository root:
#   bash tests/bench/startup_bench.sh [HOPSWEEP ...]     (default build/client/hopsweep)
# Environment: BENCH_ROUNDS=15 rounds. Each command runs once per build per round.
set -euo pipefail
binaries=("$@")
[ ${#binaries[@]} -gt 0 ] || binaries=(build/client/hopsweep)
rounds=${BENCH_ROUNDS:-15}
commands=(
  "--help"
  "optimum --model slip --h 0.57 --rtol 1e-10 --json"
  "sample --model slip --h 0.57 --theta0 15 --json"
  "plan examples/paper.toml --json"
)
work=$(mktemp -d /tmp/hopsweep-startup.XXXXXX)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

for ((r = 0; r < rounds; ++r)); do
  for b in "${!binaries[@]}"; do
    for c in "${!commands[@]}"; do
      # shellcheck disable=SC2086  # the command's words
      perf stat -x, -e task-clock -o "$work/t" "${binaries[$b]}" ${commands[$c]} >/dev/null 2>&1 || true
      start=$(date +%s%N)
      "${binaries[$b]}" ${commands[$c]} >/dev/null 2>&1 || true
      end=$(date +%s%N)
      echo "$(( (end - start) / 1000 ))" >>"$work/wall_${b}_$c"
      awk -F, '/task-clock/ {print $1}' "$work/t" >>"$work/cpu_${b}_$c"
    done
  done
done

printf '%-55s %-40s %12s %12s\n' "command" "build" "wall ms" "cpu ms"
for c in "${!commands[@]}"; do
  for b in "${!binaries[@]}"; do
    wall=$(median <"$work/wall_${b}_$c")
    cpu=$(median <"$work/cpu_${b}_$c")
    printf '%-55s %-40s %12.1f %12.1f\n' "hopsweep ${commands[$c]}" "${binaries[$b]}" "$(echo "$wall / 1000" | bc -l)" "$cpu"
  done
done
echo "medians of $rounds interleaved rounds; wall: date +%s%N around the process; cpu: perf stat task-clock (a separate run)"
