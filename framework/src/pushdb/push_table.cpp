#include "clutterplan/pushdb/push_table.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <string_view>

#include "clutterplan/core/atomic_file.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/core/version.hpp"
#include "clutterplan/mechanics/limit_surface.hpp"
#include "core/parallel_for.hpp"
#include "pushdb/contact_region.hpp"
#include "pushdb/hash.hpp"
#include "pushdb/refined_rows.hpp"
#include "pushdb/row_simulation.hpp"
#include "pushdb/table_format.hpp"
#include "pushdb/table_storage.hpp"
#include "pushdb/trajectory_codec.hpp"

namespace clutterplan {

using pushdb_detail::BlockRecord;
using pushdb_detail::FileHeader;
using pushdb_detail::RowRecord;
using pushdb_detail::SampleRecord;
using pushdb_detail::Tail;

namespace {

// ---------------------------------------------------------------------------------------------
// Canonical key encoding: little-endian fixed-width fields, +0.0 for zeros.

class KeyWriter {
 public:
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v)); }
  void text(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes_.append(s);
  }
  void shape(const Shape& s) {
    u32(static_cast<std::uint32_t>(s.type()));
    if (const Box* box = s.asBox()) {
      f64(box->size().x());
      f64(box->size().y());
    } else if (const Circle* circle = s.asCircle()) {
      f64(circle->radius());
    } else {
      const auto& v = s.asPolygon()->vertices();
      u32(static_cast<std::uint32_t>(v.size()));
      for (const Vec2& p : v) {
        f64(p.x());
        f64(p.y());
      }
    }
  }
  void pose(const Pose2& X) {
    f64(X.x());
    f64(X.y());
    f64(X.yaw());
  }
  void bytes(std::string_view b) { bytes_.append(b); }
  std::string_view view() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

// The engine's answer to the key's probe pushes (defined with the key).
std::string engineFingerprint(std::string_view inputs, const PushTableInputs& in);
// Fingerprints a process keeps (of different inputs) before it forgets them all.
constexpr std::size_t kKnownFingerprints = 64;

struct GridLayout {
  int yCount;
  int yawCount;
  double yMin;
  double yStep;
  double yawStep;
  double reachY;  // |y| beyond which the object cannot touch the hand
};

GridLayout layoutOf(const PushTableInputs& in, const pushdb_detail::ContactRegion& region) {
  const double reach = std::max(std::abs(region.handMinY()), std::abs(region.handMaxY())) +
                       in.object.boundingRadius();
  const int half = static_cast<int>(std::ceil(reach / in.grid.yStep - 1e-9));
  return {2 * half + 1,  in.grid.yawCount(),         -half * in.grid.yStep,
          in.grid.yStep, in.grid.effectiveYawStep(), reach};
}

std::string producerString() {
  return fmt::format("clutterplan {} pushdb engine {}", frameworkVersion(), kPushEngineVersion);
}

std::uint64_t headerChecksumOf(FileHeader header) {
  header.headerChecksum = 0;
  return pushdb_detail::hash64(&header, sizeof header);
}

}  // namespace

// -----------------------------------------------------------------------------------------------
// Grid spec and key.

void PushGridSpec::validate() const {
  const std::pair<const char*, double> fields[] = {{"y_step", yStep},
                                                   {"yaw_step", yawStep},
                                                   {"distance", distance},
                                                   {"sample_spacing", sampleSpacing},
                                                   {"simulation_step", simulationStep}};
  for (const auto& [name, value] : fields) {
    if (!(std::isfinite(value) && value > 0.0)) {
      throw InvalidArgument(
          fmt::format("push grid: {} must be positive and finite, got {}", name, value));
    }
  }
  if (yawStep > kPi) {
    throw InvalidArgument(
        fmt::format("push grid: yaw_step must be at most 180 deg, got {} deg", radToDeg(yawStep)));
  }
  if (simulationStep > sampleSpacing) {
    throw InvalidArgument(
        fmt::format("push grid: simulation_step {} m must not exceed sample_spacing {} m",
                    simulationStep, sampleSpacing));
  }
  const double ratio = distance / sampleSpacing;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * std::max(1.0, ratio) || ratio > 1e7) {
    throw InvalidArgument(fmt::format(
        "push grid: distance {} m must be a whole multiple (at most 1e7) of sample_spacing {} m",
        distance, sampleSpacing));
  }
}

