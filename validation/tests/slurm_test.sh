#!/usr/bin/env bash
# --engine slurm against a real Slurm: starts a one-node cluster on this machine (munged, slurmctld
# and slurmd with a generated slurm.conf in a temporary folder, on free ports), runs a study through
# it, cancels one run's task midway (scancel), resubmits, and checks that the collected table
# equals that of --engine local on the same study (wall times aside). Stops the daemons at the end.
# Exit 77 (ctest: skipped), saying why, only where the daemons cannot be installed or started.
#   slurm_test.sh BENDCAP_VALIDATE STUDY
set -u
validate="$1" study="$2"
skip() { echo "SKIP: $*"; exit 77; }
for p in munged mungekey slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$p" > /dev/null || PATH="$PATH:/usr/sbin" command -v "$p" > /dev/null ||
    skip "$p is not installed (scripts/install_deps.sh installs slurmctld slurmd slurm-client munge)"
done
export PATH="$PATH:/usr/sbin"
[ "$(id -u)" -eq 0 ] || skip "slurmd runs jobs as their user only when started as root; run as root (CI does)"
work="$(mktemp -d)"
stop() {
  # Our jobs first (a failed test may leave some), so that no job step outlives the daemons.
  if [ -n "${SLURM_CONF:-}" ]; then
    scancel --user="$(id -un)" 2> /dev/null
    for _ in $(seq 100); do
      [ -z "$(squeue -h 2> /dev/null)" ] && break
      sleep 0.2
    done
  fi
  for d in slurmd slurmctld munged; do
    [ -f "$work/run/$d.pid" ] && kill "$(cat "$work/run/$d.pid")" 2> /dev/null
  done
  sleep 1
  rm -rf "$work"
}
trap stop EXIT
fail() { echo "FAIL: $*"; for f in "$work"/log/*; do echo "--- $f"; tail -5 "$f"; done; exit 1; }
ms() { echo $(( $(date +%s%N) / 1000000 )); }
table() { sed 's/,[^,]*$//' "$1/study.csv"; }  # study.csv without wall_seconds
mkdir -p "$work"/{munge,run,log,state,spool}
chmod 700 "$work/munge"

mungekey -c -k "$work/munge/munge.key" > /dev/null 2>&1 || skip "mungekey cannot create a key"
munged --key-file="$work/munge/munge.key" --socket="$work/run/munge.socket" --pid-file="$work/run/munged.pid" \
  --log-file="$work/log/munged.log" --seed-file="$work/munge/seed" -f 2> "$work/log/munged.err" ||
  skip "munged cannot start: $(cat "$work/log/munged.err")"
host="$(hostname -s)"
port=$((20000 + RANDOM % 20000))
cat > "$work/slurm.conf" << CONF
ClusterName=bendcaptest
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$work/run/munge.socket
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
KillWait=5
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF" 2> "$work/log/slurmctld.err" || skip "slurmctld cannot start: $(cat "$work/log/slurmctld.err")"
slurmd -f "$SLURM_CONF" 2> "$work/log/slurmd.err" || skip "slurmd cannot start: $(cat "$work/log/slurmd.err")"
for _ in $(seq 100); do
  [ "$(sinfo -h -o %T 2> /dev/null)" = "idle" ] && break
  sleep 0.2
done
[ "$(sinfo -h -o %T 2> /dev/null)" = "idle" ] || skip "the one-node cluster did not come up: $(sinfo 2>&1; tail -3 "$work/log/slurmctld.log")"

# Waits (at most 10 min) until none of the jobs $1 is queued or running.
wait_for_jobs() {
  for _ in $(seq 3000); do
    [ -z "$(squeue -h -j "$1" 2> /dev/null)" ] && return 0
    sleep 0.2
  done
  fail "jobs $1 did not end: $(squeue)"
}
jobs_of() { tail -1 "$work/s/slurm/jobs.txt" | sed -E 's/.*array ([0-9-]+) tasks.*collect ([0-9]+)$/\1 \2/'; }

start=$(ms)
"$validate" --study "$study" --out "$work/local" --jobs "$(nproc)" --quiet > "$work/local.out" 2>&1 || fail "local study: $(cat "$work/local.out")"
local_ms=$(( $(ms) - start ))

"$validate" --study "$study" --engine slurm --time 00:10:00 --out "$work/u" > "$work/u.out" 2>&1 ||
  fail "submission: $(cat "$work/u.out")"
start=$(ms)
wait_for_jobs "$(tail -1 "$work/u/slurm/jobs.txt" | sed -E 's/.*array ([0-9]+) tasks.*collect ([0-9]+)$/\1,\2/')"
slurm_ms=$(( $(ms) - start ))
[ "$(table "$work/local")" = "$(table "$work/u")" ] || fail "the Slurm study's table differs from the local one"

"$validate" --study "$study" --engine slurm --time 00:10:00 --out "$work/s" > "$work/s1.out" 2>&1 ||
  fail "submission: $(cat "$work/s1.out")"
read -r array collect <<< "$(jobs_of)"
grep -q "tasks 4" "$work/s/slurm/jobs.txt" || fail "not 4 tasks submitted: $(cat "$work/s/slurm/jobs.txt")"
second="$work/s/runs/G0.05-kappa_hat0.02"
for _ in $(seq 1200); do  # a few rows into the second run
  [ "$(cat "$second/timeseries.csv" 2> /dev/null | wc -l)" -ge 4 ] && break
  sleep 0.05
done
[ -s "$second/timeseries.csv" ] || fail "the second run did not start under Slurm"
scancel "${array}_1" || fail "scancel ${array}_1"
wait_for_jobs "$array,$collect"
[ -f "$work/s/study.csv" ] || fail "the collecting job wrote no table: $(cat "$work/s/slurm/1/collect-"*.out)"
grep -q "^G0.05-kappa_hat0.02,0.05,0.02,complete," "$work/s/study.csv" && fail "the cancelled run is complete in the table"
[ "$(grep -c ',complete,' "$work/s/study.csv")" = 3 ] || fail "not 3 complete runs after the cancel: $(cat "$work/s/study.csv")"

"$validate" --study "$study" --engine slurm --time 00:10:00 --out "$work/s" > "$work/s2.out" 2>&1 ||
  fail "resubmission: $(cat "$work/s2.out")"
grep -q "^submission 2: .* tasks 1: 0=G0.05-kappa_hat0.02;" "$work/s/slurm/jobs.txt" ||
  fail "the resubmission is not the cancelled run alone: $(cat "$work/s/slurm/jobs.txt")"
read -r array collect <<< "$(jobs_of)"
wait_for_jobs "$array,$collect"
[ "$(table "$work/local")" = "$(table "$work/s")" ] || fail "the Slurm study's table differs from the local one:
$(diff <(table "$work/local") <(table "$work/s"))"
printf "slurm: 4 runs as a job array, one cancelled and resubmitted alone; the collected table equals the local one\n"
echo "  wall time of the study: local --jobs $(nproc) $local_ms ms; Slurm, from submission to the collected table, $slurm_ms ms"
