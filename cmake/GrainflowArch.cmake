# Instruction set of the build. "auto" builds for x86-64-v3 (AVX2 + FMA, Haswell / Zen and later)
# when both the compiler and the machine that configures the build support it — the way GROMACS
# picks its SIMD level at configure time — and portable x86-64 code otherwise. The event loop is
# scalar double arithmetic; three-operand AVX encodings and fused multiply-adds make it ~10%
# faster (bench/RESULTS.md). "portable" forces plain x86-64; any other value is passed to -march.
set(GRAINFLOW_ARCH "auto" CACHE STRING "auto | portable | an -march value (e.g. native, x86-64-v3)")

include(CheckCXXCompilerFlag)
set(grainflow_march "")
if(GRAINFLOW_ARCH STREQUAL "auto")
  check_cxx_compiler_flag(-march=x86-64-v3 GRAINFLOW_COMPILER_HAS_X86_64_V3)
  if(GRAINFLOW_COMPILER_HAS_X86_64_V3 AND NOT CMAKE_CROSSCOMPILING)
    file(WRITE ${CMAKE_BINARY_DIR}/grainflow_cpu_check.cpp
      "int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") && __builtin_cpu_supports(\"bmi2\") ? 0 : 1; }\n")
    try_run(grainflow_cpu_run grainflow_cpu_compiled ${CMAKE_BINARY_DIR}/grainflow_cpu_probe
      ${CMAKE_BINARY_DIR}/grainflow_cpu_check.cpp)
    if(grainflow_cpu_compiled AND grainflow_cpu_run EQUAL 0)
      set(grainflow_march x86-64-v3)
    endif()
  endif()
elseif(NOT GRAINFLOW_ARCH STREQUAL "portable")
  set(grainflow_march ${GRAINFLOW_ARCH})
endif()
if(grainflow_march)
  target_compile_options(grainflow_options INTERFACE -march=${grainflow_march})
  message(STATUS "grainflow: building for -march=${grainflow_march} (GRAINFLOW_ARCH=${GRAINFLOW_ARCH})")
else()
  message(STATUS "grainflow: building portable x86-64 code (GRAINFLOW_ARCH=${GRAINFLOW_ARCH})")
endif()
set(GRAINFLOW_MARCH "${grainflow_march}" CACHE INTERNAL "the -march grainflow is built with (empty: portable)")
