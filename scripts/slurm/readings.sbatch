#!/bin/bash
# The readings sweep (`uavcover reproduce --readings SET`, docs/reproduction.md) split across an
# array, then merged by the same script submitted without an array. Task i of an array 1-N runs the
# readings at positions k of SET with (k - 1) mod N + 1 = i (`--shard i/N`) on the task's CPUs and
# writes $OUT/shard-i/; the merge job checks every shard.json (all of 1..N there once, finished, the
# same sweep) and writes $MERGED, the unsharded sweep's files (the pheromone band's two runs run there).
#   jobid=$(sbatch --parsable --array=1-8 scripts/slurm/readings.sbatch)
#   sbatch --dependency=afterany:$jobid scripts/slurm/readings.sbatch
# Environment (the same for the array and the merge): UAVCOVER (default build/uavcover), OUT
# (default results/readings-shards), MERGED (default $OUT/merged), READINGS (default ofat), RUNS
# (MMAS seeds 1..RUNS, default 10), DATA_DIR (folder holding tsplib/), EXTRA (more reproduce
# options, split on spaces, e.g. "--nn-only" or "--iterations 200").
#SBATCH --job-name=uavcover-readings
#SBATCH --cpus-per-task=4
#SBATCH --mem=4G
#SBATCH --time=04:00:00
#SBATCH --output=readings-%A_%a.log
set -euo pipefail
UAVCOVER=${UAVCOVER:-build/uavcover}
OUT=${OUT:-results/readings-shards}
read -r -a extra <<<"${EXTRA:-}"
data=()
if [[ -n ${DATA_DIR:-} ]]; then data=(--data-dir "$DATA_DIR"); fi
sweep=(reproduce --readings "${READINGS:-ofat}" --runs "${RUNS:-10}" --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet)
if [[ -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
  shopt -s nullglob
  shards=("$OUT"/shard-*)
  if ((${#shards[@]} == 0)); then
    echo "readings: no shard folders $OUT/shard-*" >&2
    exit 2
  fi
  exec "$UAVCOVER" "${sweep[@]}" --merge "${shards[@]}" --out "${MERGED:-$OUT/merged}" "${data[@]}" "${extra[@]}"
fi
if [[ ${SLURM_ARRAY_TASK_MIN:-} != 1 || ${SLURM_ARRAY_TASK_MAX:-} != "${SLURM_ARRAY_TASK_COUNT:-}" ]]; then
  echo "readings: the array must be 1-N, got tasks $SLURM_ARRAY_TASK_MIN..$SLURM_ARRAY_TASK_MAX" \
       "($SLURM_ARRAY_TASK_COUNT tasks)" >&2
  exit 2
fi
exec "$UAVCOVER" "${sweep[@]}" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --out "$OUT/shard-$SLURM_ARRAY_TASK_ID" "${data[@]}" "${extra[@]}"
