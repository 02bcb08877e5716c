// libFuzzer target (a): parse_config_text on arbitrary bytes. See fuzz/fuzz_entries.h.
#include "fuzz/fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  grainflow::fuzz::config_input(data, size);
  return 0;
}
