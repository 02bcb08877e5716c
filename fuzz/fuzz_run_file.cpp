// libFuzzer target (b): RunFileReader on arbitrary bytes written to a file. See fuzz/fuzz_entries.h.
#include "fuzz/fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  grainflow::fuzz::run_file_input(data, size);
  return 0;
}
