#!/bin/bash
# A stand-in for Slurm's srun in the sweep test: SLURM_NTASKS ranks via mpirun.
if [ "${SLURM_NTASKS:-1}" -gt 1 ]; then exec $DRUM_MPIRUN -np "$SLURM_NTASKS" "$@"; fi
exec "$@"