int PushGridSpec::yawCount() const {
  return std::max(1, static_cast<int>(std::lround(2.0 * kPi / yawStep)));
}

double PushGridSpec::effectiveYawStep() const { return 2.0 * kPi / yawCount(); }

std::string PushTableKey::hex() const { return fmt::format("{:016x}{:016x}", high, low); }

std::string pushTableKeyBytes(const PushTableInputs& in) {
  in.grid.validate();
  KeyWriter w;
  w.text("clutterplan.pushdb");
  w.u32(kPushTableFormatVersion);
  w.u32(kPushEngineVersion);
  w.text(frameworkVersion());
  w.f64(kPenetrationTolerance);
  w.f64(kContactSlop);
  w.shape(in.object);
  const auto& parts = in.hand.parts();
  w.u32(static_cast<std::uint32_t>(parts.size()));
  for (const HandPart& part : parts) {
    w.shape(part.placed.shape);
    w.pose(part.placed.X_PS);
  }
  const auto grasp = graspRegionOf(in.hand);
  w.u32(grasp ? 1u : 0u);
  if (grasp) {
    w.f64(grasp->fingertipX);
    w.f64(grasp->halfOpening);
  }
  w.u32(static_cast<std::uint32_t>(in.pressure));
  w.f64(limitSurfaceRadius(in.object, in.pressure));
  w.f64(in.friction);
  w.f64(in.grid.yStep);
  w.u32(static_cast<std::uint32_t>(in.grid.yawCount()));
  w.f64(in.grid.distance);
  w.f64(in.grid.sampleSpacing);
  w.f64(in.grid.simulationStep);
  w.bytes(engineFingerprint(w.view(), in));
  return w.take();
}

PushTableKey pushTableKey(const PushTableInputs& inputs) {
  const std::string bytes = pushTableKeyBytes(inputs);
  const auto [low, high] = pushdb_detail::hash128(bytes.data(), bytes.size());
  return {low, high};
}

namespace {

// Engine fingerprint: a few short pushes of this very object, so that a change of the mechanics
// that nobody recorded in kPushEngineVersion still changes the key (for the common case that it
// changes these pushes). They depend only on the inputs written before them (`inputs`), and every
// load asks for them again, so each process keeps the last few.
std::string engineFingerprint(std::string_view inputs, const PushTableInputs& in) {
  static std::mutex mutex;
  static std::map<std::string, std::string, std::less<>> known;
  {
    std::lock_guard lock(mutex);
    if (const auto it = known.find(inputs); it != known.end()) return it->second;
  }
  KeyWriter w;
  const auto grasp = graspRegionOf(in.hand);
  const pushdb_detail::ContactRegion region(in.hand.parts(), in.object);
  PushSimulator simulator(in.hand.parts(), grasp, in.object,
                          limitSurfaceRadius(in.object, in.pressure), in.friction);
  PushOptions probe;
  probe.distance = 0.04;
  probe.step = in.grid.simulationStep;
  probe.sampleSpacing = in.grid.simulationStep;
  const double edge = 0.6 * std::max(std::abs(region.handMinY()), std::abs(region.handMaxY()));
  for (const auto& [y, yaw] : {std::pair{0.0, 0.3}, std::pair{edge, 1.9}, std::pair{-edge, -2.6}}) {
    const auto iv = region.at(y, yaw);
    if (!iv) continue;
    const PushResult r = simulator.push(Pose2(iv->hi, y, yaw), probe);
    w.pose(r.finalPose());
    w.f64(r.graspableTravel.value_or(-1.0));
  }
  std::string fingerprint = w.take();
  std::lock_guard lock(mutex);
  if (known.size() >= kKnownFingerprints) known.clear();
  known.emplace(std::string(inputs), fingerprint);
  return fingerprint;
}

}  // namespace

// -----------------------------------------------------------------------------------------------
// Storage: the file image, owned or mapped.

