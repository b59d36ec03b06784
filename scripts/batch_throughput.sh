#!/usr/bin/env bash
# Throughput of `phasecast batch` (docs/PERFORMANCE.md): every ACDC patient x all phases at
# SIZE, with --jobs 1, 2, 4 on this machine, then as 1..4 array tasks under a single-node SLURM
# (tests/batch/slurm_local.sh) with --gres=gpu:1 per task. Prints items/min and pictures/min.
#   usage: scripts/batch_throughput.sh PHASECAST DATA_DIR [SIZE=512x512] [JOBS="1 2 4"] [SHARDS="1 2 3 4"]
set -euo pipefail
PHASECAST=$(realpath "$1")
DATA=$(realpath "$2")
SIZE=${3:-512x512}
JOBS=${4:-1 2 4}
SHARDS=${5:-1 2 3 4}
W=$(mktemp -d /tmp/phasecast-throughput-XXXXXX)
trap 'rm -rf "$W"' EXIT
{
  echo "id,input"
  for p in $(ls -d "$DATA"/mr-4d-acdc/patient*/ | sort); do n=$(basename "$p"); echo "$n,$p${n}_4d.nii.gz"; done
} > "$W/items.csv"
echo "{\"defaults\": {\"size\": \"$SIZE\", \"phases\": \"all\"}, \"items\": \"items.csv\"}" > "$W/cohort.json"
items=$(($(wc -l < "$W/items.csv") - 1))
pictures() { find "$W/out" -name 'phase_*.png' | wc -l; }
report() {  # label seconds
  python3 -c "import sys; s=float(sys.argv[2]); i=int(sys.argv[3]); p=int(sys.argv[4]); print(f'{sys.argv[1]:<22} {s:7.1f} s  {60*i/s:6.2f} items/min  {60*p/s:7.1f} pictures/min')" \
    "$1" "$2" "$items" "$(pictures)"
}
echo "$items items x all phases at $SIZE; $(nproc) CPUs; $("$PHASECAST" --version)"
for j in $JOBS; do
  rm -rf "$W/out"
  t0=$(date +%s.%N)
  "$PHASECAST" batch "$W/cohort.json" --out "$W/out" --jobs "$j" --quiet
  report "--jobs $j" "$(python3 -c "print($(date +%s.%N) - $t0)")"
done
[ -z "$SHARDS" ] && exit 0
source "$(dirname "$0")/../tests/batch/slurm_local.sh"
trap 'slurm_local_stop; rm -rf "$W"' EXIT
slurm_local_start 4 4
printf '#!/bin/bash\nexec "%s" batch "%s" --out "%s" --resume --quiet\n' "$PHASECAST" "$W/cohort.json" "$W/out" > "$W/task.sbatch"
for n in $SHARDS; do
  rm -rf "$W/out"
  t0=$(date +%s.%N)
  sbatch --wait --quiet --array=0-$((n - 1)) --gres=gpu:1 --cpus-per-task=1 \
    --output="$SLURM_LOCAL_DIR/logs/%A_%a.out" --error="$SLURM_LOCAL_DIR/logs/%A_%a.err" "$W/task.sbatch"
  report "SLURM, $n task(s)" "$(python3 -c "print($(date +%s.%N) - $t0)")"
  "$PHASECAST" batch "$W/cohort.json" --out "$W/out" --summarize 2>/dev/null || echo "  (not every item done)"
done
