// libFuzzer target: clutterplan::fuzz::pushTableReader (fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  clutterplan::fuzz::pushTableReader(data, size);
  return 0;
}
