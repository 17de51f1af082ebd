#include "pushdb/trajectory_codec.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "clutterplan/core/error.hpp"

namespace clutterplan::pushdb_detail {

namespace {

constexpr std::array<double, 3> kQuanta = {kPositionQuantum, kPositionQuantum, kYawQuantum};
constexpr std::uint8_t kEscape = 8;  // the nibble of −8, which a short residual never uses
constexpr std::int64_t kShortLimit = 7;

std::uint64_t zigzag(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}

std::int64_t unzigzag(std::uint64_t z) {
  return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1u);
}

// std::llround's answer (halves away from zero), inline: a build rounds every sample it codes.
// The truncation and the remainder are exact for any |x| below 2^62; beyond, the library rounds.
std::int64_t roundHalfAway(double x) {
  if (!(std::abs(x) < 0x1p62)) return std::llround(x);
  const auto truncated = static_cast<std::int64_t>(x);
  const double rest = x - static_cast<double>(truncated);
  return truncated + (rest >= 0.5 ? 1 : 0) - (rest <= -0.5 ? 1 : 0);
}

std::array<std::int64_t, 3> quantise(const SampleRecord& s) {
  const std::array<double, 3> v = {s.x, s.y, s.yaw};
  std::array<std::int64_t, 3> q{};
  for (std::size_t c = 0; c < 3; ++c) {
    const double steps = v[c] / kQuanta[c];
    if (!(std::abs(steps) <= static_cast<double>(kMaxQuantised - 1))) {
      throw InvalidArgument(fmt::format(
          "push table: a trajectory value {} lies beyond what a table stores (±{} steps of {})",
          v[c], kMaxQuantised, kQuanta[c]));
    }
    q[c] = roundHalfAway(steps);
  }
  return q;
}

class NibbleWriter {
 public:
  explicit NibbleWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void put(std::uint8_t nibble) {
    if (!high_) {
      out_.push_back(nibble);
    } else {
      out_.back() = static_cast<std::uint8_t>(out_.back() | (nibble << 4));
    }
    high_ = !high_;
  }
  void residual(std::int64_t r) {
    if (r >= -kShortLimit && r <= kShortLimit) {
      put(static_cast<std::uint8_t>(r & 0xF));
      return;
    }
    std::uint64_t z = zigzag(r);
    int length = 0;
    for (std::uint64_t t = z; t != 0; t >>= 4) ++length;
    put(kEscape);
    put(static_cast<std::uint8_t>(length - 1));
    for (int i = 0; i < length; ++i, z >>= 4) put(static_cast<std::uint8_t>(z & 0xF));
  }
  void endBlock() { high_ = false; }

 private:
  std::vector<std::uint8_t>& out_;
  bool high_ = false;
};

// Reads nibbles, low first; kChecked: never past `available` bytes, and long residuals bounded.
template <bool kChecked>
class NibbleReader {
 public:
  NibbleReader(const std::uint8_t* bytes, std::size_t available)
      : bytes_(bytes), limit_(2 * available) {}
  bool get(std::uint32_t& nibble) {
    if (kChecked && at_ >= limit_) return false;
    nibble = (bytes_[at_ >> 1] >> ((at_ & 1u) << 2)) & 0xFu;
    ++at_;
    return true;
  }
  bool residual(std::int64_t& r) {
    std::uint32_t n = 0;
    if (!get(n)) return false;
    if (n != kEscape) {
      r = static_cast<std::int64_t>(n) - static_cast<std::int64_t>((n & 8u) << 1);
      return true;
    }
    std::uint32_t length = 0;
    if (!get(length)) return false;
    std::uint64_t z = 0;
    for (std::uint32_t i = 0; i <= length; ++i) {
      if (!get(n)) return false;
      z |= std::uint64_t{n} << (4 * i);
    }
    r = unzigzag(z);
    return !kChecked || (r <= 4 * kMaxQuantised && r >= -4 * kMaxQuantised);
  }
  std::size_t bytesUsed() const { return (at_ + 1) / 2; }

