#!/usr/bin/env bash
# grainlab against the peer DEM codes on the same dense periodic packing, in one sitting:
# for every size and thread count the codes run one after the other, REPS rounds, and the
# medians are compared. Same packing (../shared/bench/peers/packings), contact law family
# (Hertz with Mindlin-type tangential history), friction, restitution, time step, skin and
# step counts; the differences that remain are listed in docs/performance.md. Then the cost
# per particle-step of grainlab from 1,000 to 1,000,000 particles: 1k, 10k, 80k, 270k, 1M,
# the 1,000 packing prepared by grainlab_bench --prepare (same kind as the peers': radii
# 0.9-1.1 mm, frictionless compression to 1 MPa, same material, time step and skin), the
# larger ones tilings of the peers' 10k packing.
# Installs what it needs (Debian packages) and writes only under $OUT and the build folder.
#
# usage: tools/bench-vs-peers.sh [SIZES]           default SIZES: "10000 50000"
#        SIZES="" tools/bench-vs-peers.sh          the cost curve only (no peer installed or run)
# env: REPS=3, THREADS="1 2", PEERS="lammps_hertzhist liggghts" (add lammps_granular, yade
#      if installed; WITH_YADE=1 installs it; PEERS="" runs grainlab alone),
#      OUT=/tmp/grainlab-vs-peers, SIZES (when no argument is given),
#      FLAT="prepared:1000 1x1x1 2x2x2 3x3x3 5x5x4" (the cost curve: KXxKYxKZ tiles the 10k
#      packing, prepared:N is an N-sphere packing made by grainlab_bench --prepare,
#      prepared:N:KXxKYxKZ its tiling), FLAT_STEPS=40 (timed steps of each point, at least
#      FLAT_WORK/N), FLAT_WORK=4000000 (particle-steps), PEERS_DIR=../shared/bench/peers,
#      GRAINLAB_TARGETS=grainlab_bench (what is built)
#      RANKS_SIZES (the sizes of the MPI lines; default SIZES; "" leaves them out)
# prints: MEDIAN <code> N=<n> threads=<t> <particle-steps/s>
#         RATIO <peer> N=<n> threads=<t> <grainlab / peer>
#         MEDIAN <code> N=<n> ranks=<r> <particle-steps/s>, RATIO <peer> N=<n> ranks=2 <ratio>
#         EFFICIENCY grainlab N=<n> ranks=1to2 <rate at 2 ranks / twice the rate at 1>
#         FLAT N=<n> threads=<t> ns_per_particle_step=<x> vs_smallest=<y> Z=<z>
#              pairs_per_particle=<p> source=<packing>
#         FLAT_SPREAD threads=<t> points=<k> max_over_min=<r>
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

SIZES=${1-${SIZES-"10000 50000"}}
REPS=${REPS:-3}
THREADS=${THREADS:-"1 2"}
PEERS=${PEERS:-"lammps_hertzhist liggghts"}
OUT=${OUT:-/tmp/grainlab-vs-peers}
FLAT=${FLAT-"prepared:1000 1x1x1 2x2x2 3x3x3 5x5x4"}
FLAT_STEPS=${FLAT_STEPS:-40}
FLAT_WORK=${FLAT_WORK:-4000000}
GRAINLAB_TARGETS=${GRAINLAB_TARGETS-grainlab_bench}
PEERS_DIR=${PEERS_DIR:-$GRAINLAB_ROOT/../shared/bench/peers}
PEERS_DIR=$(cd "$PEERS_DIR" && pwd)

peer_packages=()
if [ -n "${SIZES// }" ] && [ -n "${PEERS// }" ]; then
    peer_packages=(lammps liggghts openmpi-bin)
    [ "${WITH_YADE:-0}" = 1 ] && peer_packages+=(yade)
fi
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

