#include "pushdb/trajectory_codec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>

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
  std::size_t position() const { return at_; }  // in nibbles
  void skip(std::size_t nibbles) { at_ += nibbles; }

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

constexpr std::size_t kUnsettled = ~std::size_t{0};

// checkBlock's answer where a scan of the nibbles settles it (count ≥ 2), else kUnsettled. The
// scan skips the short residuals up to the next escape sixteen at a time (a word has a nibble 8
// where its xor with 0x88…8 has a zero nibble, and the borrow of subtracting 0x11…1 marks the
// lowest exactly), reads the others as the decoder does, and keeps the largest magnitude R.
// Every second difference of a channel is a residual, so by sample i it has moved at most
// R·i·(i + 1)/2 steps from the block's first sample: where that keeps it within ±kMaxQuantised,
// the decoder's bounds hold and its answer is the bytes the scan took. A residual that does not
// read (the nibbles run out, or it is out of bounds) fails the decoder too: 0.
std::size_t scanBlock(const BlockRecord& block, std::uint32_t count, const std::uint8_t* bytes,
                      std::size_t available) {
  constexpr std::uint64_t kEights = 0x8888888888888888ull;
  constexpr std::uint64_t kOnes = 0x1111111111111111ull;
  NibbleReader<true> reader(bytes, available);
  std::size_t residuals = 3 * std::size_t{count - 1};
  std::uint64_t largest = kShortLimit;
  while (residuals > 0) {
    const std::size_t at = reader.position();
    if ((at >> 1) + sizeof(std::uint64_t) <= available) {
      std::uint64_t word = 0;
      std::memcpy(&word, bytes + (at >> 1), sizeof word);
      const std::size_t odd = at & 1u;
      word >>= 4 * odd;  // the nibble shifted in on top is 0, not an escape
      const std::uint64_t x = word ^ kEights;
      const std::uint64_t escapes = (x - kOnes) & ~x & kEights;
      const std::size_t valid = 16 - odd;
      const std::size_t run =
          std::min<std::size_t>(escapes == 0 ? 16 : std::countr_zero(escapes) / 4, valid);
      if (run >= residuals) {
        reader.skip(residuals);
        break;
      }
      reader.skip(run);
      residuals -= run;
      if (run == valid) continue;  // no escape among them
    }
    std::int64_t r = 0;
    if (!reader.residual(r)) return 0;
    const std::uint64_t magnitude =
        r < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(r) : static_cast<std::uint64_t>(r);
    largest = std::max(largest, magnitude);
    --residuals;
  }
  if (largest > static_cast<std::uint64_t>(kMaxQuantised)) return kUnsettled;
  const auto drift = static_cast<std::int64_t>(largest) * (count - 1) * count / 2;
  for (std::int32_t first : block.first) {
    if (std::abs(std::int64_t{first}) + drift > kMaxQuantised) return kUnsettled;
  }
  return reader.bytesUsed();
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
  if (count > 1) {
    if (const std::size_t used = scanBlock(block, count, bytes, available); used != kUnsettled) {
      return used;
    }
  }
  return decode<true, false>(block, count, bytes, available, nullptr);
}

void decodeTrustedBlock(const BlockRecord& block, std::uint32_t count, const std::uint8_t* bytes,
                        SampleRecord* out) {
  // The linear prediction as running sums: q[i] − q[i − 1] = (q[i − 1] − q[i − 2]) + r, and
  // q[1] − q[0] = r, the same integers as decode()'s; the three channels in registers.
  NibbleReader<false> reader(bytes, 0);
  std::int64_t x = block.first[0];
  std::int64_t y = block.first[1];
  std::int64_t yaw = block.first[2];
  std::int64_t dx = 0;
  std::int64_t dy = 0;
  std::int64_t dyaw = 0;
  out[0] = dequantise({x, y, yaw});
  auto next = [&](std::int64_t rx, std::int64_t ry, std::int64_t ryaw, std::uint32_t i) {
    dx += rx;
    dy += ry;
    dyaw += ryaw;
    x += dx;
    y += dy;
    yaw += dyaw;
    out[i] = dequantise({x, y, yaw});
  };
  std::uint32_t i = 1;
  while (i < count) {
    if constexpr (std::endian::native == std::endian::little) {
      // Every residual takes a nibble at least, so where 16 lie ahead in the block a word read
      // here stays within it: the samples of its first 15 nibbles that hold no escape (as
      // scanBlock finds them) are decoded from the word at once.
      if (3 * (count - i) >= 16) {
        constexpr std::uint64_t kEights = 0x8888888888888888ull;
        constexpr std::uint64_t kOnes = 0x1111111111111111ull;
        const std::size_t at = reader.position();
        std::uint64_t word = 0;
        std::memcpy(&word, bytes + (at >> 1), sizeof word);
        word >>= 4 * (at & 1u);
        const std::uint64_t flipped = word ^ kEights;
        const std::uint64_t escapes = (flipped - kOnes) & ~flipped & kEights;
        const int run = escapes == 0 ? 15 : std::min(15, std::countr_zero(escapes) / 4);
        const auto samples = std::min(static_cast<std::uint32_t>(run / 3), count - i);
        auto nibble = [](std::uint64_t n) {  // a short residual: the nibble's two's complement
          return static_cast<std::int64_t>(n) - static_cast<std::int64_t>((n & 8u) << 1);
        };
        for (std::uint32_t k = 0; k < samples; ++k, word >>= 12) {
          next(nibble(word & 0xFu), nibble((word >> 4) & 0xFu), nibble((word >> 8) & 0xFu), i++);
        }
        reader.skip(3 * std::size_t{samples});
        if (samples > 0) continue;
      }
    }
    std::int64_t rx = 0;
    std::int64_t ry = 0;
    std::int64_t ryaw = 0;
    (void)reader.residual(rx);  // unchecked: always reads
    (void)reader.residual(ry);
    (void)reader.residual(ryaw);
    next(rx, ry, ryaw, i++);
  }
}

}  // namespace clutterplan::pushdb_detail
