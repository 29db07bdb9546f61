#!/usr/bin/env bash
# lamrun bench --slurm (docs/campaigns.md) against a real Slurm cluster: this script starts a
# single-node cluster on the machine (munged, slurmctld and slurmd from Debian's munge and
# slurm-wlm, with a generated slurm.conf, private ports and every path under a temporary
# directory), runs a small campaign through it as a job array, checks that the merged results
# equal a local run with the same seed and that --merge rebuilds them, and stops the daemons.
set -u
lamrun=$(realpath "$1")
failures=0
total=0
dir=$(mktemp -d /tmp/lam-slurm-XXXXXX)
stop_cluster() {
  for pid in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [[ -f $pid ]] && kill "$(cat "$pid")" 2>/dev/null
  done
  sleep 1
  rm -rf "$dir"
}
trap stop_cluster EXIT
check() {  # check NAME CONDITION-COMMAND...
  local name=$1
  shift
  total=$((total + 1))
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; failures=$((failures + 1)); fi
}

for tool in munged mungekey slurmctld slurmd sbatch sinfo; do
  command -v "$tool" > /dev/null || { echo "FAIL: $tool is missing (scripts/install-deps.sh installs munge and slurm-wlm)"; exit 1; }
done
[[ $(id -u) -eq 0 ]] || { echo "FAIL: the test cluster runs its daemons as root (SlurmUser=root)"; exit 1; }

# The cluster: this host as controller and only node, with its CPUs and memory.
mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/munge"
host=$(hostname -s)
port=$((30000 + RANDOM % 20000))
cat > "$dir/slurm.conf" <<CONF
ClusterName=lamtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
NodeName=$host CPUs=$(nproc) RealMemory=$(awk '/MemTotal/ {print int($2 / 1024) - 512}' /proc/meminfo) State=UNKNOWN
PartitionName=lam Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
mungekey -c -k "$dir/munge/munge.key" > /dev/null
chmod 400 "$dir/munge/munge.key"
munged --force -S "$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" --pid-file="$dir/munge/munged.pid" \
  --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed"
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 60); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 0.5
done
check cluster_up bash -c "sinfo -h -o %t | grep -q idle"

# The same campaign through Slurm and locally, with the same seed.
campaign=examples/campaigns/table_2_6.act
"$lamrun" bench "$campaign" --trials 1 --seed 3 --backend kinematic --slurm --chunk 3 --partition lam --out "$dir/slurm-run" > "$dir/slurm-run.log" 2>&1
check slurm_ran          grep -q "^table_2_6: [0-9]* of 10 trials succeeded" "$dir/slurm-run.log"
check slurm_array        grep -q "^#SBATCH --array=1-4$" "$dir/slurm-run/slurm/job.sh"
check slurm_chunk_logs   test -f "$dir/slurm-run/slurm/chunk-4.log"
"$lamrun" bench "$campaign" --trials 1 --seed 3 --backend kinematic -j 2 -q --out "$dir/local-run"
# Everything but the wall times.
same() { diff <(cut -d, -f1-7 "$1") <(cut -d, -f1-7 "$2") > /dev/null; }
check slurm_equals_local same "$dir/slurm-run/results.csv" "$dir/local-run/results.csv"
mv "$dir/slurm-run/results.csv" "$dir/slurm-run/results.first.csv"
"$lamrun" bench --merge "$dir/slurm-run" -q
check merge_rebuilds     same "$dir/slurm-run/results.first.csv" "$dir/slurm-run/results.csv"
check merge_json         grep -q '"campaign": "table_2_6"' "$dir/slurm-run/results.json"

echo "$((total - failures)) passed, $failures failed"
[[ $failures -eq 0 ]]
