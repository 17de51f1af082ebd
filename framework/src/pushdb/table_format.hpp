#pragma once
// The binary layout of a push table file (docs/pushdb.md, "File format"). Private to pushdb.
//
//   [0, 256)            FileHeader
//   [rowsOffset, …)     RowRecord[rowCount]       (64-byte aligned)
//   [blocksOffset, …)   BlockRecord[blockCount]   (64-byte aligned)
//   [streamOffset, …)   residual bytes            (64-byte aligned, streamSize bytes)
//
// A row's samples are quantised (kPositionQuantum, kYawQuantum) and cut into blocks of
// kBlockSamples: each block holds its first sample whole and codes the others as residuals of a
// linear prediction in the residual stream (trajectory_codec.hpp).
//
// The payload is everything after the header, padding included; its XXH3-64 is in the header.
// Fields are in the producer's native byte order; the endianness probe rejects a foreign one.
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace clutterplan::pushdb_detail {

inline constexpr char kMagic[8] = {'C', 'L', 'P', 'U', 'S', 'H', 'D', 'B'};
inline constexpr std::uint32_t kEndianProbe = 0x01020304u;
inline constexpr std::size_t kHeaderSize = 256;
inline constexpr std::size_t kArrayAlignment = 64;

struct FileHeader {
  char magic[8];
  std::uint32_t formatVersion;
  std::uint32_t headerSize;
  std::uint32_t endianProbe;
  std::uint32_t engineVersion;
  std::uint64_t keyLow;
  std::uint64_t keyHigh;
  std::uint32_t yCount;
  std::uint32_t yawCount;
  double yMin;
  double yStep;
  double yawStep;
  double distance;
  double sampleSpacing;
  std::uint64_t rowCount;
  std::uint32_t rowStride;
  std::uint32_t blockStride;
  std::uint64_t blockCount;
  std::uint64_t rowsOffset;
  std::uint64_t blocksOffset;
  std::uint64_t streamOffset;
  std::uint64_t streamSize;
  std::uint64_t payloadOffset;
  std::uint64_t payloadSize;
  std::uint64_t payloadChecksum;  // XXH3-64 of [payloadOffset, payloadOffset + payloadSize)
  std::uint64_t headerChecksum;   // XXH3-64 of the header with this field zero
  double positionQuantum;         // kPositionQuantum [m]
  double yawQuantum;              // kYawQuantum [rad]
  std::uint32_t blockSamples;     // kBlockSamples
  std::uint32_t reserved0;
  char producer[48];  // NUL-padded, e.g. "clutterplan 0.1.0 pushdb engine 3"
  std::uint8_t reserved[8];
};
static_assert(sizeof(FileHeader) == kHeaderSize);
static_assert(std::is_trivially_copyable_v<FileHeader>);

/// What happens after a row's last stored sample.
enum class Tail : std::uint8_t {
  kNone = 0,     // every sample up to the full distance is stored (or the row has no contact)
  kRest = 1,     // the object stays where the last sample has it (in the start frame H0)
  kCarried = 2,  // the object rides with the hand: fixed in H, advancing with the travel in H0
};

inline constexpr std::uint8_t kRowContact = 1;  // the push touches the object in this row
inline constexpr std::uint8_t kRowMoved = 2;    // the simulated object moved

struct RowRecord {
  double contactX;            // x of the contact pose (largest x touching the hand); 0 if none
  double rearX;               // smallest x touching the hand; at or below it nothing is touched
  double graspableTravel;     // hand travel from the contact pose to graspable; < 0 if never
  std::uint64_t firstBlock;   // its samples are in blocks [firstBlock, firstBlock + ⌈n / 32⌉)
  std::uint32_t sampleCount;  // n stored samples, at travel 0, Δ, 2Δ, …
  std::uint8_t tail;          // Tail
  std::uint8_t flags;         // kRow*
  std::uint16_t firstPart;    // 1 + index of the hand part first touched; 0 without contact
};
static_assert(sizeof(RowRecord) == 40);
static_assert(std::is_trivially_copyable_v<RowRecord>);

/// Samples per block: a lookup decodes at most this many from the block's first.
inline constexpr std::uint32_t kBlockSamples = 32;
/// Quantisation steps: a stored sample is within half of one of the engine's [m, rad].
inline constexpr double kPositionQuantum = 1e-5;
inline constexpr double kYawQuantum = 1e-4;

struct BlockRecord {
  std::int32_t first[3];       // the block's first sample, quantised: x, y, yaw (yaw unwrapped)
  std::uint32_t streamOffset;  // where its residuals start in the stream [bytes]
};
static_assert(sizeof(BlockRecord) == 16);
static_assert(std::is_trivially_copyable_v<BlockRecord>);

/// A sample as a row holds it once decoded: X_H0O of the row's push, H0 = the hand at the start
/// of the stored push; the yaw is continuous along the row (not wrapped).
struct SampleRecord {
  double x;
  double y;
  double yaw;
};

inline std::uint64_t alignUp(std::uint64_t n) {
  return (n + kArrayAlignment - 1) / kArrayAlignment * kArrayAlignment;
}

}  // namespace clutterplan::pushdb_detail
