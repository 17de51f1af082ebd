// libFuzzer target: clutterplan::fuzz::planFileLoaders (fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  clutterplan::fuzz::planFileLoaders(data, size);
  return 0;
}
