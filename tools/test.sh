#!/usr/bin/env bash
# The whole test suite: the Release build with every test (unit and verification, and the
# Slurm campaign test on a single-node Slurm it starts itself), then the
# unit tests once more under AddressSanitizer + UndefinedBehaviorSanitizer (the long
# verification runs would take too long there), then a short run of the readers' fuzz
# targets (tools/fuzz.sh). Exits non-zero on any failure.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
grainlab_install_packages "${GRAINLAB_SLURM_PACKAGES[@]}"
grainlab_build
(cd "$GRAINLAB_BUILD" && ctest --output-on-failure -j "$(nproc)" --timeout 600)

echo "== sanitizer build (ASan + UBSan) =="
SAN_BUILD="$GRAINLAB_ROOT/build-sanitize"
# -O1 and line tables (AddressSanitizer asks for -O1 or more): the same checks, less than half
# the build time of -O2 -g (engine/simulation.cpp: 65 s against 166 s), the tests about as
# fast (56 s against 52 s).
cmake -S "$GRAINLAB_ROOT" -B "$SAN_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DGRAINLAB_SANITIZE=ON -DGRAINLAB_BUILD_BENCH=OFF \
      >/dev/null
cmake --build "$SAN_BUILD" -j "$(nproc)" --target grainlab grainlab_unit_tests
(cd "$SAN_BUILD" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "$(nproc)" --timeout 900 -L unit)

echo "== fuzz targets of the readers (libFuzzer, ASan + UBSan) =="
"$GRAINLAB_ROOT/tools/fuzz.sh"
