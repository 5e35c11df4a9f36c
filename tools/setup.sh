#!/usr/bin/env bash
# Shared set-up for the quick-start scripts: installs the Debian packages grainlab needs
# (only those missing), then configures and builds in Release. Source it, do not run it.
# procps: the tests signal a process group with its /bin/kill. OpenMPI: `mpirun -np R
# grainlab run` (docs/parallel-runs.md) and its tests.
set -euo pipefail

GRAINLAB_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
GRAINLAB_BUILD="${GRAINLAB_BUILD:-$GRAINLAB_ROOT/build}"
GRAINLAB_PACKAGES=(g++ cmake ninja-build libtomlplusplus-dev libcli11-dev libfmt-dev
                   nlohmann-json3-dev libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
                   libomp-dev libnlopt-cxx-dev python3 python3-numpy python3-matplotlib procps
                   libopenmpi-dev openmpi-bin)
# tools/fuzz.sh (the readers' fuzz targets) also needs clang and libFuzzer, which Debian ships
# in compiler-rt (libclang-rt-dev: libclang_rt.fuzzer-x86_64.a, only recommended by clang).
GRAINLAB_FUZZ_PACKAGES=(clang libclang-rt-dev)
# tools/test.sh also runs `grainlab campaign --scheduler slurm` against a real single-node
# Slurm (tests/tools/slurm_campaign_test.sh), which needs the controller, the node daemon and
# MUNGE, its authentication.
GRAINLAB_SLURM_PACKAGES=(slurm-wlm munge)

# The VTK reader of the verification tests needs Python's `vtk` module. Debian ships it in
# python3-vtk9 and, for ParaView users, in python3-paraview; the two conflict, so the one that
# is already importable is used and python3-vtk9 is installed only when neither is there.
"${GRAINLAB_SYSTEM_PYTHON:-/usr/bin/python3}" -c "import vtk" 2>/dev/null ||
    GRAINLAB_PACKAGES+=(python3-vtk9)

grainlab_install_packages() {
    local missing=()
    for p in "${GRAINLAB_PACKAGES[@]}" "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if [ ${#missing[@]} -gt 0 ]; then
        echo "Installing Debian packages: ${missing[*]}"
        local sudo=""
        [ "$(id -u)" -eq 0 ] || sudo="sudo"
        $sudo apt-get update -qq
        # --no-remove: the set-up never removes a package the machine has (apt-get stops
        # with its reason instead, e.g. a conflict with something already installed).
        if ! DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
                --no-remove "${missing[@]}"; then
            echo "error: could not install ${missing[*]} without removing installed packages;" \
                 "install them by hand or resolve the conflict apt-get reported above" >&2
            return 1
        fi
    fi
}

# GRAINLAB_TARGETS: the targets to build (space-separated; default: all).
grainlab_build() {
    local dir="${1:-$GRAINLAB_BUILD}"; shift || true
    local targets=()
    for t in ${GRAINLAB_TARGETS:-}; do targets+=(--target "$t"); done
    cmake -S "$GRAINLAB_ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
    cmake --build "$dir" -j "$(nproc)" "${targets[@]}"
}
