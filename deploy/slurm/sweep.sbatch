#!/bin/bash
# One owcomm sweep as a Slurm job array: task i runs shard i of SHARDS and writes
# $OUT/shard-i.jsonl; a job depending on the array merges them (docs/sweeps.md, "Slurm"):
#
#   jid=$(sbatch --parsable deploy/slurm/sweep.sbatch)
#   sbatch --dependency=afterok:${jid%%;*} --wrap 'owcomm merge runs/sweep/shard-*.jsonl --out runs/sweep/sweep.jsonl'
#
# Validated by parsing (ctest -R DeployManifests: the array covers exactly the shards the command
# uses) only; not run on a Slurm cluster, nor locally with bash.
#SBATCH --job-name=owcomm-sweep
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=owcomm-sweep-%A_%a.log
set -euo pipefail

SHARDS=8  # the number of tasks of --array above: 0-7
OWCOMM=${OWCOMM:-owcomm}
SCENARIO=${SCENARIO:-/usr/local/share/owcomm/scenarios/standing.yaml}
GRID=${GRID:-seed=1..64}
OUT=${OUT:-$PWD/runs/sweep}

mkdir -p "$OUT"
"$OWCOMM" sweep "$SCENARIO" --grid "$GRID" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" --out "$OUT/shard-$SLURM_ARRAY_TASK_ID.jsonl"
