#pragma once
// The memory behind a PushTable: its file image, owned (built) or mapped (loaded), with the
// record arrays bound and the contact region of its inputs. Private to pushdb.
#include <sys/mman.h>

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
  const pushdb_detail::SampleRecord* samples = nullptr;
  pushdb_detail::FileHeader header{};
  pushdb_detail::ContactRegion region;

  explicit Storage(pushdb_detail::ContactRegion r) : region(std::move(r)) {}
  ~Storage() {
    if (map != nullptr) ::munmap(map, mapSize);
  }
  Storage(const Storage&) = delete;
  Storage& operator=(const Storage&) = delete;

  void bind() {
    std::memcpy(&header, data, sizeof header);
    rows = reinterpret_cast<const pushdb_detail::RowRecord*>(data + header.rowsOffset);
    samples = reinterpret_cast<const pushdb_detail::SampleRecord*>(data + header.samplesOffset);
  }
};

}  // namespace clutterplan
