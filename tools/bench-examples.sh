#!/usr/bin/env bash
# Time to result: runs the examples as written and prints, per example, the wall time, the
# steps, particle-steps/s, whether every stage met its own end, and the largest inertia
# number of each shearing stage; for the demo and paper 000's cube, the steps a fixed-rate
# shear needs against the automatic rate to the same strain (docs/performance.md, "Time to
# result"). Writes its runs under a scratch folder (removed at the end), nothing in the
# repository except the build folder.
#
# usage: tools/bench-examples.sh [EXAMPLES]   default: every examples/*.toml, by name
# env: THREADS=1 (engine threads), GRAINLAB_BUILD, KEEP=1 (keep the scratch folder).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

THREADS=${THREADS:-1}
grainlab_install_packages
grainlab_build
binary="$GRAINLAB_BUILD/grainlab"
cd "$GRAINLAB_ROOT"
if [ $# -gt 0 ]; then examples=("$@"); else
    examples=(); for f in examples/*.toml; do examples+=("$(basename "$f" .toml)"); done
fi
scratch=$(mktemp -d)
[ "${KEEP:-0}" = 1 ] || trap 'rm -rf "$scratch"' EXIT

# run NAME OUTDIR [--set ...]: one run, its wall time in OUTDIR/wall_s.
run() {
    local name=$1 out=$2; shift 2
    local start
    start=$(date +%s.%N)
    if ! "$binary" run "examples/$name.toml" -o "$out" --no-report --threads "$THREADS" "$@" \
            >"$out.log" 2>&1; then
        echo "bench-examples.sh: $name failed, see its log:" >&2
        tail -5 "$out.log" >&2
        return 1
    fi
    echo "$start $(date +%s.%N)" >"$out/wall_s"
}

for name in "${examples[@]}"; do
    run "$name" "$scratch/$name"
done
# The fixed-rate counterparts: the demo at its written 4 /s against the automatic rate, and
# paper 000's cube at the paper's 1 mm/s platen cap (counted, not run: tens of millions of
# steps).
for name in "${examples[@]}"; do
    case $name in
        demo) run demo "$scratch/demo-auto" --set 'stages[1].loading.axial_strain_rate="auto"' ;;
    esac
done
/usr/bin/python3 tools/bench_examples.py "$scratch" "${examples[@]}"
