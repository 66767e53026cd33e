#!/usr/bin/env bash
# Issue 19's end-to-end figures for two builds, A (before) and B (after), interleaved round by
# round (this machine is shared and its speed drifts), medians over the rounds:
#   1. one worker core, in process: tests/bench/inprocess_sweep on theta-grid-bench.toml (the
#      worker's job runner over every job, one thread, no DDS or database): samples per CPU
#      second (on a loaded machine the wall-clock rate measures the other jobs);
#   2. `hopsweep run examples/paper.toml --workers 2` as a whole command (coordinator, workers,
#      DDS, database; a fresh database each time): wall seconds;
#   3. `hopsweep optimum --model slip --h 0.57 --rtol 1e-10 --json` and `hopsweep --help` (the
#      front end's start-up, to subtract): wall ms.
# Needs root: the runs of 2 are inside a private network namespace, on DDS domain 45.
#   bash tests/bench/core_speed_bench.sh A_BUILD_DIR B_BUILD_DIR      (ROUNDS=5 by default)
# A_PROFILE / B_PROFILE: the DDS profile of that side's run in 2 (default: the build's own, read
# from the source tree it was built from, which is B's tree for a copy of an older build).
set -euo pipefail
a=$(cd "$1" && pwd)
b=$(cd "$2" && pwd)
src=$(cd "$(dirname "$0")/../.." && pwd)
rounds=${ROUNDS:-5}
work=$(mktemp -d /tmp/hopsweep-core-speed.XXXXXX)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
wall_ms() {  # wall time of a command in ms, its output discarded
  local t0 t1
  t0=$(date +%s%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s%N)
  echo $(((t1 - t0) / 1000000))
}

for ((r = 0; r < rounds; ++r)); do
  for side in a b; do
    build=${!side}
    profile_var=${side^^}_PROFILE
    profile=${!profile_var:-}
    taskset -c 0 "$build/tests/bench/inprocess_sweep" "$src/tests/bench/theta-grid-bench.toml" |
      awk '{print $1 / $4}' >>"$work/grid_$side"  # points per CPU second: load-proof
    rm -f "$work/paper.db"
    unshare -n env ${profile:+HOPSWEEP_DDS_PROFILE="$profile"} bash -c 'ip link set lo up && HOPSWEEP_DOMAIN=45 exec "$@"' run \
      bash -c 'TIMEFORMAT=%R; { time "$0" run "$1" --workers 2 --db "$2" >/dev/null 2>&1; } 2>&1' \
      "$build/client/hopsweep" "$src/examples/paper.toml" "$work/paper.db" >>"$work/paper_$side"
    wall_ms "$build/client/hopsweep" optimum --model slip --h 0.57 --rtol 1e-10 --json >>"$work/opt_$side"
    wall_ms "$build/client/hopsweep" --help >>"$work/help_$side"
  done
done

printf '%-58s %12s %12s\n' "figure (median of $rounds)" "A" "B"
printf '%-58s %12.0f %12.0f\n' "one core in process, theta-grid-bench.toml, samples/CPU-s" \
  "$(median <"$work/grid_a")" "$(median <"$work/grid_b")"
printf '%-58s %12.2f %12.2f\n' "hopsweep run examples/paper.toml --workers 2, s" \
  "$(median <"$work/paper_a")" "$(median <"$work/paper_b")"
printf '%-58s %12.1f %12.1f\n' "hopsweep optimum --model slip --h 0.57 --rtol 1e-10, ms" \
  "$(median <"$work/opt_a")" "$(median <"$work/opt_b")"
printf '%-58s %12.1f %12.1f\n' "hopsweep --help (start-up), ms" \
  "$(median <"$work/help_a")" "$(median <"$work/help_b")"
echo "A = $a${A_PROFILE:+ ($A_PROFILE)}, B = $b${B_PROFILE:+ ($B_PROFILE)}; load average: $(cut -d' ' -f1-3 /proc/loadavg)"
