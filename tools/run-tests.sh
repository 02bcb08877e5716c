#!/usr/bin/env bash
# The README's test command: installs the dependencies (Debian 12), builds, and runs the test
# suite: unit tests, the CI subset of the physics validation, and the off-screen rendering tests.
# Long validation runs carry the label physics_long and run with: ctest --test-dir build -L physics_long
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
"$here/tools/install-deps.sh"
"$here/tools/build.sh"
unset DISPLAY  # rendering must work with no display at all
ctest --test-dir "${GRAINFLOW_BUILD_DIR:-$here/build}" -L '^(unit|physics|render)$' --output-on-failure -j "$(nproc)"
