// A libFuzzer entry point; FUZZ_INPUT names the reader (fuzz_inputs.h).
#include "fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rsec::fuzz::FUZZ_INPUT(data, size);
  return 0;
}