PushTable::PushTable(const PushTableInputs& inputs, std::unique_ptr<Storage> storage)
    : inputs_(inputs), key_(pushTableKey(inputs)), storage_(std::move(storage)) {
  const FileHeader& h = storage_->header;
  yCount_ = static_cast<int>(h.yCount);
  yawCount_ = static_cast<int>(h.yawCount);
  yMin_ = h.yMin;
  yStep_ = h.yStep;
  yawStep_ = h.yawStep;
  maxHandY_ = layoutOf(inputs_, storage_->region).reachY;
  grasp_ = graspRegionOf(inputs_.hand);
  symmetry_ = inputs_.object.rotationalSymmetry();
  for (const HandPart& part : inputs_.hand.parts()) {
    handRegions_.push_back(RoundedConvex::fromShape(part.placed.shape, part.placed.X_PS));
  }
  objectOutline_ = ShapeOutline(inputs_.object);
  refined_ = std::make_unique<pushdb_detail::RefinedRows>(inputs_, storage_->region, yCount_,
                                                          yawCount_, yMin_, yStep_, yawStep_);
}

PushTable::~PushTable() = default;

std::span<const std::byte> PushTable::bytes() const { return {storage_->data, storage_->size}; }

void PushTable::save(const std::filesystem::path& file) const {
  writeFileAtomically(
      file, std::string_view(reinterpret_cast<const char*>(storage_->data), storage_->size));
}

std::optional<Pose2> PushTable::contactPose(int j, int k) const {
  const RowRecord& r = storage_->rows[rowIndex(j, k)];
  if ((r.flags & pushdb_detail::kRowContact) == 0) return std::nullopt;
  return Pose2(r.contactX, y(j), yaw(k));
}

std::optional<double> PushTable::contactX(double y, double yaw) const {
  if (std::abs(y) > maxHandY_) return std::nullopt;
  const auto iv = storage_->region.at(y, yaw);
  if (!iv) return std::nullopt;
  return iv->hi;
}

std::optional<PushContactInterval> pushContactInterval(const Hand& hand, const Shape& object,
                                                       double y, double yaw) {
  const pushdb_detail::ContactRegion region(hand.parts(), object);
  const auto iv = region.at(y, yaw);
  if (!iv) return std::nullopt;
  return PushContactInterval{iv->lo, iv->hi};
}

std::size_t PushTable::storedSamples(int row) const { return storage_->rows[row].sampleCount; }

std::size_t PushTable::rowsInContact() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < storage_->header.rowCount; ++i) {
    n += (storage_->rows[i].flags & pushdb_detail::kRowContact) != 0 ? 1 : 0;
  }
  return n;
}

// -----------------------------------------------------------------------------------------------
// Build.

