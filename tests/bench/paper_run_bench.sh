#!/usr/bin/env bash
# The whole `hopsweep run examples/paper.toml --workers 2` command (issue 19 §4), for several
# configurations interleaved run by run (this machine is shared and its speed drifts): wall
# seconds, each run with a fresh database, in a private network namespace on DDS domain 45.
# Its time is mostly start-up and DDS discovery, which vary from run to run, so it prints the
# quartiles as well as the median.
#   bash tests/bench/paper_run_bench.sh LABEL=BUILD_DIR[:PROFILE] ...    (ROUNDS=15 by default)
# PROFILE: the DDS profile of that configuration (default: the build's own, read from the source
# tree it was built from, whatever HOPSWEEP_DDS_PROFILE says). Needs root (unshare). A run that
# fails stops the bench with its output.
set -euo pipefail
export LC_ALL=C  # `time` prints seconds with a point, as sort and awk read them
[ $# -ge 1 ] || { echo "usage: $0 LABEL=BUILD_DIR[:PROFILE] ..." >&2; exit 2; }
src=$(cd "$(dirname "$0")/../.." && pwd)
rounds=${ROUNDS:-15}
work=$(mktemp -d /tmp/hopsweep-paper-run.XXXXXX)
trap 'rm -rf "$work"' EXIT

labels=() builds=() profiles=()
for arg in "$@"; do
  [[ $arg == *=* ]] || { echo "$0: '$arg' is not LABEL=BUILD_DIR[:PROFILE]" >&2; exit 2; }
  label=${arg%%=*} rest=${arg#*=}
  build=${rest%%:*} profile=""
  [ "$rest" = "$build" ] || profile=${rest#*:}
  labels+=("$label") builds+=("$(cd "$build" && pwd)") profiles+=("$profile")
done

for ((r = 0; r < rounds; ++r)); do
  for i in "${!labels[@]}"; do
    rm -f "$work"/paper.db*
    if [ -n "${profiles[$i]}" ]; then profile_env=(HOPSWEEP_DDS_PROFILE="${profiles[$i]}"); else profile_env=(-u HOPSWEEP_DDS_PROFILE); fi
    unshare -n env "${profile_env[@]}" bash -c 'ip link set lo up && HOPSWEEP_DOMAIN=45 exec "$@"' run \
      bash -c 'TIMEFORMAT=%R; { time "$0" run "$1" --workers 2 --db "$2" >"$3" 2>&1; } 2>&1' \
      "${builds[$i]}/client/hopsweep" "$src/examples/paper.toml" "$work/paper.db" "$work/out" >>"$work/run_$i" ||
      { echo "$0: a run of ${labels[$i]} failed:" >&2; tail -n 5 "$work/out" >&2; exit 1; }
  done
done

quartiles() {  # min, lower quartile, median, upper quartile, max of the numbers on stdin
  sort -g | awk '{v[NR] = $1} function q(p,  x, i) { x = 1 + p * (NR - 1); i = int(x);
                   return v[i] + (x - i) * (v[i + 1] - v[i]) }
                 END {printf "%6.3f %6.3f %6.3f %6.3f %6.3f", v[1], q(0.25), q(0.5), q(0.75), v[NR]}'
}
printf '%-14s %6s %6s %6s %6s %6s   %s\n' "($rounds runs)" min q1 median q3 max "build (profile)"
for i in "${!labels[@]}"; do
  printf '%-14s %s   %s\n' "${labels[$i]}" "$(quartiles <"$work/run_$i")" \
    "${builds[$i]}${profiles[$i]:+ (${profiles[$i]})}"
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
