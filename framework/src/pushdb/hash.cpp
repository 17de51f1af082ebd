#include "pushdb/hash.hpp"

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace clutterplan::pushdb_detail {

std::uint64_t hash64(const void* data, std::size_t size) { return XXH3_64bits(data, size); }

std::pair<std::uint64_t, std::uint64_t> hash128(const void* data, std::size_t size) {
  const XXH128_hash_t h = XXH3_128bits(data, size);
  return {h.low64, h.high64};
}

}  // namespace clutterplan::pushdb_detail
