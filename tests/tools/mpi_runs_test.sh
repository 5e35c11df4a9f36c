#!/usr/bin/env bash
# `mpirun -np R grainlab run` writes the same files, byte for byte, as one process
# (docs/parallel-runs.md): a periodic cell under a stress servo, a cube in six mesh walls three
# of which are servo-controlled, and paper 001's cylinder (radius growth under a servo, a
# cylinder wall, a drained triaxial shear) and the demo (too small to split), each on 1, 2
# and 3 ranks (3 oversubscribed on a 2-core machine) with 1 and 2 threads per rank; on 2
# ranks, the cylinder's growth to a pressure that turns the walls' sweep from split to whole,
# paper 003's 2D ellipses and a periodic drained triaxial test with checkpoints by the clock. Then: a run interrupted on
# 2 ranks resumes on 1 (and one interrupted on 1 resumes on 2) to the files of an
# uninterrupted run; a sample too small to split says so and still runs; a rank killed stops
# the whole run within seconds.
# Usage: mpi_runs_test.sh GRAINLAB_BINARY SOURCE_DIR; exit 77 (skipped) without mpirun.
set -euo pipefail
BIN="$1"
EXAMPLES="$2/examples"
command -v mpirun >/dev/null || { echo "no mpirun: skipped"; exit 77; }
if [ "$(id -u)" -eq 0 ]; then  # OpenMPI refuses root unless told
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
export OMPI_MCA_rmaps_base_oversubscribe=1  # 3 ranks on 2 cores
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
export TMPDIR="$WORK"  # the ranks' scratch folders (a killed rank's stays behind) go with it
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Every file of folder $1 (the report left out: its figures carry the plotting library's
# metadata) is in folder $2 with the same bytes, and no more.
same_files() {
    local a="$1" b="$2" f
    if [ "$(cd "$a" && find . -type f | sort)" != "$(cd "$b" && find . -type f | sort)" ]; then
        fail "$b holds other files than $a"; return
    fi
    while IFS= read -r f; do
        cmp -s "$a/$f" "$b/$f" || fail "$b/$f differs from $a/$f"
    done < <(cd "$a" && find . -type f | sort)
}

# Runs scenario $1 into $2-* with the overrides that follow, on one process, then on ranks x
# threads 2x1, 2x2 and 3x1, and compares every folder with the first; the split must be real
# (with WHOLE=1: the sample too small to split, every rank running the loop whole).
check_ranks() {
    local scenario="$1" name="$2"; shift 2
    "$BIN" run "$scenario" --no-report -o "$name-1" "$@" 2>"$name-1.log" ||
        { fail "$name on one process: $(tail -2 "$name-1.log")"; return; }
    for layout in 2x1 2x2 3x1; do
        local ranks="${layout%x*}" threads="${layout#*x}" out="$name-$layout"
        mpirun -np "$ranks" "$BIN" run "$scenario" --no-report -o "$out" \
            --threads "$threads" "$@" 2>"$out.log" ||
            { fail "$name on $layout: $(tail -2 "$out.log")"; continue; }
        local said="pair loop is split over $ranks of $ranks ranks"
        [ "${WHOLE:-0}" = 1 ] && said="every rank runs it whole"
        grep -q "$said" "$out.log" ||
            fail "$name on $layout: not '$said' ($(grep split "$out.log"))"
        same_files "$name-1" "$out"
    done
    echo "$name: 1, 2x1, 2x2 and 3x1 compared; contacts per particle at the end:" \
         "$(tail -c 2000 "$name-1.log" | grep -o 'Z = [0-9.]*' | tail -1)"
}

small_grains=(--set sample.gas.count=2500 --set 'sample.gas.radius_min="0.25 mm"'
              --set 'sample.gas.radius_max="0.35 mm"')
dense_cell=("${small_grains[@]}" --set 'box.max=["10.5 mm", "10.5 mm", "10.5 mm"]'
            --set stages[0].steps=4000 --set stages[0].output_interval=500
            --set 'stages[0].cell.max_strain_rate="1000 /s"')
check_ranks "$EXAMPLES/periodic_triaxial.toml" cell "${dense_cell[@]}" \
    --set stages[1].steps=1500 --set stages[1].output_interval=250 \
    --set 'stages[1].cell.z.strain_rate="40 /s"'
# The demo (2,000 spheres: one chunk of the list, too few to split), shortened: a fast
# consolidation to a loose equilibrium, 2,000 steps of the drained shear.
WHOLE=1 check_ranks "$EXAMPLES/demo.toml" demo --set stages[0].steps=6000 \
    --set 'stages[0].cell.max_strain_rate="1000 /s"' --set stages[0].consolidate.stress_tolerance=0.5 \
    --set stages[0].consolidate.isotropy_tolerance=1 \
    --set stages[0].consolidate.unbalanced_force_ratio=1 --set stages[0].consolidate.kinetic_ratio=1 \
    --set stages[1].steps=2000 --set stages[1].output_interval=500
# The cube and the cylinder with VTK snapshots (particles and contacts) as well.
{ cat "$EXAMPLES/cube_mesh_walls.toml"; printf '[output]\nvtk_interval = 1500\n'; } > cube.toml
check_ranks cube.toml cube "${small_grains[@]}" \
    --set 'meshes[1].servo.max_speed="4 m/s"' --set 'meshes[3].servo.max_speed="4 m/s"' \
    --set 'meshes[5].servo.max_speed="4 m/s"' --set stages[0].steps=3000 \
    --set stages[0].output_interval=500
# Paper 001's cylinder, its stages shortened: growth (onset forces balanced), the servos of
# the top wall and the cylinder, a drained triaxial shear.
sed '/^\[\[stages\]\]/,$d' "$EXAMPLES/paper001_cylinder_linear.toml" > cylinder.toml
cat >> cylinder.toml <<'SCENARIO'
[output]
vtk_interval = 1000

[[stages]]
name = "grow"
steps = 2000
output_interval = 250
wall_servo = { top = { stress = "100 kPa", active = false }, cell = { stress = "100 kPa", active = false } }
[stages.grow]
factor = 1.25
rate = "600 /s"

[[stages]]
name = "squeeze"
steps = 1000
output_interval = 250
wall_servo = { top = { stress = "100 kPa", max_speed = "0.5 m/s" }, cell = { stress = "100 kPa", max_speed = "0.5 m/s" } }

[[stages]]
name = "shear"
protocol = "drained_triaxial"
steps = 1000
output_interval = 250
[stages.loading]
confining = "100 kPa"
axial_strain_rate = "20 /s"
[stages.stop]
axial_strain = 0.15
SCENARIO
check_ranks cylinder.toml cylinder

# A growth to a pressure that starts just above it: the radii cannot shrink below their start,
# so nothing grows and each rank sweeps its own particles' wall contacts, until the pressure
# falls below the target and every rank sweeps them all, reading the others' (frictional)
# wall histories. The pressure is never held to 1e-5 in the steps given: both runs fail alike
# (exit 3) and leave the same partial series.
{ sed '/^\[\[stages\]\]/,$d' "$EXAMPLES/paper001_cylinder_linear.toml"; cat <<'SCENARIO'
[[stages]]
name = "grow"
steps = 9000
output_interval = 500
wall_servo = { top = { stress = "100 kPa", active = false }, cell = { stress = "100 kPa", active = false } }
[stages.grow]
factor = 1.38
rate = "150 /s"

[[stages]]
name = "settle"
steps = 3000
output_interval = 100

[[stages]]
name = "regrow"
steps = 3000
output_interval = 100
[stages.grow]
pressure = "2.91 MPa"
rate = "50 /s"
stress_tolerance = 1e-5
SCENARIO
} > regrow.toml
regrow=(--no-report --set 'simulation.contact_onset="law"' --set materials[1].friction=0.5)
status_1=0 status_2=0
"$BIN" run regrow.toml -o regrow-1 "${regrow[@]}" 2>regrow-1.log || status_1=$?
mpirun -np 2 "$BIN" run regrow.toml -o regrow-2 "${regrow[@]}" 2>regrow-2.log || status_2=$?
[ "$status_1" = "$status_2" ] || fail "regrow: status $status_1 on one process, $status_2 on 2 ranks"
grep -q "split over 2 of 2 ranks" regrow-2.log || fail "regrow: the pair loop was not split"
same_files regrow-1 regrow-2
echo "regrow: the walls swept split, then whole, on 2 ranks compared (status $status_1)"

# Paper 003's 2D pluviation of ellipses (their own pair path, balanced onset forces), shortened.
"$BIN" run "$EXAMPLES/paper003_pluviation.toml" --no-report -o ellipses-1 \
    --set 'stages[0].time="0.1 s"' --set 'stages[1].time="0.05 s"' 2>ellipses-1.log
mpirun -np 2 "$BIN" run "$EXAMPLES/paper003_pluviation.toml" --no-report -o ellipses-2 \
    --set 'stages[0].time="0.1 s"' --set 'stages[1].time="0.05 s"' 2>ellipses-2.log ||
    fail "the ellipses on 2 ranks: $(tail -2 ellipses-2.log)"
grep -q "split over 2 of 2 ranks" ellipses-2.log || fail "the ellipses' pair loop was not split"
same_files ellipses-1 ellipses-2
echo "ellipses: 2D pluviation on 2 ranks compared"

# A drained triaxial test in the periodic cell saves checkpoints by the wall clock (every
# 0.05 s here), which shares the contact histories between the ranks: the first rank's clock
# decides for all, at the same step, and the files stay the same.
{ sed '/^\[\[stages\]\]/,$d' "$EXAMPLES/periodic_triaxial.toml"; cat <<'SCENARIO'
[output]
checkpoint_interval = "0.05 s"

[[stages]]
name = "consolidate"
steps = 4000
output_interval = 500
[stages.cell]
x = { stress = "500 kPa" }
y = { stress = "500 kPa" }
z = { stress = "500 kPa" }
max_strain_rate = "1000 /s"

[[stages]]
name = "shear"
protocol = "drained_triaxial"
steps = 2000
output_interval = 250
[stages.loading]
confining = "500 kPa"
axial_strain_rate = "20 /s"
[stages.stop]
axial_strain = 0.3
SCENARIO
} > axial.toml
axial_grains=("${small_grains[@]}" --set 'box.max=["10.5 mm", "10.5 mm", "10.5 mm"]')
"$BIN" run axial.toml --no-report -o axial-1 "${axial_grains[@]}" 2>axial-1.log
mpirun -np 2 "$BIN" run axial.toml --no-report -o axial-2 "${axial_grains[@]}" 2>axial-2.log ||
    fail "the axial test on 2 ranks: $(tail -2 axial-2.log)"
same_files axial-1 axial-2
echo "axial: checkpoints by the clock on 2 ranks compared"

# Interrupted in its second stage (after the first stage's state is saved), resumed with
# another number of ranks: the files of the uninterrupted run.
long_second=("${dense_cell[@]}" --set stages[1].steps=4000 --set stages[1].output_interval=500)
"$BIN" run "$EXAMPLES/periodic_triaxial.toml" --no-report -o whole "${long_second[@]}" 2>whole.log
interrupt_and_resume() {
    local out="$1" launch="$2" resume="$3"
    $launch "$BIN" run "$EXAMPLES/periodic_triaxial.toml" --no-report -o "$out" \
        "${long_second[@]}" 2>"$out.log" &
    local pid=$!
    for _ in $(seq 600); do [ -f "$out/sample-consolidate.state" ] && break; sleep 0.05; done
    kill -INT "$pid"
    wait "$pid" || true
    grep -q '"status": "interrupted"' "$out/summary.json" ||
        { fail "$out: not interrupted ($(tail -2 "$out.log"))"; return; }
    $resume "$BIN" run --resume "$out" --no-report 2>"$out-resume.log" ||
        { fail "$out resumed: $(tail -2 "$out-resume.log")"; return; }
    same_files whole "$out"
    echo "$out: interrupted with '$launch', resumed with '$resume', compared"
}
interrupt_and_resume two-then-one "mpirun -np 2" ""
interrupt_and_resume one-then-two "" "mpirun -np 2"

# Too small to split: said, and the same files all the same.
"$BIN" run "$EXAMPLES/cube_mesh_walls.toml" --no-report -o tiny-1 --set stages[0].steps=300 2>tiny-1.log
mpirun -np 4 "$BIN" run "$EXAMPLES/cube_mesh_walls.toml" --no-report -o tiny-4 \
    --set stages[0].steps=300 2>tiny-4.log || fail "a small sample on 4 ranks: $(tail -2 tiny-4.log)"
grep -q "split over 1 of 4 ranks" tiny-4.log || fail "4 ranks on a small sample: no word of it"
same_files tiny-1 tiny-4

# A rank killed: the launcher ends the run within seconds, with a failure status.
mpirun -np 2 "$BIN" run "$EXAMPLES/periodic_triaxial.toml" --no-report -o killed \
    "${small_grains[@]}" --set stages[0].steps=1000000 2>killed.log &
launcher=$!
sleep 2
victim=""
for p in $(pgrep -f "grainlab run .*-o killed" || true); do
    grep -qz '^OMPI_COMM_WORLD_RANK=1$' "/proc/$p/environ" 2>/dev/null && victim="$p"
done
if [ -z "$victim" ]; then
    fail "no rank 1 to kill"
    kill "$launcher" || true
else
    kill -KILL "$victim"
    start=$(date +%s)
    status=0
    for _ in $(seq 200); do kill -0 "$launcher" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$launcher" 2>/dev/null; then
        fail "rank 1 killed: the run still goes on after 20 s"
        kill -KILL "$launcher" || true
    fi
    wait "$launcher" || status=$?
    [ "$status" -ne 0 ] || fail "rank 1 killed: the launcher ended with status 0"
    echo "rank 1 killed: the run ended after $(( $(date +%s) - start )) s, status $status"
fi

[ "$failures" -eq 0 ] && echo "all MPI checks passed" || { echo "$failures MPI checks failed"; exit 1; }
