#!/usr/bin/env bash
# Quick start: installs what is missing, builds in Release, runs the default demo and prints
# its key results. Results go to out/demo/.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
grainlab_install_packages
grainlab_build
cd "$GRAINLAB_ROOT"
rm -rf out/demo
"$GRAINLAB_BUILD/grainlab" run examples/demo.toml -o out/demo
/usr/bin/python3 tools/print_summary.py out/demo/summary.json
