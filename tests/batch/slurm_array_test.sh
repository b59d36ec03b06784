#!/usr/bin/env bash
# The single-node SLURM integration test of `phasecast batch`: starts slurmctld and slurmd
# (Debian's slurm-wlm, auth/none, no munge) under a temporary folder, submits the cohort as a
# job array (`sbatch --array=0-3 --gres=gpu:1`, one output and error file per task), merges
# with --summarize, and checks that every output exists exactly once, that the summary is
# right, and that a resubmission with --resume renders nothing. Stops the daemons by PID (a
# zombie counts as stopped) whatever happens. Exit 77 (skipped) without SLURM or the data.
#   usage: slurm_array_test.sh PHASECAST_BINARY DATA_DIR
set -u
PHASECAST=$1
DATA=$2
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

for tool in slurmctld slurmd sbatch sinfo squeue scancel python3; do
  command -v "$tool" >/dev/null 2>&1 || skip "$tool not installed (scripts/packages.txt: slurmctld slurmd slurm-client)"
done
[ -d "$DATA/mr-4d-acdc" ] || skip "no ACDC data in $DATA/mr-4d-acdc (set PHASECAST_DATA_DIR)"

source "$(dirname "$0")/slurm_local.sh"
trap 'slurm_local_stop || exit 1' EXIT
trap 'exit 1' INT TERM
slurm_local_start 4 || fail "no single-node SLURM"
T=$SLURM_LOCAL_DIR
mkdir -p "$T/out"

# Six patients over four array tasks: shards of 2, 2, 1 and 1 items.
mapfile -t PATIENTS < <(ls -d "$DATA"/mr-4d-acdc/patient*/ | sort | head -6)
[ ${#PATIENTS[@]} -ge 4 ] || skip "fewer than 4 ACDC patients in $DATA"
{
  echo "id,input"
  for p in "${PATIENTS[@]}"; do n=$(basename "$p"); echo "$n,$p${n}_4d.nii.gz"; done
} > "$T/items.csv"
echo '{"defaults": {"size": "32x32", "phases": "0,1"}, "items": "items.csv"}' > "$T/cohort.json"
cat > "$T/render.sbatch" <<JOB
#!/bin/bash
#SBATCH --job-name=phasecast-batch
#SBATCH --requeue
exec "$PHASECAST" batch "$T/cohort.json" --out "$T/out" --resume
JOB

submit() {
  timeout 60 sbatch --wait --quiet --array=0-3 --gres=gpu:1 --cpus-per-task=1 \
    --output="$T/logs/%x-%A_%a.out" --error="$T/logs/%x-%A_%a.err" "$T/render.sbatch"
}
started=$(date +%s.%N)
submit || { tail -n 5 "$T"/logs/*.err; fail "the array job failed"; }
echo "array of 4 tasks over ${#PATIENTS[@]} items: $(python3 -c "print(round($(date +%s.%N) - $started, 1))") s"
"$PHASECAST" batch "$T/cohort.json" --out "$T/out" --summarize || fail "--summarize says not every item is done"

# Every output exactly once, nothing else.
expected=$(for p in "${PATIENTS[@]}"; do n=$(basename "$p"); printf '%s\n' "$n/done.json" "$n/phase_000.png" "$n/phase_001.png"; done | sort)
actual=$(cd "$T/out" && find . -type f ! -path './shards/*' ! -name summary.json | sed 's|^\./||' | sort)
[ "$expected" = "$actual" ] || { diff <(echo "$expected") <(echo "$actual"); fail "the outputs are not the expected set"; }
[ "$(ls "$T/out/shards" | sort | tr '\n' ' ')" = "shard-0-of-4.json shard-1-of-4.json shard-2-of-4.json shard-3-of-4.json " ] ||
  fail "expected one record per array task: $(ls "$T/out/shards")"
[ "$(ls "$T"/logs/*.out | wc -l)" = 4 ] && [ "$(ls "$T"/logs/*.err | wc -l)" = 4 ] || fail "expected an output and an error file per task"
python3 - "$T/out/summary.json" ${#PATIENTS[@]} "done" <<'PY' || fail "the merged summary is wrong"
import json, sys
s = json.load(open(sys.argv[1])); n = int(sys.argv[2]); want = sys.argv[3]
t = s["totals"]
assert t["items"] == n and t[want] == n and t["failed"] == 0 and t["missing"] == 0, t
assert all(i["status"] == want for i in s["items"]), s["items"]
PY
before=$(cd "$T/out" && sha256sum */done.json */*.png)

# Resubmitted (as a requeue would): every item verifies, nothing is rendered again.
submit || fail "the resubmitted array job failed"
"$PHASECAST" batch "$T/cohort.json" --out "$T/out" --summarize || fail "--summarize after the resubmission"
python3 - "$T/out/summary.json" ${#PATIENTS[@]} "skipped" <<'PY' || fail "the resubmission rendered again"
import json, sys
s = json.load(open(sys.argv[1])); n = int(sys.argv[2]); want = sys.argv[3]
t = s["totals"]
assert t["items"] == n and t[want] == n and t["failed"] == 0 and t["missing"] == 0, t
PY
after=$(cd "$T/out" && sha256sum */done.json */*.png)
[ "$before" = "$after" ] || fail "done.json or pictures changed on the resubmission"
echo "PASS: every output once, the summary right, nothing rendered on resubmission"
