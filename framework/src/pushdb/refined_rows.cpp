#include "pushdb/refined_rows.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <tuple>

#include "clutterplan/core/error.hpp"
#include "clutterplan/mechanics/limit_surface.hpp"
#include "pushdb/hash.hpp"
#include "pushdb/table_storage.hpp"

namespace clutterplan::pushdb_detail {

namespace {

int levelYCount(int yCount, int level) { return (yCount - 1) * (1 << level) + 1; }
int levelYawCount(int yawCount, int level) { return yawCount * (1 << level); }

}  // namespace

RefinedRows::RefinedRows(const PushTableInputs& inputs, const ContactRegion& region, int yCount,
                         int yawCount, double yMin, double yStep, double yawStep)
    : inputs_(inputs),
      region_(region),
      yCount_(yCount),
      yawCount_(yawCount),
      yMin_(yMin),
      yStep_(yStep),
      yawStep_(yawStep),
      c_(limitSurfaceRadius(inputs.object, inputs.pressure)),
      grasp_(graspRegionOf(inputs.hand)) {}

RefinedRows::~RefinedRows() {
  for (int level = 1; level <= kMaxLevel; ++level) {
    std::atomic<Row*>* rows = levels_[static_cast<std::size_t>(level)].load();
    if (rows == nullptr) continue;
    const std::size_t n = static_cast<std::size_t>(levelYCount(yCount_, level)) *
                          static_cast<std::size_t>(levelYawCount(yawCount_, level));
    for (std::size_t i = 0; i < n; ++i) delete rows[i].load();
    delete[] rows;
  }
}

std::atomic<RefinedRows::Row*>* RefinedRows::slots(int level) const {
  auto& slot = levels_[static_cast<std::size_t>(level)];
  std::atomic<Row*>* rows = slot.load(std::memory_order_acquire);
  if (rows != nullptr) return rows;
  const std::size_t n = static_cast<std::size_t>(levelYCount(yCount_, level)) *
                        static_cast<std::size_t>(levelYawCount(yawCount_, level));
  auto* made = new std::atomic<Row*>[n];
  for (std::size_t i = 0; i < n; ++i) made[i].store(nullptr, std::memory_order_relaxed);
  if (slot.compare_exchange_strong(rows, made, std::memory_order_acq_rel)) return made;
  delete[] made;  // another thread's array won
  return rows;
}

RefinedRows::Row* RefinedRows::install(std::atomic<Row*>& slot, std::unique_ptr<Row> row,
                                       bool count) const {
  Row* held = nullptr;
  if (slot.compare_exchange_strong(held, row.get(), std::memory_order_acq_rel)) {
    if (count) held_.fetch_add(1, std::memory_order_relaxed);
    return row.release();
  }
  return held;  // another thread's copy of the same row came first
}

RowData RefinedRows::at(int level, int j, int k) const {
  CLUTTERPLAN_INVARIANT(
      level >= 1 && level <= kMaxLevel && j >= 0 && j < levelYCount(yCount_, level) && k >= 0 &&
          k < levelYawCount(yawCount_, level),
      fmt::format("refined row ({}, {}) of level {} is off the grid", j, k, level));
  const std::size_t index = static_cast<std::size_t>(j) * levelYawCount(yawCount_, level) + k;
  std::atomic<Row*>& slot = slots(level)[index];
  Row* row = slot.load(std::memory_order_acquire);
  if (row == nullptr) {
    // A row read from a file is checked the first time it is needed; one that does not decode
    // is made again.
    if (const std::byte* stored = storedRow(level, index)) {
      if (auto read = rowFromFile(stored)) {
        row = install(slot, std::move(read), false);
      } else if (!warnedBadRow_.exchange(true)) {
        spdlog::warn(
            "refined rows '{}': row ({}, {}) of level {} does not decode; it is simulated "
            "again, and a push database writes the file again",
            source_, j, k, level);
      }
    }
  }
  if (row == nullptr) {
    const auto start = std::chrono::steady_clock::now();
    const double scale = 1.0 / static_cast<double>(1 << level);
    PushSimulator simulator(inputs_.hand.parts(), grasp_, inputs_.object, c_, inputs_.friction);
    auto made = std::make_unique<Row>(Row{
        simulateRow(simulator, region_, inputs_, yMin_ + j * yStep_ * scale, k * yawStep_ * scale),
        PushTable::Storage::nextSerial()});
    row = install(slot, std::move(made), storedRow(level, index) == nullptr);
    made_.fetch_add(1, std::memory_order_relaxed);
    nanoseconds_.fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::steady_clock::now() - start)
                               .count());
  }
  if (row->fileRecord != nullptr) {
    return {&row->built.record, row->fileBlocks, row->fileStream, row->serial};
  }
  return {&row->built.record, row->built.coded.blocks.data(), row->built.coded.stream.data(),
          row->serial};
}

