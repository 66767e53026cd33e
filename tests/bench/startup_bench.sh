#!/usr/bin/env bash
# Whole-process start-up of `hopsweep` commands: wall time (from fork to exit) and CPU time
# (task-clock) of each command, measured by perf stat, the builds given interleaved run by run
# (this machine is shared and its speed drifts), medians over the rounds. Usage, from the
# repository root:
#   bash tests/bench/startup_bench.sh [HOPSWEEP ...]     (default build/client/hopsweep)
# Environment: BENCH_ROUNDS=15 rounds; each command runs once per build per round.
# BENCH_COMMANDS: commands separated by ';' (default: --help, optimum, sample, plan).
set -euo pipefail
binaries=("$@")
[ ${#binaries[@]} -gt 0 ] || binaries=(build/client/hopsweep)
rounds=${BENCH_ROUNDS:-15}
IFS=';' read -r -a commands <<<"${BENCH_COMMANDS:---help;optimum --model slip --h 0.57 --rtol 1e-10 --json;sample --model slip --h 0.57 --theta0 15 --json;plan examples/paper.toml --json}"
work=$(mktemp -d /tmp/hopsweep-startup.XXXXXX)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

for ((r = 0; r < rounds; ++r)); do
  for c in "${!commands[@]}"; do
    for b in "${!binaries[@]}"; do
      # shellcheck disable=SC2086  # the command's words
      perf stat -e task-clock -o "$work/t" "${binaries[$b]}" ${commands[$c]} >/dev/null 2>&1 || true
      awk '/task-clock/ {print $1}' "$work/t" | tr -d , >>"$work/cpu_${b}_$c"
      awk '/seconds time elapsed/ {print $1 * 1000}' "$work/t" >>"$work/wall_${b}_$c"
    done
  done
done

printf '%-62s %-36s %9s %9s\n' "command" "build" "wall ms" "cpu ms"
for c in "${!commands[@]}"; do
  for b in "${!binaries[@]}"; do
    printf '%-62s %-36s %9.1f %9.1f\n' "hopsweep ${commands[$c]}" "${binaries[$b]}" \
      "$(median <"$work/wall_${b}_$c")" "$(median <"$work/cpu_${b}_$c")"
  done
done
echo "medians of $rounds interleaved rounds; perf stat: time elapsed (wall) and task-clock (cpu)"
