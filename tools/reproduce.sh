#!/usr/bin/env bash
# The README's main job: installs the dependencies (Debian 12), builds, and regenerates every
# figure of the seed paper at quick quality into figures/quick (pass --quality paper -o figures
# for the converged versions). Extra arguments go to `grainflow reproduce`.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
"$here/tools/install-deps.sh"
"$here/tools/build.sh"
unset DISPLAY
args=("$@")
[ ${#args[@]} -gt 0 ] || args=(all --quality quick -o "$here/figures/quick")
"${GRAINFLOW_BUILD_DIR:-$here/build}/apps/grainflow" reproduce --jobs "$(nproc)" "${args[@]}"
