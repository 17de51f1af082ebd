// libFuzzer target: clutterplan::fuzz::pushFileLoader (fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  clutterplan::fuzz::pushFileLoader(data, size);
  return 0;
}
