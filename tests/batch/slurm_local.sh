# A single-node SLURM cluster under a temporary folder, for tests and benchmarks on one machine
# (Debian 12's slurm-wlm 22.05, as root or any user, no systemd, no munge: auth/none). Source
# this file, then `slurm_local_start CPUS [GPUS]` (exports SLURM_CONF and SLURM_LOCAL_DIR) and
# `slurm_local_stop` (scancel, then the daemons by PID; a zombie counts as stopped; returns 1
# when one would not stop). The node declares CPUS cores and GPUS (2, at most 4) GPUs, gres on
# character devices that are always there (/dev/null, /dev/zero, ...), so `--gres=gpu:1` job
# scripts run unchanged.
SLURM_LOCAL_PIDS=()

slurm_local_alive() {  # a process that is gone or a zombie counts as stopped
  local state
  state=$(awk '/^State:/ {print $2}' "/proc/$1/status" 2>/dev/null) || return 1
  [ -n "$state" ] && [ "$state" != Z ]
}

slurm_local_stop() {
  local pid any left=0
  [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ] && timeout 5 scancel --quiet --user="$(id -un)" 2>/dev/null
  for pid in "${SLURM_LOCAL_PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  for _ in $(seq 50); do
    any=0
    for pid in "${SLURM_LOCAL_PIDS[@]}"; do slurm_local_alive "$pid" && any=1; done
    [ $any = 0 ] && break
    sleep 0.1
  done
  for pid in "${SLURM_LOCAL_PIDS[@]}"; do slurm_local_alive "$pid" && kill -KILL "$pid" 2>/dev/null; done
  for pid in "${SLURM_LOCAL_PIDS[@]}"; do wait "$pid" 2>/dev/null; done
  for pid in "${SLURM_LOCAL_PIDS[@]}"; do slurm_local_alive "$pid" && { echo "slurm_local: daemon $pid is still running"; left=1; }; done
  SLURM_LOCAL_PIDS=()
  [ "${KEEP_SLURM_DIR:-0}" = 1 ] || { [ -n "${SLURM_LOCAL_DIR:-}" ] && rm -rf "$SLURM_LOCAL_DIR"; }
  return $left
}

slurm_local_start() {
  local cpus=${1:-4} gpus=${2:-2} T ctld_port slurmd_port user_name state=""
  T=$(mktemp -d /tmp/phasecast-slurm-XXXXXX)
  export SLURM_LOCAL_DIR=$T
  read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
  user_name=$(id -un)
  mkdir -p "$T/state" "$T/spool" "$T/logs"
  # proctrack/linuxproc and task/none: no cgroups in a container. CR_Core: with memory
  # tracking on, tasks would run one at a time. config_overrides: the node has the CPUs the
  # file says, whatever the machine has. MinJobAge and batch_sched_delay keep sbatch --wait
  # from polling at 8-32 s.
  cat > "$T/slurm.conf" <<CONF
ClusterName=phasecast-local
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user_name
SlurmdUser=$user_name
AuthType=auth/none
CredType=cred/none
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
ReturnToService=2
MinJobAge=4
SchedulerParameters=batch_sched_delay=0
GresTypes=gpu
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus Boards=1 SocketsPerBoard=1 CoresPerSocket=$cpus ThreadsPerCore=1 RealMemory=2000 Gres=gpu:$gpus State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=30 State=UP
CONF
  local devices=(/dev/null /dev/zero /dev/full /dev/urandom)
  echo "Name=gpu File=$(IFS=,; echo "${devices[*]:0:$gpus}")" > "$T/gres.conf"
  export SLURM_CONF=$T/slurm.conf
  slurmctld -D -f "$SLURM_CONF" > "$T/slurmctld.stdout" 2>&1 &
  SLURM_LOCAL_PIDS+=($!)
  slurmd -D -N localhost -f "$SLURM_CONF" > "$T/slurmd.stdout" 2>&1 &
  SLURM_LOCAL_PIDS+=($!)
  for _ in $(seq 150); do
    state=$(timeout 2 sinfo -h -o %T 2>/dev/null | head -1)
    [ "$state" = idle ] && return 0
    sleep 0.1
  done
  tail -5 "$T/slurmctld.log" "$T/slurmd.log" 2>/dev/null
  echo "slurm_local: the node never became idle (state '$state')"
  return 1
}