 private:
  const std::uint8_t* bytes_;
  std::size_t limit_;
  std::size_t at_ = 0;
};

SampleRecord dequantise(const std::array<std::int64_t, 3>& q) {
  return {static_cast<double>(q[0]) * kPositionQuantum,
          static_cast<double>(q[1]) * kPositionQuantum, static_cast<double>(q[2]) * kYawQuantum};
}

// The decoder of all three: returns the bytes used, or 0 when checked and the bytes are not a
// block; without kWrite it only reads them (a check, whose samples nobody keeps).
template <bool kChecked, bool kWrite = true>
std::size_t decode(const BlockRecord& block, std::uint32_t count, const std::uint8_t* bytes,
                   std::size_t available, SampleRecord* out) {
  std::array<std::int64_t, 3> before{};
  std::array<std::int64_t, 3> last{};
  for (std::size_t c = 0; c < 3; ++c) before[c] = last[c] = block.first[c];
  if constexpr (kWrite) out[0] = dequantise(last);
  NibbleReader<kChecked> reader(bytes, available);
  for (std::uint32_t i = 1; i < count; ++i) {
    std::array<std::int64_t, 3> q{};
    for (std::size_t c = 0; c < 3; ++c) {
      std::int64_t r = 0;
      if (!reader.residual(r)) return 0;
      q[c] = (i == 1 ? last[c] : 2 * last[c] - before[c]) + r;
      if (kChecked && (q[c] > kMaxQuantised || q[c] < -kMaxQuantised)) return 0;
    }
    if constexpr (kWrite) out[i] = dequantise(q);
    before = last;
    last = q;
  }
  return count == 1 ? 0 : reader.bytesUsed();
}

}  // namespace

double quantised(double value, double quantum) {
  return static_cast<double>(roundHalfAway(value / quantum)) * quantum;
}

CodedRow encodeRow(std::span<const SampleRecord> samples) {
  CodedRow row;
  NibbleWriter writer(row.stream);
  for (std::size_t begin = 0; begin < samples.size(); begin += kBlockSamples) {
    const std::size_t end = std::min(samples.size(), begin + kBlockSamples);
    const auto first = quantise(samples[begin]);
    BlockRecord block{};
    for (std::size_t c = 0; c < 3; ++c) block.first[c] = static_cast<std::int32_t>(first[c]);
    CLUTTERPLAN_INVARIANT(row.stream.size() <= UINT32_MAX, "push table: residual stream > 4 GB");
    block.streamOffset = static_cast<std::uint32_t>(row.stream.size());
    row.blocks.push_back(block);
    auto before = first;  // q[i − 2]
    auto last = first;    // q[i − 1]
    for (std::size_t i = begin + 1; i < end; ++i) {
      const auto q = quantise(samples[i]);
      for (std::size_t c = 0; c < 3; ++c) {
        const std::int64_t predicted = i == begin + 1 ? last[c] : 2 * last[c] - before[c];
        writer.residual(q[c] - predicted);
      }
      before = last;
      last = q;
    }
    writer.endBlock();
  }
  return row;
}

std::size_t decodeBlock(const BlockRecord& block, std::uint32_t count, const std::uint8_t* bytes,
                        std::size_t available, SampleRecord* out) {
  if (count == 0 || count > kBlockSamples) return 0;
  return decode<true>(block, count, bytes, available, out);
}

std::size_t checkBlock(const BlockRecord& block, std::uint32_t count, const std::uint8_t* bytes,
                       std::size_t available) {
  if (count == 0 || count > kBlockSamples) return 0;
  return decode<true, false>(block, count, bytes, available, nullptr);
}

void decodeTrustedBlock(const BlockRecord& block, std::uint32_t count, const std::uint8_t* bytes,
                        SampleRecord* out) {
  (void)decode<false>(block, count, bytes, 0, out);
}

}  // namespace clutterplan::pushdb_detail