# MPI: grainlab at 2 ranks (one thread each, the pair loop split between them,
# docs/parallel-runs.md) against itself at 1 rank and against the peers at 2 ranks (LAMMPS and
# LIGGGHTS are MPI codes: run_peers.sh starts them with mpirun -np 2), side by side in rounds.
grainlab_ranks_rate() {  # N ranks -> particle-steps/s of one run
    mpirun --allow-run-as-root --bind-to core -np "$2" "$bench" "$1" \
        --packings "$PEERS_DIR/packings" --threads 1 \
        | grep '^RESULT' | tee -a "$OUT/grainlab.log" | field particle_steps_per_s
}
if [ -n "${RANKS_SIZES=$SIZES}" ] && command -v mpirun >/dev/null; then
    for n in $RANKS_SIZES; do
        declare -A ranked=()
        for r in $(seq 1 "$REPS"); do
            ranked[1]+="$(grainlab_rate "$n" 1) "
            ranked[2]+="$(grainlab_ranks_rate "$n" 2) "
            for peer in $PEERS; do ranked[$peer]+="$(peer_rate "$peer" "$n" 2) "; done
        done
        one=$(echo "${ranked[1]}" | tr ' ' '\n' | grep . | median)
        two=$(echo "${ranked[2]}" | tr ' ' '\n' | grep . | median)
        echo "MEDIAN grainlab N=$n ranks=1 $one"
        echo "MEDIAN grainlab N=$n ranks=2 $two"
        awk -v a="$one" -v b="$two" -v n="$n" \
            'BEGIN{printf "EFFICIENCY grainlab N=%s ranks=1to2 %.3f\n", n, b / (2 * a)}'
        for peer in $PEERS; do
            p=$(echo "${ranked[$peer]}" | tr ' ' '\n' | grep . | median)
            echo "MEDIAN $peer N=$n ranks=2 $p"
            awk -v g="$two" -v p="$p" -v peer="$peer" -v n="$n" \
                'BEGIN{printf "RATIO %s N=%s ranks=2 %.3f\n", peer, n, g / p}'
        done
    done
fi

# Cost per particle-step against size: the 10k packing tiled (the same contact network per
# particle at every size) and a prepared packing of the same kind below 10k; at least
# FLAT_WORK particle-steps each. The points run in rounds, every point once per round, so
# that a slower spell of this shared machine falls on all of them alike; median of REPS
# rounds. Z and the pairs per particle show that the points are comparable.
flat_point() {  # entry -> sets flat_n and flat_args
    local entry=$1 size tiling=1x1x1 k
    case $entry in
        prepared:*)
            IFS=: read -r _ size tiling <<< "$entry"
            tiling=${tiling:-1x1x1}
            flat_args=("$size" --prepare --replicate "$tiling") ;;
        *)  size=10000 tiling=$entry
            flat_args=(10000 --replicate "$tiling") ;;
    esac
    [[ $tiling == *x* ]] || tiling="${tiling}x${tiling}x${tiling}"
    flat_n=$size
    for k in ${tiling//x/ }; do flat_n=$((flat_n * k)); done
}
for t in $THREADS; do
    declare -A flat_rates=() flat_first=()
    for r in $(seq 1 "$REPS"); do
        for entry in $FLAT; do
            flat_point "$entry"
            steps=$(( (FLAT_WORK + flat_n - 1) / flat_n ))
            [ "$steps" -ge "$FLAT_STEPS" ] || steps=$FLAT_STEPS
            line=$(OMP_NUM_THREADS=$t "$bench" "${flat_args[@]}" --packings "$PEERS_DIR/packings" \
                       --threads "$t" --untimed 20 --timed "$steps" | grep '^RESULT')
            echo "$line" >> "$OUT/grainlab.log"
            [ -n "${flat_first[$entry]:-}" ] || flat_first[$entry]=$line
            flat_rates[$entry]+="$(echo "$line" | field particle_steps_per_s) "
        done
    done
    smallest="" flat_all="" points=0
    for entry in $FLAT; do
        first=${flat_first[$entry]}
        ns=$(echo "${flat_rates[$entry]}" | tr ' ' '\n' | grep . | median |
                 awk '{printf "%.2f", 1e9 / $1}')
        [ -n "$smallest" ] || smallest=$ns
        awk -v n="$(echo "$first" | field N)" -v t="$t" -v ns="$ns" -v s="$smallest" \
            -v z="$(echo "$first" | field Z)" \
            -v pairs="$(echo "$first" | field pairs_per_particle)" \
            -v src="$(echo "$first" | field source)" \
            'BEGIN{printf "FLAT N=%s threads=%s ns_per_particle_step=%s vs_smallest=%.3f Z=%.3f pairs_per_particle=%.3f source=%s\n", n, t, ns, ns / s, z, pairs, src}'
        flat_all+=" $ns"
        points=$((points + 1))
    done
    echo "$flat_all" | tr ' ' '\n' | grep . | sort -g | awk -v t="$t" -v k="$points" \
        '{v[NR]=$1} END{if (NR) printf "FLAT_SPREAD threads=%s points=%s max_over_min=%.3f\n", t, k, v[NR] / v[1]}'
done
