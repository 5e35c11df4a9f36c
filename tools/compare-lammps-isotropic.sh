#!/usr/bin/env bash
# grainlab against LAMMPS on the isotropic compression of the shared 10,000-sphere periodic
# packing (../shared/bench/peers/packings/dense_10000): Hertz-Mindlin, mu = 0.25, no damping
# (the codes' dashpot formulas differ; the tangential law is what is compared), each axis
# compressed at a true strain rate of 5 /s (inertia number about 5e-4) to 0.5 % volumetric
# strain. LAMMPS runs gran/hertz/history (the total tangential form) with fix deform remap v
# from the affine velocity field; grainlab runs `tangential = "total"` and `"incremental"`.
# Prints p and q of both codes at every output step and exits 1 when the total form differs
# from LAMMPS by more than 0.5 % in p or q at the end. Installs LAMMPS from Debian if missing;
# writes under $OUT (default /tmp/grainlab-lammps-isotropic), nothing in the repository
# except the build folder.
#
# usage: tools/compare-lammps-isotropic.sh        env: OUT, PACKINGS, RATE (1/s), STEPS, EVERY
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

OUT=${OUT:-/tmp/grainlab-lammps-isotropic}
PACKINGS=${PACKINGS:-$GRAINLAB_ROOT/../shared/bench/peers/packings}
RATE=${RATE:-5}        # 1/s per axis, compression
STEPS=${STEPS:-1667}   # 3 x 5 /s x 1667 x 2e-7 s = 0.5 % volumetric strain
EVERY=${EVERY:-333}

grainlab_install_packages lammps
grainlab_build
mkdir -p "$OUT"
data="$PACKINGS/pack_10000.lmp.data"
side=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['periodic_box_m'][0])" \
       "$PACKINGS/dense_10000.json")

lmp -in "$GRAINLAB_ROOT/tools/lammps/isotropic_compression.in" -var data "$data" \
    -var rate "-$RATE" -var steps "$STEPS" -var every "$EVERY" \
    -log "$OUT/lammps.log" -screen none -nocite

for form in total incremental; do
    cat > "$OUT/$form.toml" <<TOML
# The shared packing compressed isotropically (tools/compare-lammps-isotropic.sh).
[simulation]
law = "hertz_mindlin"
tangential = "$form"
time_step = "2e-7 s"
skin = "0.2 mm"
[[materials]]
name = "glass"
density = 2650
shear_modulus = "29 GPa"
poisson_ratio = 0.2
friction = 0.25
[box]
min = [0, 0, 0]
max = [$side, $side, $side]
[sample]
csv = "$PACKINGS/dense_10000.csv"
allow_overlap = true   # the packing is prestressed (about 0.87 MPa)
[[stages]]
name = "compress"
steps = $STEPS
output_interval = $EVERY
[stages.cell]
x = { strain_rate = "$RATE /s" }
y = { strain_rate = "$RATE /s" }
z = { strain_rate = "$RATE /s" }
TOML
    "$GRAINLAB_BUILD/grainlab" run --no-report "$OUT/$form.toml" -o "$OUT/$form" 2> "$OUT/$form.log"
done

/usr/bin/python3 "$GRAINLAB_ROOT/tools/compare_lammps_isotropic.py" "$OUT/lammps.log" \
    "$OUT/total/compress.csv" "$OUT/incremental/compress.csv"
