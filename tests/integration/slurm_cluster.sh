# A one-node Slurm cluster for a test, started without systemd: a private munged (its own key
# and socket), slurmctld and slurmd, with a slurm.conf written from `slurmd -C`, every state,
# spool, pid and log file under SLURM_DIR, and ports that are free on 127.0.0.1. Both daemons
# bind to the address the host name resolves to (CommunicationParameters=No*InAddrAny), which
# slurm_cannot_run_reason requires to be loopback, so nothing listens beyond this machine.
# Sourced after lib.sh (uses fail, wait_until, WORK).

# Prints why Slurm cannot run here (nothing when it can).
slurm_cannot_run_reason() {
  local tool
  for tool in munged munge slurmctld slurmd sbatch squeue scancel sinfo; do
    command -v "$tool" >/dev/null || { echo "$tool is not installed (deploy/install-deps.sh installs slurm-wlm and munge)"; return; }
  done
  [ "$(id -u)" -eq 0 ] || { echo "slurmd must run as root to start jobs (SlurmdUser=root); this runs as uid $(id -u)"; return; }
  # Their listen address comes from getaddrinfo(AI_ADDRCONFIG), which finds none where no IPv4
  # address exists beyond loopback, as inside `unshare -n` (tests/integration/in-netns.sh).
  if [ -z "$(ip -4 -o addr show scope global 2>/dev/null)" ]; then
    echo "no IPv4 address beyond loopback in this network namespace (as inside unshare -n): slurmctld and slurmd find no listen address (getaddrinfo with AI_ADDRCONFIG); run the test in the machine's own namespace"
    return
  fi
  local addr
  addr=$(getent ahostsv4 "$(hostname)" | awk 'NR == 1 {print $1}')
  case "$addr" in
    127.*) ;;
    *) echo "host name $(hostname) resolves to '${addr:-nothing}', not a loopback address: the Slurm daemons would listen there"; return ;;
  esac
}

# free_port FIRST: the first TCP port >= FIRST that nothing listens on.
free_port() {
  local p=$1
  while [ -n "$(ss -Htln "sport = :$p")" ]; do p=$((p + 1)); done
  echo "$p"
}

# start_slurm_cluster DIR: sets SLURM_DIR and exports SLURM_CONF; the node is idle on return.
# Every folder above DIR must be searchable by all (munged checks its socket's path).
start_slurm_cluster() {
  SLURM_DIR=$1
  mkdir -p "$SLURM_DIR"/{munge,run,state,spool,log}
  # munged wants its socket's folders searchable by all, its key readable by it alone.
  chmod 755 "$SLURM_DIR" "$SLURM_DIR/run"
  chmod 700 "$SLURM_DIR/munge"
  dd if=/dev/urandom of="$SLURM_DIR/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$SLURM_DIR/munge/munge.key"
  munged --key-file="$SLURM_DIR/munge/munge.key" --socket="$SLURM_DIR/run/munge.socket" \
    --pid-file="$SLURM_DIR/run/munged.pid" --log-file="$SLURM_DIR/log/munged.log" \
    --seed-file="$SLURM_DIR/munge/munged.seed" 9>&- || fail "munged did not start: $(tail -n 3 "$SLURM_DIR/log/munged.log")"
  munge -S "$SLURM_DIR/run/munge.socket" -n | unmunge -S "$SLURM_DIR/run/munge.socket" >/dev/null ||
    fail "munge cannot encode and decode a credential"

  local ctld_port slurmd_port
  ctld_port=$(free_port $((36800 + 4 * ${HOPSWEEP_DOMAIN:-0})))
  slurmd_port=$(free_port $((ctld_port + 1)))
  export SLURM_CONF="$SLURM_DIR/slurm.conf"
  cat >"$SLURM_CONF" <<EOF
ClusterName=hopsweeptest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SLURM_DIR/run/munge.socket
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_DIR/spool
SlurmctldPidFile=$SLURM_DIR/run/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/run/slurmd.pid
SlurmctldLogFile=$SLURM_DIR/log/slurmctld.log
SlurmdLogFile=$SLURM_DIR/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
# SIGTERM, then SIGKILL this much later: a worker drains in about a second.
KillWait=30
$(slurmd -C | head -n 1 | sed -e "s/^NodeName=[^ ]*/NodeName=localhost NodeHostname=$(hostname) NodeAddr=127.0.0.1/")
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  # 9>&-: the daemons must not inherit the test's lock (slurm_test.sh).
  slurmctld -f "$SLURM_CONF" 9>&- || fail "slurmctld did not start"
  slurmd -f "$SLURM_CONF" -N localhost 9>&- || fail "slurmd did not start"
  wait_until 30 slurm_node_idle
  slurm_listens_only_on_loopback || fail "a Slurm daemon listens beyond loopback: $(ss -Htlnp | grep -E 'slurm')"
}

slurm_node_idle() { [ "$(sinfo -h -n localhost -o %t 2>/dev/null)" = idle ]; }

slurm_listens_only_on_loopback() {
  local pid addr
  for pid in $(cat "$SLURM_DIR/run/slurmctld.pid" "$SLURM_DIR/run/slurmd.pid"); do
    for addr in $(ss -Htlnp | awk -v p="pid=$pid," 'index($0, p) {print $4}'); do
      case "$addr" in 127.*) ;; *) return 1 ;; esac
    done
  done
}

# stop_pid_file FILE: SIGTERM to the daemon named in FILE, then SIGKILL after 10 s.
stop_pid_file() {
  local pid
  pid=$(cat "$1" 2>/dev/null) || return 0
  kill -TERM "$pid" 2>/dev/null || return 0
  for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.2; done
  kill -KILL "$pid" 2>/dev/null || true
}

# Prints the ends of the daemons' logs (for a failed test).
slurm_logs() {
  local f
  for f in "${SLURM_DIR:-/nonexistent}"/log/*.log; do [ -f "$f" ] && { echo "== $f"; tail -n 15 "$f"; }; done
  return 0
}

# Cancels every job of this private cluster, waits for them to end, stops the daemons.
stop_slurm_cluster() {
  [ -n "${SLURM_DIR:-}" ] && [ -f "${SLURM_CONF:-}" ] || return 0
  if [ -f "$SLURM_DIR/run/slurmctld.pid" ]; then
    scancel --full --quiet --user=root 2>/dev/null || true
    for _ in $(seq 200); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
  fi
  stop_pid_file "$SLURM_DIR/run/slurmd.pid"
  stop_pid_file "$SLURM_DIR/run/slurmctld.pid"
  stop_pid_file "$SLURM_DIR/run/munged.pid"
}
