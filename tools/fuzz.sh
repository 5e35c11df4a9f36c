#!/usr/bin/env bash
# The fuzz targets of the readers of user files (fuzz/, docs/ARCHITECTURE.md, Fuzzing): builds
# them with clang (libFuzzer, ASan, UBSan) in build-fuzz/ and runs each for a fixed number of
# executions from its corpus in fuzz/corpus/. Exits non-zero on any finding: a crash, a
# sanitizer report, an exception other than InputError, a hang (-timeout), a leak or a huge
# allocation (-rss_limit_mb); the input that caused it is kept in build-fuzz/findings/.
#
#   tools/fuzz.sh                     every target, the short runs of tools/test.sh
#   tools/fuzz.sh 1000000             every target, a million executions each
#   tools/fuzz.sh 1000000 stl state   only those targets
#   GRAINLAB_FUZZ_RUNS=N              the executions per target when no count is given
#   GRAINLAB_FUZZ_JOBS=N              targets run at once (default: the number of cores)
#
# New inputs the runs find go to a scratch folder, never into fuzz/corpus/; to keep some,
# merge them in by hand (docs/ARCHITECTURE.md, Fuzzing).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
grainlab_install_packages "${GRAINLAB_FUZZ_PACKAGES[@]}"

all_targets=(scenario_toml particle_csv stl state)
# Executions per target for the short run: about 15 s each on one core of a 2-core machine.
declare -A default_runs=([scenario_toml]=20000 [particle_csv]=45000 [stl]=50000 [state]=25000)
runs="${GRAINLAB_FUZZ_RUNS:-}"
if [ $# -gt 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then runs="$1"; shift; fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
    [ -n "${default_runs[$t]:-}" ] || { echo "tools/fuzz.sh: no fuzz target '$t' (${all_targets[*]})" >&2; exit 2; }
done

FUZZ_BUILD="${GRAINLAB_FUZZ_BUILD:-$GRAINLAB_ROOT/build-fuzz}"
# -O1 and line tables: readable stack traces at a fraction of the build time of -O2 -g; the
# asserts stay on (no -DNDEBUG). No OpenMP: the readers run on one thread.
cmake -S "$GRAINLAB_ROOT" -B "$FUZZ_BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
      -DGRAINLAB_FUZZ=ON -DGRAINLAB_BUILD_BENCH=OFF -DGRAINLAB_OPENMP=OFF >/dev/null
build_targets=()
for t in "${targets[@]}"; do build_targets+=(--target "${t}_fuzzer"); done
# grainlab itself writes fresh seeds for the state target (below).
if printf '%s\n' "${targets[@]}" | grep -qx state; then build_targets+=(--target grainlab); fi
cmake --build "$FUZZ_BUILD" -j "$(nproc)" "${build_targets[@]}"

scratch="$(mktemp -d "${TMPDIR:-/tmp}/grainlab-fuzz.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT
findings="$FUZZ_BUILD/findings"  # of this run only
rm -rf "$findings"
mkdir -p "$findings"

# The committed state seeds stop reaching the parser when the format or the version changes
# (the header must match this build); states written now by this build always do.
if printf '%s\n' "${targets[@]}" | grep -qx state; then
    mkdir -p "$scratch/state-seeds"
    for scenario in "$GRAINLAB_ROOT"/fuzz/state/*.toml; do
        name="$(basename "$scenario" .toml)"
        "$FUZZ_BUILD/grainlab" run "$scenario" -o "$scratch/run-$name" --no-report >/dev/null 2>&1 ||
            { echo "tools/fuzz.sh: grainlab run $scenario failed" >&2; exit 1; }
        for state in "$scratch/run-$name"/*.state; do
            head -c -20 "$state" > "$scratch/state-seeds/${name}_$(basename "$state" .state).content"
        done
    done
fi

# One target: RUNS executions from its corpus; new inputs into the scratch folder.
fuzz_one() {
    local t="$1" n="$2" dir="$scratch/$1"
    mkdir -p "$dir/new" "$dir/artifacts" "$dir/tmp"
    local corpora=("$dir/new" "$GRAINLAB_ROOT/fuzz/corpus/$t")
    [ "$t" != state ] || corpora+=("$scratch/state-seeds")
    local dict=()
    [ ! -f "$GRAINLAB_ROOT/fuzz/$t.dict" ] || dict=("-dict=$GRAINLAB_ROOT/fuzz/$t.dict")
    local status=0
    TMPDIR="$dir/tmp" ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "$FUZZ_BUILD/fuzz/${t}_fuzzer" -runs="$n" -rss_limit_mb=2048 -timeout=10 \
        -max_len=16384 -print_final_stats=1 -artifact_prefix="$dir/artifacts/" "${dict[@]}" \
        "${corpora[@]}" > "$dir/log" 2>&1 || status=$?
    local execs rate
    execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log")"
    rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$dir/log")"
    if [ "$status" -ne 0 ] || compgen -G "$dir/artifacts/*" >/dev/null; then
        cp -f "$dir"/artifacts/* "$findings/" 2>/dev/null || true
        cp -f "$dir/log" "$findings/$t.log"
        echo "$t: FINDING (exit $status): log and input in $findings/"
        grep -E 'ERROR|SUMMARY|grainlab fuzz|runtime error|Test unit written' "$dir/log" | head -20 || true
        return 1
    fi
    echo "$t: $execs executions, $rate exec/s, no findings"
    touch "$dir/passed"
}

jobs="${GRAINLAB_FUZZ_JOBS:-$(nproc)}"
for t in "${targets[@]}"; do
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
    fuzz_one "$t" "${runs:-${default_runs[$t]}}" &
done
wait
failed=()
for t in "${targets[@]}"; do [ -f "$scratch/$t/passed" ] || failed+=("$t"); done
if [ ${#failed[@]} -gt 0 ]; then
    echo "tools/fuzz.sh: findings in ${failed[*]} (build-fuzz/findings/)" >&2
    exit 1
fi
echo "tools/fuzz.sh: ${targets[*]}: no findings"
