#!/usr/bin/env bash
# Configures and builds grainflow (Release) in ./build, or in $GRAINFLOW_BUILD_DIR.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${GRAINFLOW_BUILD_DIR:-$here/build}"
jobs="${GRAINFLOW_JOBS:-$(nproc)}"
# ccache: paths relative to the checkout, so clones in other folders share the cache
export CCACHE_BASEDIR="$here"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j "$jobs"
