#pragma once
// What the benchmark programs share: finding the source tree's scenes/ from wherever they run.
#include <filesystem>

namespace clutterplan::bench {

/// The source tree: the first folder above the working directory holding scenes/shelf.yaml, else
/// the tree this file was compiled from.
inline std::filesystem::path sourceRoot() {
  for (std::filesystem::path p = std::filesystem::current_path(); !p.empty(); p = p.parent_path()) {
    if (std::filesystem::exists(p / "scenes" / "shelf.yaml")) return p;
    if (p == p.parent_path()) break;
  }
  return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
}

}  // namespace clutterplan::bench
