#!/bin/bash
# SiloCSD on a Slurm cluster: one large scene per array task on many ranks (here 2 nodes x 32),
# e.g. the silo 4x the paper's width (box_w 136: 30,400 grains) or its grains halved (grain_d
# 0.5 at box_w 68: the same). The task is inputs/slurm.sbatch's (the same runner, requeue on the
# time limit, resume from the newest restart, on any number of ranks); this file only asks for
# the resources and sets the decomposition. docs/beyond.md has the costs measured and predicted.
#
#   cd /path/to/SiloCSD
#   mkdir -p runs/slurm
#   # the width study's circle at W = 6 d, L = 6.3 d: 5 replicas of box_w 136
#   N=$(python3 inputs/sweep --count --shape circle --W 6 --L 6.3 --replicas 5)
#   sbatch --array=1-$N --export=ALL,SELECT="--shape circle --W 6 --L 6.3 --replicas 5",SET="--set box_w=136" \
#          inputs/slurm-large.sbatch
#   # other sizes: SET="--set box_w=68" (7,600 grains: 16 ranks are enough, --nodes=1 --ntasks=16),
#   # SET="--set grain_d=0.5" (7,600 grains, twice the steps per time unit)
#
# Decomposition: PY rows of columns (in.silo's py; the columns follow from the ranks), and the
# cuts moved to even out the grains at every settle check and restart (balance 1, balance_dims
# xy), so the ranks over the draining top of the pile hand their share on instead of idling.
# With 64 ranks on box_w 136, 8 x 8: a rank's domain about 17 d x 34 d, ~500 grains. Fewer ranks
# per scene use the cores better (the halo's share grows as a rank's grains shrink, docs/beyond.md):
# --nodes=1 --ntasks=16 --export=...,PY=4 gives ~1,900 grains a rank, and more scenes at once.
#
#SBATCH --job-name=silocsd-large
#SBATCH --nodes=2
#SBATCH --ntasks=64
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=500M
#SBATCH --time=2-00:00:00
#SBATCH --output=runs/slurm/%x-%A_%a.out
#SBATCH --open-mode=append
#SBATCH --signal=B:USR1@300
#SBATCH --requeue

export RANKS=${RANKS:-${SLURM_NTASKS:-64}}
PY=${PY:-8}
# SET (the scene) first: the decomposition is no part of the scene (a resume may change it)
export SET="${SET:-} --set py=$PY --set balance=1 --set balance_dims=xy"
# the same task as inputs/slurm.sbatch (its #SBATCH lines are comments here); exec keeps this
# shell's PID, so Slurm's USR1 and TERM reach its traps
exec bash "${SILO_REPO:-${SLURM_SUBMIT_DIR:-$PWD}}/inputs/slurm.sbatch"
