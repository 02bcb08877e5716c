#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan, coverage-instrumented engine) in
# ./build-fuzz and runs each for a bounded time, starting from the committed seeds in
# fuzz/corpus/<target>/ and fuzz/regressions/<target>/. New interesting inputs go to
# build-fuzz/corpus/<target>/ (not into the repository); crashes, hangs (> 10 s) and leaks go to
# build-fuzz/artifacts/<target>/. Every finding belongs in fuzz/regressions/<target>/ once fixed
# (tests/engine/reliability_input_test.cpp replays that directory).
#   tools/fuzz.sh [SECONDS_PER_TARGET (default 60)] [TARGET ...   (default: config run_file)]
# Packages (Debian 12): clang-14 libclang-rt-14-dev (libFuzzer and the sanitizer runtimes).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
export CCACHE_BASEDIR="$here"  # ccache hits across clones
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(config run_file)
build="${GRAINFLOW_FUZZ_DIR:-$here/build-fuzz}"
jobs="${GRAINFLOW_JOBS:-2}"
cc="$(command -v clang-14 || command -v clang)"
cxx="$(command -v clang++-14 || command -v clang++)"
mkdir -p "$build"
CC="$cc" CXX="$cxx" cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRAINFLOW_BUILD_FUZZ=ON \
  -DGRAINFLOW_SANITIZE=ON -DGRAINFLOW_WERROR=OFF -DGRAINFLOW_BUILD_TESTS=OFF -DGRAINFLOW_BUILD_RENDER=OFF \
  -DGRAINFLOW_BUILD_BENCH=OFF > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$jobs" --target $(printf 'grainflow_fuzz_%s ' "${targets[@]}")

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1:suppressions=$here/fuzz/asan_suppressions.txt}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/fuzz/lsan_suppressions.txt}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t" artifacts="$build/artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  dict=()
  [ -f "$here/fuzz/$t.dict" ] && dict=("-dict=$here/fuzz/$t.dict")
  log="$build/fuzz_$t.log"
  echo "fuzz: $t for $seconds s (log $log)"
  set +e
  seeds=()  # committed seed directories that exist (git keeps no empty directory)
  for d in "$here/fuzz/corpus/$t" "$here/fuzz/regressions/$t"; do [ -d "$d" ] && seeds+=("$d"); done
  "$build/fuzz/grainflow_fuzz_$t" "$corpus" "${seeds[@]}" "${dict[@]}" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=200000 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" > "$log" 2>&1
  rc=$?
  set -e
  runs="$(grep -oE "Done [0-9]+ runs in [0-9]+ second" "$log" | tail -1 || true)"
  echo "fuzz: $t: ${runs:-no summary} (exit $rc); corpus $(ls "$corpus" | wc -l) inputs; findings: $(ls "$artifacts" | wc -l)"
  [ $rc -eq 0 ] || { status=1; tail -40 "$log"; }
done
exit $status
