# libFuzzer targets (clang only; configure with CC=clang CXX=clang++ -DGRAINFLOW_BUILD_FUZZ=ON, as
# tools/fuzz.sh does). Every grainflow target of this build is compiled with coverage
# instrumentation (-fsanitize=fuzzer-no-link) so that the fuzzer sees inside the engine; the
# fuzz executables link libFuzzer's main. Corpora: fuzz/corpus/<target>/ (seeds, committed) and
# fuzz/regressions/<target>/ (every input that once broke something; replayed by
# tests/engine/reliability_input_test.cpp).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GRAINFLOW_BUILD_FUZZ needs clang (CC=clang CXX=clang++): libFuzzer is part of clang")
endif()
target_compile_options(grainflow_options INTERFACE -fsanitize=fuzzer-no-link)

foreach(target config run_file)
  add_executable(grainflow_fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(grainflow_fuzz_${target} PRIVATE grainflow_engine grainflow_options)
  target_include_directories(grainflow_fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(grainflow_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
