#pragma once
// The memory behind a PushTable: its file image, owned (built) or mapped (loaded), with the
// record arrays bound and the contact region of its inputs. Private to pushdb.
#include <sys/mman.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "clutterplan/pushdb/push_table.hpp"
#include "pushdb/contact_region.hpp"
#include "pushdb/table_format.hpp"

namespace clutterplan {

struct PushTable::Storage {
  std::vector<std::uint64_t> owned;  // 8-byte aligned image when built or copied
  void* map = nullptr;
  std::size_t mapSize = 0;
  const std::byte* data = nullptr;
  std::size_t size = 0;
  const pushdb_detail::RowRecord* rows = nullptr;
  const pushdb_detail::BlockRecord* blocks = nullptr;
  const std::byte* stream = nullptr;  // the residual bytes
  pushdb_detail::FileHeader header{};
  pushdb_detail::ContactRegion region;
  /// Unique among the process's tables, never reused: keys the lookups' decoded-block cache.
  std::uint64_t serial;

  explicit Storage(pushdb_detail::ContactRegion r) : region(std::move(r)), serial(nextSerial()) {}
  ~Storage() {
    if (map != nullptr) ::munmap(map, mapSize);
  }
  Storage(const Storage&) = delete;
  Storage& operator=(const Storage&) = delete;

  static std::uint64_t nextSerial() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
  }

  void bind() {
    std::memcpy(&header, data, sizeof header);
    rows = reinterpret_cast<const pushdb_detail::RowRecord*>(data + header.rowsOffset);
    blocks = reinterpret_cast<const pushdb_detail::BlockRecord*>(data + header.blocksOffset);
    stream = data + header.streamOffset;
  }
};

}  // namespace clutterplan