std::shared_ptr<const PushTable> PushTable::build(const PushTableInputs& in,
                                                  const PushBuildOptions& options) {
  in.grid.validate();
  if (!(std::isfinite(in.friction) && in.friction >= 0.0)) {
    throw InvalidArgument(fmt::format("push table: friction must be >= 0, got {}", in.friction));
  }
  if (options.threads < 1) {
    throw InvalidArgument(fmt::format("push table: threads must be >= 1, got {}", options.threads));
  }
  pushdb_detail::ContactRegion region(in.hand.parts(), in.object);
  const GridLayout g = layoutOf(in, region);
  const std::size_t rowCount = static_cast<std::size_t>(g.yCount) * g.yawCount;
  const double c = limitSurfaceRadius(in.object, in.pressure);
  const auto grasp = graspRegionOf(in.hand);
  using Slot = pushdb_detail::BuiltRow;
  std::vector<Slot> slots(rowCount);
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stopped{false};
  std::mutex progressMutex;
  std::size_t reported = 0;

  auto work = [&](std::size_t begin, std::size_t end) {
    PushSimulator simulator(in.hand.parts(), grasp, in.object, c, in.friction);
    for (std::size_t row = begin; row != end; ++row) {
      if (stopped.load(std::memory_order_relaxed)) return;
      if (options.shouldStop && options.shouldStop()) {
        stopped.store(true);
        return;
      }
      const int j = static_cast<int>(row / g.yawCount);
      const int k = static_cast<int>(row % g.yawCount);
      const double y = g.yMin + j * g.yStep;
      const double yaw = k * g.yawStep;
      slots[row] = pushdb_detail::simulateRow(simulator, region, in, y, yaw);
      const std::size_t now = done.fetch_add(1) + 1;
      if (options.progress) {
        std::lock_guard lock(progressMutex);
        if (now > reported) {
          reported = now;
          options.progress(now, rowCount);
        }
      }
    }
  };
  detail::ParallelLoop(options.threads).run(rowCount, 4, work);

  if (stopped.load()) return nullptr;
  // Serialise in row order: the image does not depend on the thread count.
  std::uint64_t blockCount = 0;
  std::uint64_t streamSize = 0;
  for (Slot& slot : slots) {
    slot.record.firstBlock = blockCount;
    blockCount += slot.coded.blocks.size();
    for (auto& block : slot.coded.blocks) {
      const std::uint64_t offset = block.streamOffset + streamSize;
      CLUTTERPLAN_INVARIANT(offset <= std::numeric_limits<std::uint32_t>::max(),
                            "push table: residual stream over 4 GB");
      block.streamOffset = static_cast<std::uint32_t>(offset);
    }
    streamSize += slot.coded.stream.size();
  }
  FileHeader h{};
  std::memcpy(h.magic, pushdb_detail::kMagic, sizeof h.magic);
  h.formatVersion = kPushTableFormatVersion;
  h.headerSize = pushdb_detail::kHeaderSize;
  h.endianProbe = pushdb_detail::kEndianProbe;
  h.engineVersion = kPushEngineVersion;
  const PushTableKey key = pushTableKey(in);
  h.keyLow = key.low;
  h.keyHigh = key.high;
  h.yCount = static_cast<std::uint32_t>(g.yCount);
  h.yawCount = static_cast<std::uint32_t>(g.yawCount);
  h.yMin = g.yMin;
  h.yStep = g.yStep;
  h.yawStep = g.yawStep;
  h.distance = in.grid.distance;
  h.sampleSpacing = in.grid.sampleSpacing;
  h.rowCount = rowCount;
  h.rowStride = sizeof(RowRecord);
  h.blockStride = sizeof(BlockRecord);
  h.blockCount = blockCount;
  h.rowsOffset = pushdb_detail::kHeaderSize;
  h.blocksOffset = pushdb_detail::alignUp(h.rowsOffset + rowCount * sizeof(RowRecord));
  h.streamOffset = pushdb_detail::alignUp(h.blocksOffset + blockCount * sizeof(BlockRecord));
  h.streamSize = streamSize;
  h.payloadOffset = pushdb_detail::kHeaderSize;
  const std::uint64_t fileSize = pushdb_detail::alignUp(h.streamOffset + streamSize);
  h.payloadSize = fileSize - h.payloadOffset;
  h.positionQuantum = pushdb_detail::kPositionQuantum;
  h.yawQuantum = pushdb_detail::kYawQuantum;
  h.blockSamples = pushdb_detail::kBlockSamples;
  const std::string producer = producerString();
  std::memcpy(h.producer, producer.data(), std::min(producer.size(), sizeof h.producer - 1));

  auto storage = std::make_unique<Storage>(std::move(region));
  storage->owned.assign(fileSize / 8, 0);
  auto* base = reinterpret_cast<std::byte*>(storage->owned.data());
  for (std::size_t row = 0; row < rowCount; ++row) {
    const Slot& slot = slots[row];
    std::memcpy(base + h.rowsOffset + row * sizeof(RowRecord), &slot.record, sizeof(RowRecord));
    if (!slot.coded.blocks.empty()) {
      std::memcpy(base + h.blocksOffset + slot.record.firstBlock * sizeof(BlockRecord),
                  slot.coded.blocks.data(), slot.coded.blocks.size() * sizeof(BlockRecord));
    }
    if (!slot.coded.stream.empty()) {
      std::memcpy(base + h.streamOffset + slot.coded.blocks.front().streamOffset,
                  slot.coded.stream.data(), slot.coded.stream.size());
    }
  }
  h.payloadChecksum = pushdb_detail::hash64(base + h.payloadOffset, h.payloadSize);
  h.headerChecksum = headerChecksumOf(h);
  std::memcpy(base, &h, sizeof h);
  storage->data = base;
  storage->size = fileSize;
  storage->bind();
  return std::shared_ptr<const PushTable>(new PushTable(in, std::move(storage)));
}

// -----------------------------------------------------------------------------------------------
// Load.

const char* toString(PushTable::LoadProblem problem) {
  using P = PushTable::LoadProblem;
  switch (problem) {
    case P::kNone:
      return "valid";
    case P::kMissing:
      return "missing";
    case P::kIoError:
      return "unreadable";
    case P::kTruncated:
      return "truncated";
    case P::kNotATable:
      return "not a push table";
    case P::kWrongEndianness:
      return "of foreign byte order";
    case P::kWrongVersion:
      return "of another format or engine version";
    case P::kCorruptHeader:
      return "corrupt (header)";
    case P::kKeyMismatch:
      return "for other inputs (key mismatch)";
    case P::kCorruptPayload:
      return "corrupt (payload)";
  }
  return "unknown";
}

