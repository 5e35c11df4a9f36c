#!/usr/bin/env bash
# Builds grainlab in Release and runs the dense periodic packing benchmark (bench/) on the
# packings shared with the peer codes (../shared/bench/peers, see its README). Prints one
# `RESULT ...` line per run (particle-steps/s of the timed stage, bytes per particle,
# contacts per particle, neighbour-list builds, ledger balance error). Writes nothing in
# the repository except the build folder.
#
# usage: tools/bench.sh [SIZES]            default SIZES: "10000 50000 200000"
#   10000, 50000: the shared packings dense_N (untimed/timed steps from their json files).
#   200000: the 50,000 packing tiled 2 x 2 x 1 (no cubic tiling of the 10k or 50k packing
#           gives 200,000; the peers' 100k figures are a 2 x 1 x 1 tiling of the same 50k).
#   any other N: dense_N from the packing folder, if it exists there.
# env: REPS=3 (runs per size and thread count), THREADS="1" (engine threads; needs an
#      OpenMP build of the engine), PACKINGS=<folder of dense_N.csv/json>,
#      STEPS_200K=500 (timed steps of the 200k run: 1e8 particle-steps), GRAINLAB_BUILD.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

SIZES=${1:-"10000 50000 200000"}
REPS=${REPS:-3}
THREADS=${THREADS:-1}
PACKINGS=${PACKINGS:-$GRAINLAB_ROOT/../shared/bench/peers/packings}
STEPS_200K=${STEPS_200K:-500}

grainlab_install_packages
grainlab_build
bench="$GRAINLAB_BUILD/grainlab_bench"
[ -x "$bench" ] || { echo "bench.sh: $bench was not built" >&2; exit 1; }

for size in $SIZES; do
    case $size in
        200000) args=(50000 --replicate 2x2x1 --timed "$STEPS_200K") ;;
        *) args=("$size") ;;
    esac
    for threads in $THREADS; do
        OMP_NUM_THREADS=$threads "$bench" "${args[@]}" --packings "$PACKINGS" \
            --threads "$threads" --repeat "$REPS"
    done
done
