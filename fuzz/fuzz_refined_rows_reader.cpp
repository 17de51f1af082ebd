// libFuzzer target: clutterplan::fuzz::refinedRowsReader (fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  clutterplan::fuzz::refinedRowsReader(data, size);
  return 0;
}
