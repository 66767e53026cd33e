#!/bin/bash
# hopsweep workers started by Slurm: each array task is one hopsweep-worker on one node, with
# as many compute threads as CPUs Slurm gave the task. Submit from the head node, e.g.
#   sbatch --array=0-31 --cpus-per-task=32 --time=12:00:00 \
#          --export=ALL,HOPSWEEP_DISCOVERY_SERVER=10.0.0.1:11811 deploy/slurm/hopsweep-worker.sbatch
# (docs/deploy.md walks through a whole sweep). Settings, from the environment at submission:
#   HOPSWEEP_DDS_PROFILE       a Fast DDS profile readable on the nodes, used as it is; or
#   HOPSWEEP_DISCOVERY_SERVER  ADDR:PORT of the discovery server: the client profile is rendered
#                              on the node from deploy/dds (one of the two is required)
#   HOPSWEEP_DOMAIN            DDS domain (the discovery server serves 0; default 0)
#   HOPSWEEP_EXIT_WHEN_IDLE    seconds without a job before the worker exits and the task ends
#                              (default 120: more than the coordinator's 30 s lease, so a job
#                              re-issued at the end of a sweep still finds workers)
#   HOPSWEEP_WORKER_BIN        the worker program (default hopsweep-worker on PATH)
#   HOPSWEEP_SHARE             where deploy/dds was installed (default /usr/local/share/hopsweep)
#
# scancel (SIGTERM, then SIGKILL after the cluster's KillWait, 30 s by default) and the time
# limit (--signal below: SIGTERM 120 s before it) make the worker stop asking for work, finish
# the jobs it holds (a job is ~0.1-1 s), publish them and exit. Anything lost even so (a
# SIGKILL, a node failure) is re-issued by the coordinator when its lease or the worker's
# DDS liveliness runs out, and each point is stored once whoever computes it.
#SBATCH --job-name=hopsweep-worker
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --signal=B:TERM@120
#SBATCH --output=hopsweep-worker-%A_%a.out
set -euo pipefail

threads=${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-$(nproc)}}
task="${SLURM_ARRAY_JOB_ID:-${SLURM_JOB_ID:-local}}_${SLURM_ARRAY_TASK_ID:-0}"
id="$(hostname -s)-slurm$task-$$"
worker=${HOPSWEEP_WORKER_BIN:-hopsweep-worker}
idle=${HOPSWEEP_EXIT_WHEN_IDLE:-120}

if [ -n "${HOPSWEEP_DDS_PROFILE:-}" ]; then
  profile=$HOPSWEEP_DDS_PROFILE
elif [ -n "${HOPSWEEP_DISCOVERY_SERVER:-}" ]; then
  server=${HOPSWEEP_DISCOVERY_SERVER%:*} port=${HOPSWEEP_DISCOVERY_SERVER##*:}
  [ "$server" != "$port" ] || { echo "hopsweep-worker.sbatch: HOPSWEEP_DISCOVERY_SERVER = $HOPSWEEP_DISCOVERY_SERVER is not ADDR:PORT" >&2; exit 2; }
  profile="${TMPDIR:-/tmp}/hopsweep-dds-$task-$$.xml"
  bash "${HOPSWEEP_SHARE:-/usr/local/share/hopsweep}/dds/render-discovery-profile.sh" "$server" "$port" >"$profile"
else
  # Never fall back to Fast DDS's defaults (multicast on every interface).
  echo "hopsweep-worker.sbatch: set HOPSWEEP_DISCOVERY_SERVER=ADDR:PORT or HOPSWEEP_DDS_PROFILE=FILE" >&2
  exit 2
fi
[ -r "$profile" ] || { echo "hopsweep-worker.sbatch: DDS profile $profile is not readable on $(hostname -s)" >&2; exit 2; }

echo "hopsweep-worker.sbatch: task $task on $(hostname -s): $threads threads, profile $profile, exits after ${idle}s idle; pid $$"
# exec: the worker is the batch step itself, so Slurm's SIGTERM reaches it directly and the
# task ends when the worker has drained (a shell in between would die first and take it along).
exec "$worker" --threads "$threads" --id "$id" --dds-profile "$profile" --exit-when-idle "$idle"
