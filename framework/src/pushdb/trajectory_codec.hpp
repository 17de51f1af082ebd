#pragma once
// Coding of a row's samples (docs/pushdb.md, "File format"). Private to pushdb.
//
// Each sample is quantised to kPositionQuantum / kYawQuantum, so a decoded sample is within half
// a step of the engine's. A row is cut into blocks of kBlockSamples; a block stores its first
// sample whole (BlockRecord::first) and every later one as the residual of a linear prediction
// from the two before it (from the first alone for the second sample), channel by channel.
// Trajectories are smooth, so nearly all residuals are a few steps: a residual in [−7, 7] takes
// one nibble; any other is nibble 8, then L − 1, then the L nibbles of its zigzag code (low
// first). A block's nibbles start on a byte and end padded with a zero nibble. Decoding is exact
// integer arithmetic from the block's first sample: no error accumulates along a row.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "pushdb/table_format.hpp"

namespace clutterplan::pushdb_detail {

/// Quantised values beyond this are refused (the first sample of a block is an int32; residuals
/// and decoded values are bounded well below the doubles' exact integers).
inline constexpr std::int64_t kMaxQuantised = std::int64_t{1} << 31;

/// std::llround's answer (halves away from zero), inline: a build rounds every sample it codes,
/// and a lookup every travel it reads. The truncation and the remainder are exact for any |x|
/// below 2^62; beyond, the library rounds.
inline std::int64_t roundHalfAway(double x) {
  if (!(std::abs(x) < 0x1p62)) return std::llround(x);
  const auto truncated = static_cast<std::int64_t>(x);
  const double rest = x - static_cast<double>(truncated);
  return truncated + (rest >= 0.5 ? 1 : 0) - (rest <= -0.5 ? 1 : 0);
}

/// The value a stored sample decodes to: `value` rounded to a multiple of `quantum`.
double quantised(double value, double quantum);

/// One row's samples coded: its blocks (stream offsets relative to `stream`'s start) and their
/// residual bytes.
struct CodedRow {
  std::vector<BlockRecord> blocks;
  std::vector<std::uint8_t> stream;
};

/// Codes a row's samples (yaw continuous along the row). Throws InvalidArgument when a value is
/// not finite or lies beyond ±kMaxQuantised steps (over 21 km, or 2·10⁵ rad).
CodedRow encodeRow(std::span<const SampleRecord> samples);

/// Decodes a block of `count` samples (1 ≤ count ≤ kBlockSamples) whose residuals start at
/// `bytes`, reading at most `available` bytes, into out[0, count). Returns the bytes the block
/// takes, or 0 if they do not decode to `count` samples within `available` bytes (a block of one
/// sample takes 0 bytes and always decodes).
std::size_t decodeBlock(const BlockRecord& block, std::uint32_t count, const std::uint8_t* bytes,
                        std::size_t available, SampleRecord* out);

/// decodeBlock's answer without the samples: how a load checks a block it does not keep decoded.
std::size_t checkBlock(const BlockRecord& block, std::uint32_t count, const std::uint8_t* bytes,
                       std::size_t available);

/// decodeBlock for lookups: the block must have decoded with decodeBlock before (a load checks
/// every block; a build codes them itself), so nothing is checked again.
void decodeTrustedBlock(const BlockRecord& block, std::uint32_t count, const std::uint8_t* bytes,
                        SampleRecord* out);

}  // namespace clutterplan::pushdb_detail
