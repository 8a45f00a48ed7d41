#!/usr/bin/env bash
# A NeuroLoop run with its brain spread over the nodes of a Slurm cluster: one MPI rank per
# socket, the rank's threads on that socket's cores. Rank 0 also runs the world, cameras,
# transfer functions and outputs, so give it the node it needs (its run directory is written
# where it runs: a shared file system, or copy it back).
#
#   sbatch tools/slurm_neuroloop.sh scenes/coba.yaml [more neuroloop run options]
#
#SBATCH --job-name=neuroloop
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=2          # ranks per node: one per socket
#SBATCH --cpus-per-task=16           # threads per rank: the cores of a socket
#SBATCH --mem=0                      # all of each node's memory (a rank keeps its share of the synapses)
#SBATCH --time=01:00:00
#SBATCH --output=neuroloop-%j.log
set -euo pipefail

scene=${1:?usage: sbatch tools/slurm_neuroloop.sh SCENE.yaml [run options]}
shift

# OpenMPI's mpirun reads the allocation from Slurm: one rank per socket, each bound to the
# cores it is given, which its threads then use (--threads, which is also the default: a rank
# counts the cores it is bound to, and builds its synapses on as many); --report-bindings shows
# the result
mpirun --map-by "ppr:${SLURM_NTASKS_PER_NODE}:node:PE=${SLURM_CPUS_PER_TASK}" --bind-to core --report-bindings \
    build/neuroloop run "$scene" --threads "$SLURM_CPUS_PER_TASK" \
    --out "runs/$(basename "$scene" .yaml)-$SLURM_JOB_ID" "$@"
