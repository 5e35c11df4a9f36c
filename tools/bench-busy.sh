#!/usr/bin/env bash
# How the engine's threads fare on a busy machine (issue: threads that spin while they wait
# take the cores others need). Times the dense 10,000-sphere benchmark (tools/bench.sh) at 1
# and 2 threads, alone and beside a competing copy of itself of the same size, under a
# bounded spin (GOMP_SPINCOUNT=10000), GNU OpenMP's default spin (GOMP_SPINCOUNT=300000) and
# grainlab's own policy, a sleep at once (OMP_WAIT_POLICY=passive, engine/threads.hpp; the
# benchmark binary does not set it itself). Prints one
# `BUSY policy=... threads=... load=idle|busy wall_s=...` line per case (the median of REPS).
#
# usage: tools/bench-busy.sh            env: REPS=3, TIMED=2000 (timed steps), GRAINLAB_BUILD
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
REPS=${REPS:-3}
TIMED=${TIMED:-2000}
grainlab_install_packages
grainlab_build
bench="$GRAINLAB_BUILD/grainlab_bench"
packings="$GRAINLAB_ROOT/../shared/bench/peers/packings"

# Wall seconds of one benchmark run with the environment assignments given first.
one_run() {
    local threads=$1; shift
    local start end
    start=$(date +%s.%N)
    env "$@" "$bench" 10000 --packings "$packings" --threads "$threads" --timed "$TIMED" \
        >/dev/null
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" 'BEGIN {printf "%.3f\n", b - a}'
}

median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

for policy in GOMP_SPINCOUNT=10000 GOMP_SPINCOUNT=300000 OMP_WAIT_POLICY=passive; do
    vars=("$policy")
    for threads in 1 2; do
        for load in idle busy; do
            times=()
            for _ in $(seq "$REPS"); do
                if [ "$load" = busy ]; then
                    # The competing job: the same benchmark, as long again, started first.
                    env "${vars[@]}" "$bench" 10000 --packings "$packings" --threads "$threads" \
                        --timed $((TIMED * 3)) >/dev/null &
                    competitor=$!
                    sleep 1
                fi
                times+=("$(one_run "$threads" "${vars[@]}")")
                [ "$load" = busy ] && { kill "$competitor" 2>/dev/null || true; wait "$competitor" 2>/dev/null || true; }
            done
            printf '%s\n' "${times[@]}" | median |
                xargs printf 'BUSY policy=%s threads=%s load=%s wall_s=%s\n' "$policy" "$threads" "$load"
        done
    done
done
