// libFuzzer target: clutterplan::fuzz::sceneLoader (fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  clutterplan::fuzz::sceneLoader(data, size);
  return 0;
}
