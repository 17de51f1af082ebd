#pragma once
// XXH3 hashes, header-only (XXH_INLINE_ALL in hash.cpp): no library to link. Private to pushdb.
#include <cstddef>
#include <cstdint>
#include <utility>

namespace clutterplan::pushdb_detail {

std::uint64_t hash64(const void* data, std::size_t size);
/// (low, high) words of XXH3-128.
std::pair<std::uint64_t, std::uint64_t> hash128(const void* data, std::size_t size);

}  // namespace clutterplan::pushdb_detail
