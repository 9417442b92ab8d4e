#!/bin/bash
# The experiment report, after the array job has ended:
#   sbatch --dependency=afterok:ARRAY_JOB_ID slurm/report.sbatch DIR [report options]
# Writes DIR/report/ (`snakebot report DIR`). Single task; no MPI.
#SBATCH --job-name=snakebot-report
#SBATCH --ntasks=1
#SBATCH --time=00:30:00
#SBATCH --open-mode=append
#SBATCH --output=snakebot-report-%j.out
set -uo pipefail
export SNAKEBOT_HOME=${SNAKEBOT_HOME:-${SLURM_SUBMIT_DIR:-$PWD}}
dir=${1:?usage: sbatch slurm/report.sbatch DIR [report options]}
shift
exec "${SNAKEBOT:-$SNAKEBOT_HOME/build/app/snakebot}" report "$dir" "$@"
