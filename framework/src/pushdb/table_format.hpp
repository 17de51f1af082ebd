#pragma once
// The binary layout of a push table file (docs/pushdb.md, "File format"). Private to pushdb.
//
//   [0, 256)            FileHeader
//   [rowsOffset, …)     RowRecord[rowCount]       (64-byte aligned)
//   [samplesOffset, …)  SampleRecord[sampleCount] (64-byte aligned)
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
  std::uint32_t sampleStride;
  std::uint64_t sampleCount;
  std::uint64_t rowsOffset;
  std::uint64_t samplesOffset;
  std::uint64_t payloadOffset;
  std::uint64_t payloadSize;
  std::uint64_t payloadChecksum;  // XXH3-64 of [payloadOffset, payloadOffset + payloadSize)
  std::uint64_t headerChecksum;   // XXH3-64 of the header with this field zero
  char producer[64];              // NUL-padded, e.g. "clutterplan 0.1.0 pushdb engine 1"
  std::uint8_t reserved[32];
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
  double contactX;         // x of the contact pose (largest x touching the hand); 0 if none
  double rearX;            // smallest x touching the hand; at or below it nothing is touched
  double graspableTravel;  // hand travel from the contact pose to graspable; < 0 if never
  std::uint64_t firstSample;
  std::uint32_t sampleCount;  // stored samples, at travel 0, Δ, 2Δ, …
  std::uint8_t tail;          // Tail
  std::uint8_t flags;         // kRow*
  std::uint16_t firstPart;    // 1 + index of the hand part first touched; 0 without contact
};
static_assert(sizeof(RowRecord) == 40);
static_assert(std::is_trivially_copyable_v<RowRecord>);

struct SampleRecord {
  double x;  // X_H0O of the row's push, H0 = the hand at the start of the stored push
  double y;
  double yaw;
};
static_assert(sizeof(SampleRecord) == 24);

inline std::uint64_t alignUp(std::uint64_t n) {
  return (n + kArrayAlignment - 1) / kArrayAlignment * kArrayAlignment;
}

}  // namespace clutterplan::pushdb_detail
