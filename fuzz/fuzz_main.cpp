// The libFuzzer entry point of one target, chosen at compile time
// (AERIE_FUZZ_TARGET, e.g. mission); see fuzz/CMakeLists.txt.
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  aerie::fuzz::AERIE_FUZZ_TARGET(data, size);
  return 0;
}