PushTable::LoadResult PushTable::load(const std::filesystem::path& file,
                                      const PushTableInputs& inputs) {
  LoadResult out;
  auto fail = [&](LoadProblem p, const std::string& detail) {
    out.problem = p;
    out.table.reset();
    out.message = fmt::format("push table '{}' is {}{}{}", file.string(), toString(p),
                              detail.empty() ? "" : ": ", detail);
    return out;
  };
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT || errno == ENOTDIR) return fail(LoadProblem::kMissing, "");
    return fail(LoadProblem::kIoError, std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return fail(LoadProblem::kIoError, "not a regular file");
  }
  const auto fileSize = static_cast<std::size_t>(st.st_size);
  if (fileSize < pushdb_detail::kHeaderSize) {
    ::close(fd);
    return fail(LoadProblem::kTruncated, fmt::format("{} bytes, shorter than the {}-byte header",
                                                     fileSize, pushdb_detail::kHeaderSize));
  }
  void* map = ::mmap(nullptr, fileSize, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED) return fail(LoadProblem::kIoError, std::strerror(errno));

  pushdb_detail::ContactRegion region(inputs.hand.parts(), inputs.object);
  auto storage = std::make_unique<Storage>(std::move(region));
  storage->map = map;
  storage->mapSize = fileSize;
  storage->data = static_cast<const std::byte*>(map);
  storage->size = fileSize;
  FileHeader h;
  std::memcpy(&h, storage->data, sizeof h);

  if (std::memcmp(h.magic, pushdb_detail::kMagic, sizeof h.magic) != 0) {
    return fail(LoadProblem::kNotATable, "bad magic");
  }
  if (h.endianProbe != pushdb_detail::kEndianProbe) {
    return fail(LoadProblem::kWrongEndianness, fmt::format("probe {:#010x}", h.endianProbe));
  }
  if (h.formatVersion != kPushTableFormatVersion || h.engineVersion != kPushEngineVersion) {
    return fail(LoadProblem::kWrongVersion,
                fmt::format("format {} engine {}, expected format {} engine {}", h.formatVersion,
                            h.engineVersion, kPushTableFormatVersion, kPushEngineVersion));
  }
  if (h.headerSize != pushdb_detail::kHeaderSize || headerChecksumOf(h) != h.headerChecksum) {
    return fail(LoadProblem::kCorruptHeader, "header checksum mismatch");
  }
  const PushTableKey expected = pushTableKey(inputs);
  if (h.keyLow != expected.low || h.keyHigh != expected.high) {
    return fail(LoadProblem::kKeyMismatch, fmt::format("key {:016x}{:016x}, expected {}", h.keyHigh,
                                                       h.keyLow, expected.hex()));
  }
  // Sizes: the header is trusted from here on (checksummed), but check its arithmetic anyway.
  const GridLayout g = layoutOf(inputs, storage->region);
  const std::uint64_t rowsEnd = h.rowsOffset + h.rowCount * sizeof(RowRecord);
  const bool shapeOk =
      h.rowStride == sizeof(RowRecord) && h.blockStride == sizeof(BlockRecord) &&
      h.blockSamples == pushdb_detail::kBlockSamples &&
      h.positionQuantum == pushdb_detail::kPositionQuantum &&
      h.yawQuantum == pushdb_detail::kYawQuantum &&
      h.yCount == static_cast<std::uint32_t>(g.yCount) &&
      h.yawCount == static_cast<std::uint32_t>(g.yawCount) &&
      h.rowCount == static_cast<std::uint64_t>(g.yCount) * g.yawCount &&
      h.payloadOffset == pushdb_detail::kHeaderSize && h.rowsOffset == pushdb_detail::kHeaderSize &&
      h.blockCount < (std::uint64_t{1} << 36) &&
      h.streamSize <= std::numeric_limits<std::uint32_t>::max() &&
      h.blocksOffset == pushdb_detail::alignUp(rowsEnd) &&
      h.streamOffset ==
          pushdb_detail::alignUp(h.blocksOffset + h.blockCount * sizeof(BlockRecord)) &&
      h.payloadSize == pushdb_detail::alignUp(h.streamOffset + h.streamSize) - h.payloadOffset;
  if (!shapeOk) return fail(LoadProblem::kCorruptHeader, "inconsistent sizes");
  if (h.payloadOffset + h.payloadSize > fileSize) {
    return fail(LoadProblem::kTruncated, fmt::format("{} bytes, the header says {}", fileSize,
                                                     h.payloadOffset + h.payloadSize));
  }
  if (h.payloadOffset + h.payloadSize < fileSize) {
    return fail(LoadProblem::kCorruptPayload,
                fmt::format("{} trailing bytes", fileSize - h.payloadOffset - h.payloadSize));
  }
  if (pushdb_detail::hash64(storage->data + h.payloadOffset, h.payloadSize) != h.payloadChecksum) {
    return fail(LoadProblem::kCorruptPayload, "payload checksum mismatch");
  }
  storage->bind();
  // The rows' blocks must follow each other in row order and decode to exactly the bytes
  // between them (a checksum guards against accidents, this against a bug in a producer); from
  // here on a lookup reads only what this pass has read.
  const std::uint64_t maxSamples =
      std::lround(inputs.grid.distance / inputs.grid.sampleSpacing) + 1;
  const auto* stream = reinterpret_cast<const std::uint8_t*>(storage->stream);
  std::uint64_t nextBlock = 0;
  std::uint64_t nextByte = 0;
  for (std::uint64_t i = 0; i < h.rowCount; ++i) {
    const RowRecord& r = storage->rows[i];
    const bool contact = (r.flags & pushdb_detail::kRowContact) != 0;
    const std::uint64_t blocks = (std::uint64_t{r.sampleCount} + pushdb_detail::kBlockSamples - 1) /
                                 pushdb_detail::kBlockSamples;
    bool ok = r.firstBlock == nextBlock && blocks <= h.blockCount - nextBlock &&
              r.sampleCount <= maxSamples && contact == (r.sampleCount > 0) && r.tail <= 2 &&
              (!contact || (r.firstPart > 0 && r.firstPart <= inputs.hand.parts().size()));
    for (std::uint64_t b = 0; ok && b < blocks; ++b) {
      const BlockRecord& block = storage->blocks[nextBlock + b];
      const auto count = static_cast<std::uint32_t>(std::min<std::uint64_t>(
          pushdb_detail::kBlockSamples, r.sampleCount - b * pushdb_detail::kBlockSamples));
      ok = block.streamOffset == nextByte;
      if (!ok) break;
      const std::size_t used =
          pushdb_detail::checkBlock(block, count, stream + nextByte, h.streamSize - nextByte);
      ok = used > 0 || count == 1;
      nextByte += used;
    }
    if (!ok) return fail(LoadProblem::kCorruptPayload, fmt::format("row {} is inconsistent", i));
    nextBlock += blocks;
  }
  if (nextBlock != h.blockCount || nextByte != h.streamSize) {
    return fail(LoadProblem::kCorruptPayload, "blocks or residuals that no row uses");
  }
  out.problem = LoadProblem::kNone;
  out.table = std::shared_ptr<const PushTable>(new PushTable(inputs, std::move(storage)));
  return out;
}

