#!/usr/bin/env bash
# Sanitizer CI job: builds the unit-test executables with AddressSanitizer + UndefinedBehavior-
# Sanitizer (warnings are errors as in every build) in a separate build directory and runs
# `ctest -L unit` there. No renderer and no benchmarks: ASan and Mesa's llvmpipe do not mix, and
# the CLI's render tests skip themselves when the binary has no renderer.
#   tools/sanitize-tests.sh [extra ctest arguments]
# Environment: GRAINFLOW_SANITIZE_DIR (default ./build-sanitize), GRAINFLOW_JOBS (default 2).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
export CCACHE_BASEDIR="$here"  # ccache hits across clones
build="${GRAINFLOW_SANITIZE_DIR:-$here/build-sanitize}"
jobs="${GRAINFLOW_JOBS:-2}"
mkdir -p "$build"
# -g1 (line tables, enough for symbolised reports) instead of -g: with -g one test file took 290 s
# to compile under ASan + UBSan on the session-7 machine, and this job dominated CI's time. -O2
# stays: at -O1 GCC does not contract a·b + c into an FMA, and the scalar pair test then no longer
# gives the batched test's trajectories bit for bit (the test of that fails, as it should).
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DGRAINFLOW_SANITIZE=ON \
  -DGRAINFLOW_BUILD_RENDER=OFF -DGRAINFLOW_BUILD_BENCH=OFF -DGRAINFLOW_WERROR=ON \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }

# The unit-test executables: every grainflow_add_tests(NAME unit ...) that this configuration defines.
mapfile -t declared < <(grep -rhoE 'grainflow_add_tests\([A-Za-z0-9_]+ unit' "$here/tests" | awk '{print $1}' |
  sed 's/grainflow_add_tests(//' | sort -u)
available="$(cmake --build "$build" --target help | awk '{print $2}')"
targets=()
for t in "${declared[@]}"; do
  grep -qx "$t" <<<"$available" && targets+=("$t")
done
[ ${#targets[@]} -gt 0 ] || { echo "sanitize-tests: no unit-test targets found" >&2; exit 1; }
echo "sanitize-tests: building ${targets[*]}"
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
unset DISPLAY
ctest --test-dir "$build" -L '^unit$' --output-on-failure -j "$jobs" "$@"
