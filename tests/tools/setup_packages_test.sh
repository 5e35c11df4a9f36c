#!/usr/bin/env bash
# tools/setup.sh against stubbed apt-get, dpkg-query and Python: the VTK module that is already
# importable (python3-paraview ships one) is used, python3-vtk9 is asked for only when none is,
# clang and libFuzzer only for tools/fuzz.sh, apt-get is always told --no-remove, and a refused
# install stops the set-up with a message.
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
STUBS="$(mktemp -d)"
trap 'rm -rf "$STUBS"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

cat > "$STUBS/dpkg-query" <<'STUB'
#!/bin/sh
exit 1
STUB
cat > "$STUBS/apt-get" <<'STUB'
#!/bin/sh
echo "$*" >> "$APT_LOG"
case "$*" in *install*) exit "${APT_INSTALL_STATUS:-0}";; esac
exit 0
STUB
printf '#!/bin/sh\nexit 0\n' > "$STUBS/python-with-vtk"
printf '#!/bin/sh\nexit 1\n' > "$STUBS/python-without-vtk"
chmod +x "$STUBS"/*

# Runs the set-up's install step in a child shell; prints its status, the log in $APT_LOG.
install_with() {  # python, apt-get install status[, extra packages as tools/fuzz.sh asks]
    APT_LOG="$STUBS/apt.log" APT_INSTALL_STATUS="$2" GRAINLAB_SYSTEM_PYTHON="$STUBS/$1" \
        PATH="$STUBS:$PATH" bash -c "source '$ROOT/tools/setup.sh'; grainlab_install_packages ${3:-}" \
        > "$STUBS/out.txt" 2>&1
}

rm -f "$STUBS/apt.log"; install_with python-with-vtk 0
install_line="$(grep '^install ' "$STUBS/apt.log")"
[[ "$install_line" == *"--no-remove"* ]] || fail "install without --no-remove: $install_line"
[[ "$install_line" != *"python3-vtk9"* ]] || fail "python3-vtk9 asked for although vtk imports"
[[ "$install_line" == *"libtomlplusplus-dev"* ]] || fail "a missing package not installed"
[[ "$install_line" != *" clang"* ]] || fail "clang asked for without tools/fuzz.sh: $install_line"

rm -f "$STUBS/apt.log"; install_with python-with-vtk 0 '"${GRAINLAB_FUZZ_PACKAGES[@]}"'
install_line="$(grep '^install ' "$STUBS/apt.log")"
[[ "$install_line" == *" clang "* && "$install_line" == *"libclang-rt-dev"* ]] ||
    fail "tools/fuzz.sh's clang and libFuzzer (libclang-rt-dev) not installed: $install_line"

rm -f "$STUBS/apt.log"; install_with python-without-vtk 0
grep '^install ' "$STUBS/apt.log" | grep -q "python3-vtk9" ||
    fail "python3-vtk9 not asked for although vtk does not import"

rm -f "$STUBS/apt.log"; install_with python-with-vtk 100; status=$?
[ "$status" -ne 0 ] || fail "a refused install did not stop the set-up"
grep -q "without removing installed packages" "$STUBS/out.txt" ||
    fail "no message for a refused install: $(cat "$STUBS/out.txt")"

[ "$failures" -eq 0 ] && echo "setup.sh: all checks passed"
[ "$failures" -eq 0 ]