// -----------------------------------------------------------------------------------------------
// Refined rows, kept beside the table.

std::size_t PushTable::refinedRowsHeld() const { return refined_->held(); }

void PushTable::saveRefinedRows(const std::filesystem::path& file) const {
  writeFileAtomically(file, refined_->serialize(key_.low, key_.high));
}

std::optional<std::string> PushTable::loadRefinedRows(const std::filesystem::path& file) const {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return std::nullopt;
  auto problem = [&](std::string_view what) {
    return fmt::format("refined rows '{}' are not used: {}", file.string(), what);
  };
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) return problem(ec.message());
  if (size > kMaxRefinedFileBytes) {
    return problem(
        fmt::format("{} bytes, more than the {} a file may have", size, kMaxRefinedFileBytes));
  }
  // Kept by the rows, which are decoded from it when first needed; not zeroed first.
  std::shared_ptr<std::byte[]> bytes(new std::byte[static_cast<std::size_t>(size)]);
  std::ifstream in(file, std::ios::binary);
  in.read(reinterpret_cast<char*>(bytes.get()), static_cast<std::streamsize>(size));
  if (!in) return problem("it could not be read whole");
  if (auto why = refined_->absorb(std::move(bytes), static_cast<std::size_t>(size), key_.low,
                                  key_.high, file.string())) {
    return problem(*why);
  }
  return std::nullopt;
}

}  // namespace clutterplan
