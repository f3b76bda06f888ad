#!/bin/bash
# Example Slurm batch script: one auvtune campaign over many nodes.
#   sbatch scripts/cluster/campaign.sbatch configs/campaigns/paper.json
# Each task is an MPI rank; each rank runs --jobs threads (one per CPU of its task). Rank 0 hands
# out the runs and writes the rows file, the summary and the figures; the others only simulate.
# A job cut short by its time limit resumes: resubmit with RESUME=--resume.
#SBATCH --job-name=auvtune-campaign
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=4
#SBATCH --cpus-per-task=16
#SBATCH --time=02:00:00
#SBATCH --output=auvtune-campaign-%j.log
set -euo pipefail
campaign=${1:?usage: sbatch campaign.sbatch CAMPAIGN.json [OUT]}
out=${2:-results/campaigns}
# srun starts the ranks through Slurm's PMI (PMIx with Debian's OpenMPI); `mpirun` works as well
srun --mpi=pmix auvtune campaign "$campaign" --out "$out" --jobs "${SLURM_CPUS_PER_TASK}" --progress ${RESUME:-}
