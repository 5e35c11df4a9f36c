#!/usr/bin/env bash
# `grainlab campaign --scheduler slurm` against a real Slurm: a single-node cluster (MUNGE,
# slurmctld, slurmd) started here in a scratch folder, on free ports, and stopped at the end.
# A four-variant campaign of examples/periodic_gas.toml (friction x count, two variants with
# more spheres than fit, so invalid) submitted as a job array with --wait gives
# results.csv and main_effects.csv byte-identical to the local process pool's; submitted
# without --wait, --collect reports the variants still queued as pending and, once the array
# has ended, the same files again; a second submission while the first is queued is refused;
# the tasks of an array cancelled before they ran are failed once it has left the queue; the
# [slurm] table's resources reach the array script and Slurm accepts them; a bad [slurm]
# value and a missing sbatch are exit 2 with a message.
# Needs root (the daemons) and slurm-wlm and munge (tools/test.sh installs them): without
# them it reports itself skipped (exit 77).
#
# usage: tests/tools/slurm_campaign_test.sh GRAINLAB_BINARY
set -uo pipefail
GRAINLAB="$1"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
for tool in slurmctld slurmd munged sbatch squeue sinfo; do
    command -v "$tool" >/dev/null || { echo "SKIP: $tool not installed (slurm-wlm, munge)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "SKIP: the Slurm daemons need root"; exit 77; }

T="$(mktemp -d /tmp/grainlab-slurm.XXXXXX)"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
stop_daemons() {
    scancel --user=root 2>/dev/null
    sleep 1
    for pid in "$T"/slurmd.pid "$T"/slurmctld.pid "$T"/munge/munged.pid; do
        [ -f "$pid" ] && kill "$(cat "$pid")" 2>/dev/null
    done
    sleep 1
    rm -rf "$T"
}
trap stop_daemons EXIT

# --- a single-node cluster --------------------------------------------------------------
mkdir -p "$T"/{state,spool,munge}
chmod 700 "$T/munge"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
munged --force --key-file="$T/munge/munge.key" --socket="$T/munge/munge.socket" \
       --pid-file="$T/munge/munged.pid" --log-file="$T/munge/munged.log" \
       --seed-file="$T/munge/seed" || { echo "FAIL: munged did not start"; exit 1; }
read -r port_ctld port_d < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
node="$(hostname -s)"
cat > "$T/slurm.conf" <<CONF
ClusterName=grainlabtest
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
SlurmctldPort=$port_ctld
SlurmdPort=$port_d
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=lab Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
slurmctld -f "$SLURM_CONF" || { echo "FAIL: slurmctld did not start"; exit 1; }
slurmd -f "$SLURM_CONF" || { echo "FAIL: slurmd did not start"; cat "$T/slurmd.log"; exit 1; }
for _ in $(seq 60); do
    [ "$(sinfo -h -o %t 2>/dev/null)" = "idle" ] && break
    sleep 0.5
done
[ "$(sinfo -h -o %t)" = "idle" ] || { echo "FAIL: the node is not idle"; sinfo; cat "$T"/slurm*.log; exit 1; }

# --- the campaign -----------------------------------------------------------------------
W="$T/work"
mkdir -p "$W"
campaign_text() {  # the [slurm] table's lines
    cat <<TOML
[campaign]
scenario = "$ROOT/examples/periodic_gas.toml"
design = "full_factorial"
[[factors]]
name = "friction"
key = "materials[0].friction"
levels = [0.1, 0.5]
[[factors]]
name = "count"
key = "sample.gas.count"
levels = [30, 100000]
[slurm]
$1
TOML
}
campaign_text 'partition = "lab"
time = "10:00"
options = ["--nice=0"]' > "$W/c.toml"
cd "$W"

timeout 200 "$GRAINLAB" campaign c.toml -o local --jobs 2 --no-report >/dev/null 2>local.log
[ $? -eq 4 ] || fail "local campaign: expected exit 4 (two invalid variants)"

timeout 200 "$GRAINLAB" campaign c.toml -o waited --scheduler slurm --wait --no-report >/dev/null 2>waited.log
status=$?
[ $status -eq 4 ] || { fail "slurm --wait: exit $status, expected 4"; cat waited.log; }
grep -q "Slurm job [0-9]* (4 tasks, 1 cpus each)" waited.log || fail "no job id on stderr"
cmp -s local/results.csv waited/results.csv || fail "results.csv differs from the local pool's"
cmp -s local/main_effects.csv waited/main_effects.csv || fail "main_effects.csv differs"
grep -q '^01,0.1,30,complete,0,' waited/results.csv || fail "variant 01 not complete"
grep -q '^02,0.1,100000,invalid,2,".*only' waited/results.csv || fail "variant 02's error not kept"
for line in "#SBATCH --array=0-3" "#SBATCH --cpus-per-task=1" "#SBATCH --partition=lab" \
            "#SBATCH --time=10:00" "#SBATCH --nice=0"; do
    grep -qx -- "$line" waited/slurm/array.sh || fail "array.sh lacks '$line'"
done
/usr/bin/python3 - waited/campaign.json <<'PY' || fail "campaign.json lacks the Slurm job"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["scheduler"]["kind"] == "slurm" and s["scheduler"]["job_id"].isdigit()
assert [v["status"] for v in s["variants"]] == ["complete", "invalid", "complete", "invalid"]
PY

# Without --wait: queued behind a job that holds every CPU, the variants are pending.
blocker=$(sbatch --parsable --cpus-per-task="$(nproc)" --wrap "sleep 30" --output=/dev/null)
timeout 200 "$GRAINLAB" campaign c.toml -o queued --scheduler slurm --no-report >/dev/null 2>queued.log
[ $? -eq 0 ] || { fail "slurm without --wait: expected exit 0 once queued"; cat queued.log; }
timeout 200 "$GRAINLAB" campaign c.toml -o queued --collect --no-report >/dev/null 2>collect1.log
[ $? -eq 4 ] || fail "--collect while queued: expected exit 4"
grep -q "0 of 4 variants finished" collect1.log || { fail "queued variants counted finished"; cat collect1.log; }
[ "$(grep -c ',pending,' queued/results.csv)" -eq 4 ] || fail "queued variants not pending"
timeout 200 "$GRAINLAB" campaign c.toml -o queued --scheduler slurm --no-report >/dev/null 2>again.log
[ $? -eq 2 ] || fail "a second submission while the first is queued: expected exit 2"
grep -q "is still queued or running" again.log || { fail "no message for the second submission"; cat again.log; }
# An array cancelled before its tasks ran: once it has left the queue, its variants failed.
timeout 200 "$GRAINLAB" campaign c.toml -o cancelled --scheduler slurm --no-report >/dev/null 2>&1
scancel "$(tr -d '\n' < cancelled/slurm/job_id)"
sleep 2
timeout 200 "$GRAINLAB" campaign c.toml -o cancelled --collect --no-report >/dev/null 2>cancel.log
[ $? -eq 4 ] || fail "--collect of a cancelled array: expected exit 4"
[ "$(grep -c ',failed,' cancelled/results.csv)" -eq 4 ] || { fail "cancelled tasks not failed"; cat cancelled/results.csv; }
grep -q "ended without this task's exit status" cancelled/results.csv || fail "no reason for the cancelled tasks"
scancel "$blocker"
job=$(tr -d '\n' < queued/slurm/job_id)
for _ in $(seq 120); do
    [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
    sleep 0.5
done
timeout 200 "$GRAINLAB" campaign c.toml -o queued --collect --no-report >/dev/null 2>collect2.log
[ $? -eq 4 ] || fail "--collect after the array: expected exit 4"
grep -q "4 of 4 variants finished" collect2.log || { fail "not every variant finished"; cat collect2.log; }
cmp -s local/results.csv queued/results.csv || fail "collected results.csv differs from the local pool's"

# Bad use: a [slurm] value that is not one sbatch word; no sbatch on PATH.
campaign_text 'time = "1 hour"' > bad.toml
timeout 200 "$GRAINLAB" campaign bad.toml -o bad --scheduler slurm 2>bad.log >/dev/null
[ $? -eq 2 ] || fail "a bad [slurm] time: expected exit 2"
grep -q "slurm.time" bad.log || { fail "the bad key is not named"; cat bad.log; }
PATH=/nonexistent "$GRAINLAB" campaign c.toml -o nosbatch --scheduler slurm 2>nosbatch.log >/dev/null
[ $? -eq 2 ] || fail "no sbatch: expected exit 2"
grep -q "sbatch not found" nosbatch.log || { fail "no sbatch: no message"; cat nosbatch.log; }

[ $failures -eq 0 ] && echo "slurm campaign: all checks passed"
exit $((failures > 0))
