#!/usr/bin/env bash
# The README's test command: installs the dependencies (Debian 12), builds, and runs the test
# suite: unit tests, the CI subset of the physics validation, the off-screen rendering tests, and
# the whole workflow (every figure at quick quality with its checks; the same plan via Snakemake).
# Long validation runs carry the label physics_long and run with: ctest --test-dir build -L physics_long
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
"$here/tools/install-deps.sh"
"$here/tools/build.sh"
unset DISPLAY  # rendering must work with no display at all
ctest --test-dir "${GRAINFLOW_BUILD_DIR:-$here/build}" -L '^(unit|physics|render|recipe)$' --output-on-failure -j "$(nproc)"
