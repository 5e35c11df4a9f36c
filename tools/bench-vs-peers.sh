#!/usr/bin/env bash
# grainlab against the peer DEM codes on the same dense periodic packing, in one sitting:
# for every size and thread count the codes run one after the other, REPS rounds, and the
# medians are compared. Same packing (../shared/bench/peers/packings), contact law family
# (Hertz with Mindlin-type tangential history), friction, restitution, time step, skin and
# step counts; the differences that remain are listed in docs/performance.md. Then the cost
# per particle-step of grainlab on replicated packings from 10,000 to 1,000,000 particles.
# Installs what it needs (Debian packages) and writes only under $OUT and the build folder.
#
# usage: tools/bench-vs-peers.sh [SIZES]           default SIZES: "10000 50000"
# env: REPS=3, THREADS="1 2", PEERS="lammps_hertzhist liggghts" (add lammps_granular, yade
#      if installed; WITH_YADE=1 installs it), OUT=/tmp/grainlab-vs-peers,
#      FLAT="1x1x1 2x2x2 3x3x3 5x5x4" (tilings of the 10k packing for the cost curve),
#      FLAT_STEPS=40 (timed steps of each tiling), PEERS_DIR=../shared/bench/peers
# prints: MEDIAN <code> N=<n> threads=<t> <particle-steps/s>
#         RATIO <peer> N=<n> threads=<t> <grainlab / peer>
#         FLAT N=<n> threads=<t> ns_per_particle_step=<x> vs_smallest=<y>
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

SIZES=${1:-"10000 50000"}
REPS=${REPS:-3}
THREADS=${THREADS:-"1 2"}
PEERS=${PEERS:-"lammps_hertzhist liggghts"}
OUT=${OUT:-/tmp/grainlab-vs-peers}
FLAT=${FLAT:-"1x1x1 2x2x2 3x3x3 5x5x4"}
FLAT_STEPS=${FLAT_STEPS:-40}
PEERS_DIR=${PEERS_DIR:-$GRAINLAB_ROOT/../shared/bench/peers}
PEERS_DIR=$(cd "$PEERS_DIR" && pwd)

peer_packages=(lammps liggghts openmpi-bin)
[ "${WITH_YADE:-0}" = 1 ] && peer_packages+=(yade)
grainlab_install_packages "${peer_packages[@]}"
grainlab_build
bench="$GRAINLAB_BUILD/grainlab_bench"
mkdir -p "$OUT"

median() { sort -g | awk '{v[NR]=$1} END{if (NR%2) print v[(NR+1)/2]; else print (v[NR/2]+v[NR/2+1])/2}'; }
field() { sed -n "s/.*[ ]$1=\([^ ]*\).*/\1/p"; }

grainlab_rate() {  # N threads -> particle-steps/s of one run
    OMP_NUM_THREADS=$2 "$bench" "$1" --packings "$PEERS_DIR/packings" --threads "$2" \
        | grep '^RESULT' | tee -a "$OUT/grainlab.log" | field particle_steps_per_s
}
peer_rate() {  # code N cores -> particle-steps/s of one run (run_peers.sh, writes under $OUT)
    local csv="$OUT/peer-$1-$2-$3.csv"
    rm -f "$csv"
    CODES=$1 CORES=$3 OUT="$OUT/peers" OUTCSV="$csv" "$PEERS_DIR/run_peers.sh" "$2" 1 >/dev/null 2>&1
    tail -n 1 "$csv" | cut -d, -f8
}

declare -A rates
for n in $SIZES; do
    for t in $THREADS; do
        for r in $(seq 1 "$REPS"); do
            rates[grainlab,$n,$t]+="$(grainlab_rate "$n" "$t") "
            for peer in $PEERS; do rates[$peer,$n,$t]+="$(peer_rate "$peer" "$n" "$t") "; done
        done
        g=$(echo "${rates[grainlab,$n,$t]}" | tr ' ' '\n' | grep . | median)
        echo "MEDIAN grainlab N=$n threads=$t $g"
        for peer in $PEERS; do
            p=$(echo "${rates[$peer,$n,$t]}" | tr ' ' '\n' | grep . | median)
            echo "MEDIAN $peer N=$n threads=$t $p"
            awk -v g="$g" -v p="$p" -v peer="$peer" -v n="$n" -v t="$t" \
                'BEGIN{printf "RATIO %s N=%s threads=%s %.3f\n", peer, n, t, g / p}'
        done
    done
done

# Cost per particle-step against size: the 10k packing tiled (the same contact network per
# particle at every size), few timed steps for the large tilings, median of REPS runs.
for t in $THREADS; do
    smallest=""
    for tiling in $FLAT; do
        lines=$(OMP_NUM_THREADS=$t "$bench" 10000 --packings "$PEERS_DIR/packings" --threads "$t" \
                    --replicate "$tiling" --untimed 20 --timed "$FLAT_STEPS" --repeat "$REPS" |
                    grep '^RESULT')
        echo "$lines" >> "$OUT/grainlab.log"
        n=$(echo "$lines" | head -n 1 | field N)
        ns=$(echo "$lines" | field particle_steps_per_s | median | awk '{printf "%.2f", 1e9 / $1}')
        [ -n "$smallest" ] || smallest=$ns
        awk -v n="$n" -v t="$t" -v ns="$ns" -v s="$smallest" \
            'BEGIN{printf "FLAT N=%s threads=%s ns_per_particle_step=%s vs_smallest=%.3f\n", n, t, ns, ns / s}'
    done
done
