#pragma once
// Locations the tests read from: the source tree, the build tree and ../shared (optional).
#include <filesystem>
#include <optional>

namespace clutterplan::testing {

std::filesystem::path sourceRoot();
std::filesystem::path binaryDir();
/// ../shared beside the checkout, or nullopt when it is absent (tests then skip).
std::optional<std::filesystem::path> sharedDir();
/// A fresh empty directory under the build tree for one test's files.
std::filesystem::path scratchDir(const std::string& name);

}  // namespace clutterplan::testing
