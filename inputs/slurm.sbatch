#!/bin/bash
# SiloCSD on a Slurm cluster: the grid as a job array, one scene per array task, run by the
# same runner as on a workstation (inputs/sweep), so a finished scene is skipped and an
# interrupted one (time limit, pre-emption, node failure) continues from its newest restart.
#
#   cd /path/to/SiloCSD
#   mkdir -p runs/slurm
#   N=$(python3 inputs/sweep --count)                 # 243 scenes in inputs/grid.tsv
#   sbatch --array=1-$N%64 inputs/slurm.sbatch        # at most 64 tasks at a time
#   # a subset, or the paper's stiff grains (pass the same SELECT/SET to --count):
#   N=$(python3 inputs/sweep --count --shape circle,triangle --replicas 5)
#   sbatch --array=1-$N --export=ALL,SELECT="--shape circle,triangle --replicas 5",SET="--set kn=2e8" \
#          --time=1-00:00:00 inputs/slurm.sbatch
#   # tables and plots once the array is over (csd must be on PATH, or give --csd):
#   sbatch --dependency=afterany:<array job id> --wrap "python3 inputs/sweep --analysis-only"
#   # progress at any time, from the login node:
#   python3 inputs/sweep --list | cut -f3 | sort | uniq -c
#
# Soft grains (kn = 2e5, the default) take minutes per scene; kn = 2e8 about 16x more
# (docs/scenes.md). A task near its time limit is sent SIGUSR1 120 s before the end (--signal),
# stops LAMMPS and requeues itself; the next start resumes the scene. scancel (SIGTERM) stops
# LAMMPS too but leaves the task cancelled: resubmit it (sbatch --array=K) to resume the scene.
# Tested on a one-node cluster: inputs/tests/test_slurm.py.
#
#SBATCH --job-name=silocsd
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=04:00:00
#SBATCH --output=runs/slurm/%x-%A_%a.out
#SBATCH --open-mode=append
#SBATCH --signal=B:USR1@120
#SBATCH --requeue

set -u
# environment: LAMMPS with the SiloCSD styles and MPI (adapt to the site), e.g.
#   module load openmpi python/3
#   export SILO_LMP=$HOME/SiloCSD/build/lammps-plugin/lmp_silo
REPO=${SILO_REPO:-${SLURM_SUBMIT_DIR:-$PWD}}
RUNS=${RUNS:-runs}                 # run directory (shared file system)
SELECT=${SELECT:-}                 # sweep selection, the same for every task
SET=${SET:-}                       # in.silo variables, e.g. "--set kn=2e8"
RANKS=${RANKS:-1}                  # MPI ranks per scene: also set --ntasks to it
TASK=${SLURM_ARRAY_TASK_ID:?submit as a job array (sbatch --array=1-N)}

cd "$REPO" || exit 1
export OMP_NUM_THREADS=1
# shellcheck disable=SC2086  # SELECT and SET are word lists
python3 inputs/sweep $SELECT $SET --task "$TASK" --runs "$RUNS" --mode serial \
    --ranks "$RANKS" --mpirun "${SILO_MPIRUN:-srun}" --no-analysis --progress-every 300 &
pid=$!
# shellcheck disable=SC2317  # invoked by the traps
stop() {
  kill -TERM "$pid" 2>/dev/null   # the runner stops LAMMPS and records the invocation
  wait "$pid"
}
# shellcheck disable=SC2317
requeue() {
  stop
  scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
  exit 0
}
# the time limit's warning requeues; scancel's SIGTERM must not (a requeue would undo the cancel)
trap requeue USR1
trap 'stop; exit 143' TERM
wait "$pid"
rc=$?
# rc 0: scene done; 1: failed (scene.failed says why) or unfinished
exit $rc