// -----------------------------------------------------------------------------------------------
// The refined-rows file (docs/pushdb.md, "Refined rows"): a header, then one record per row in
// level, j, k order, each its place, its RowRecord, its blocks and its residual bytes, padded to
// 8 bytes. Native byte order, like the tables.

namespace {

constexpr char kRefinedMagic[8] = {'C', 'L', 'P', 'R', 'E', 'F', 'R', 'W'};
constexpr std::uint32_t kRefinedFormatVersion = 1;

struct RefinedHeader {
  char magic[8];
  std::uint32_t formatVersion;
  std::uint32_t endianProbe;
  std::uint64_t keyLow;
  std::uint64_t keyHigh;
  std::uint64_t rowCount;
  std::uint64_t payloadSize;      // bytes after the header
  std::uint64_t payloadChecksum;  // XXH3-64 of them
  std::uint64_t headerChecksum;   // XXH3-64 of the header with this field zero
};
static_assert(sizeof(RefinedHeader) == 64);

struct RefinedPlace {
  std::uint32_t level;
  std::uint32_t j;
  std::uint32_t k;
  std::uint32_t blockCount;
  std::uint32_t streamSize;
  std::uint32_t reserved;
};
static_assert(sizeof(RefinedPlace) == 24);

std::uint64_t headerChecksum(RefinedHeader h) {
  h.headerChecksum = 0;
  return hash64(&h, sizeof h);
}

template <typename T>
void append(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

void padTo8(std::string& out) { out.append((8 - out.size() % 8) % 8, '\0'); }

}  // namespace

std::string RefinedRows::serialize(std::uint64_t keyLow, std::uint64_t keyHigh) const {
  std::string payload;
  std::uint64_t rows = 0;
  for (int level = 1; level <= kMaxLevel; ++level) {
    const std::atomic<Row*>* slots = levels_[static_cast<std::size_t>(level)].load();
    const auto& stored = stored_[static_cast<std::size_t>(level)];
    if (slots == nullptr && stored.empty()) continue;
    const int yaws = levelYawCount(yawCount_, level);
    const std::size_t n = static_cast<std::size_t>(levelYCount(yCount_, level)) * yaws;
    for (std::size_t i = 0; i < n; ++i) {
      const Row* row = slots != nullptr ? slots[i].load(std::memory_order_acquire) : nullptr;
      if (row == nullptr) {
        // Read from a file and not needed since: its bytes as they were (checked when read).
        if (const std::byte* bytes = storedRow(level, i)) {
          payload.append(reinterpret_cast<const char*>(bytes), storedSize(bytes));
          padTo8(payload);
          ++rows;
        }
        continue;
      }
      if (row->fileRecord != nullptr) {  // read from a file: its bytes as they were
        payload.append(reinterpret_cast<const char*>(row->fileRecord), storedSize(row->fileRecord));
        padTo8(payload);
        ++rows;
        continue;
      }
      const CodedRow& coded = row->built.coded;
      append(payload,
             RefinedPlace{static_cast<std::uint32_t>(level), static_cast<std::uint32_t>(i / yaws),
                          static_cast<std::uint32_t>(i % yaws),
                          static_cast<std::uint32_t>(coded.blocks.size()),
                          static_cast<std::uint32_t>(coded.stream.size()), 0});
      append(payload, row->built.record);
      if (!coded.blocks.empty()) {  // a row without contact has no samples
        payload.append(reinterpret_cast<const char*>(coded.blocks.data()),
                       coded.blocks.size() * sizeof(BlockRecord));
        payload.append(reinterpret_cast<const char*>(coded.stream.data()), coded.stream.size());
      }
      padTo8(payload);
      ++rows;
    }
  }
  RefinedHeader h{};
  std::memcpy(h.magic, kRefinedMagic, sizeof h.magic);
  h.formatVersion = kRefinedFormatVersion;
  h.endianProbe = kEndianProbe;
  h.keyLow = keyLow;
  h.keyHigh = keyHigh;
  h.rowCount = rows;
  h.payloadSize = payload.size();
  h.payloadChecksum = hash64(payload.data(), payload.size());
  h.headerChecksum = headerChecksum(h);
  std::string out;
  out.reserve(sizeof h + payload.size());
  append(out, h);
  out += payload;
  return out;
}

std::optional<std::string> RefinedRows::absorb(std::shared_ptr<const std::byte[]> file,
                                               std::size_t size, std::uint64_t keyLow,
                                               std::uint64_t keyHigh, std::string source) const {
  const std::byte* bytes = file.get();
  RefinedHeader h{};
  if (size < sizeof h) return "shorter than its header";
  std::memcpy(&h, bytes, sizeof h);
  if (std::memcmp(h.magic, kRefinedMagic, sizeof h.magic) != 0) return "not a refined-rows file";
  if (h.endianProbe != kEndianProbe) return "written on a machine of the other byte order";
  if (h.formatVersion != kRefinedFormatVersion) {
    return fmt::format("format {}, this build reads {}", h.formatVersion, kRefinedFormatVersion);
  }
  if (h.headerChecksum != headerChecksum(h)) return "header checksum mismatch";
  if (h.keyLow != keyLow || h.keyHigh != keyHigh) return "for another table";
  if (h.payloadSize != size - sizeof h) {
    return fmt::format("{} bytes, the header says {}", size, sizeof h + h.payloadSize);
  }
  const std::byte* payload = bytes + sizeof h;
  if (hash64(payload, h.payloadSize) != h.payloadChecksum) return "payload checksum mismatch";
  // Every record's place and sizes are checked before any row is taken; its samples are
  // decoded the first time a lookup needs the row (rowFromFile), as most rows of a file are
  // not needed in one run.
  const auto maxSamples = static_cast<std::uint64_t>(
      std::lround(inputs_.grid.distance / inputs_.grid.sampleSpacing) + 1);
  std::vector<std::tuple<int, std::size_t, const std::byte*>> rows;
  std::size_t at = 0;
  for (std::uint64_t r = 0; r < h.rowCount; ++r) {
    const auto bad = [r](const char* what) { return fmt::format("row {}: {}", r, what); };
    RefinedPlace place{};
    RowRecord record{};
    if (h.payloadSize - at < sizeof place + sizeof record) return bad("truncated");
    const std::byte* start = payload + at;
    std::memcpy(&place, start, sizeof place);
    std::memcpy(&record, start + sizeof place, sizeof record);
    at += sizeof place + sizeof record;
    const int level = static_cast<int>(std::min<std::uint32_t>(place.level, 1u << 30));
    if (level < 1 || level > kMaxLevel) return bad("level out of range");
    if (place.j >= static_cast<std::uint32_t>(levelYCount(yCount_, level)) ||
        place.k >= static_cast<std::uint32_t>(levelYawCount(yawCount_, level)) ||
        (place.j % 2 == 0 && place.k % 2 == 0)) {
      return bad("not a refined point of its level");
    }
    const bool contact = (record.flags & kRowContact) != 0;
    const std::uint64_t blocks =
        (std::uint64_t{record.sampleCount} + kBlockSamples - 1) / kBlockSamples;
    if (record.firstBlock != 0 || blocks != place.blockCount || record.sampleCount > maxSamples ||
        contact != (record.sampleCount > 0) || record.tail > 2 ||
        (contact && (record.firstPart == 0 || record.firstPart > inputs_.hand.parts().size()))) {
      return bad("inconsistent record");
    }
    const std::uint64_t rest = blocks * sizeof(BlockRecord) + place.streamSize;
    if (h.payloadSize - at < rest) return bad("truncated");
    at += rest;
    at += (8 - at % 8) % 8;
    if (at > h.payloadSize) return bad("truncated");
    const std::size_t index =
        static_cast<std::size_t>(place.j) * levelYawCount(yawCount_, level) + place.k;
    rows.emplace_back(level, index, start);
  }
  if (at != h.payloadSize) return "bytes after the last row";
  for (const auto& [level, index, start] : rows) {
    auto& stored = stored_[static_cast<std::size_t>(level)];
    const std::atomic<Row*>* made = levels_[static_cast<std::size_t>(level)].load();
    if (made != nullptr && made[index].load(std::memory_order_acquire) != nullptr) continue;
    if (stored.empty()) {
      stored.assign(static_cast<std::size_t>(levelYCount(yCount_, level)) *
                        static_cast<std::size_t>(levelYawCount(yawCount_, level)),
                    nullptr);
    }
    if (stored[index] != nullptr) continue;  // rows already held are kept
    stored[index] = start;
    held_.fetch_add(1, std::memory_order_relaxed);
  }
  files_.push_back(std::move(file));
  source_ = std::move(source);
  return std::nullopt;
}

std::size_t RefinedRows::storedSize(const std::byte* bytes) {
  RefinedPlace place{};
  std::memcpy(&place, bytes, sizeof place);
  return sizeof place + sizeof(RowRecord) + place.blockCount * sizeof(BlockRecord) +
         place.streamSize;
}

std::unique_ptr<RefinedRows::Row> RefinedRows::rowFromFile(const std::byte* bytes) const {
  // The samples stay in the file's bytes (records are 8-byte aligned there, and a record's blocks
  // follow its 24-byte place and 40-byte RowRecord); only the record is copied.
  static_assert((sizeof(RefinedPlace) + sizeof(RowRecord)) % alignof(BlockRecord) == 0);
  RefinedPlace place{};
  auto row = std::make_unique<Row>();
  RowRecord& record = row->built.record;
  std::memcpy(&place, bytes, sizeof place);
  std::memcpy(&record, bytes + sizeof place, sizeof record);
  const std::byte* blocks = bytes + sizeof place + sizeof record;
  const auto* stream =
      reinterpret_cast<const std::uint8_t*>(blocks + place.blockCount * sizeof(BlockRecord));
  std::size_t next = 0;
  for (std::uint64_t b = 0; b < place.blockCount; ++b) {
    BlockRecord block{};
    std::memcpy(&block, blocks + b * sizeof block, sizeof block);
    const auto count = static_cast<std::uint32_t>(
        std::min<std::uint64_t>(kBlockSamples, record.sampleCount - b * kBlockSamples));
    if (block.streamOffset != next) return nullptr;  // blocks out of order
    const std::size_t used = checkBlock(block, count, stream + next, place.streamSize - next);
    if (used == 0 && count > 1) return nullptr;  // samples that do not decode
    next += used;
  }
  if (next != place.streamSize) return nullptr;  // residual bytes that no block uses
  row->serial = PushTable::Storage::nextSerial();
  row->fileRecord = bytes;
  row->fileBlocks = reinterpret_cast<const BlockRecord*>(blocks);
  row->fileStream = stream;
  return row;
}

}  // namespace clutterplan::pushdb_detail
