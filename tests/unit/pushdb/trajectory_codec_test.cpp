// The coding of a push table's trajectories (trajectory_codec.hpp): every decoded sample within
// half a quantisation step of the sample coded, whatever the residuals; damaged residuals
// detected, never read past; and the tables of the generator's household objects under 1 MB.
#include "pushdb/trajectory_codec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <random>
#include <vector>

#include "clutterplan/core/error.hpp"
#include "clutterplan/pushdb/push_table.hpp"
#include "clutterplan/scene/scene_generator.hpp"

namespace clutterplan::pushdb_detail {
namespace {

// Decodes every block of a coded row back into samples.
std::vector<SampleRecord> decodeRow(const CodedRow& row, std::size_t count) {
  std::vector<SampleRecord> out(count);
  for (std::size_t b = 0; b < row.blocks.size(); ++b) {
    const std::size_t begin = b * kBlockSamples;
    const auto n = static_cast<std::uint32_t>(std::min<std::size_t>(kBlockSamples, count - begin));
    const std::size_t offset = row.blocks[b].streamOffset;
    const std::size_t used = decodeBlock(row.blocks[b], n, row.stream.data() + offset,
                                         row.stream.size() - offset, out.data() + begin);
    EXPECT_TRUE(used > 0 || n == 1) << "block " << b;
    const std::size_t next =
        b + 1 < row.blocks.size() ? row.blocks[b + 1].streamOffset : row.stream.size();
    EXPECT_EQ(offset + used, next) << "block " << b;
    // The lookups' decoder reads the same samples, bit for bit.
    std::vector<SampleRecord> trusted(n);
    decodeTrustedBlock(row.blocks[b], n, row.stream.data() + offset, trusted.data());
    for (std::uint32_t i = 0; i < n; ++i) {
      EXPECT_EQ(trusted[i].x, out[begin + i].x);
      EXPECT_EQ(trusted[i].y, out[begin + i].y);
      EXPECT_EQ(trusted[i].yaw, out[begin + i].yaw);
    }
  }
  return out;
}

void expectWithinHalfAStep(const std::vector<SampleRecord>& coded,
                           const std::vector<SampleRecord>& decoded) {
  ASSERT_EQ(coded.size(), decoded.size());
  for (std::size_t i = 0; i < coded.size(); ++i) {
    ASSERT_LE(std::abs(decoded[i].x - coded[i].x), 0.5 * kPositionQuantum + 1e-12) << i;
    ASSERT_LE(std::abs(decoded[i].y - coded[i].y), 0.5 * kPositionQuantum + 1e-12) << i;
    ASSERT_LE(std::abs(decoded[i].yaw - coded[i].yaw), 0.5 * kYawQuantum + 1e-12) << i;
  }
}

TEST(TrajectoryCodec, SmoothRowsCodeInAboutANibblePerValue) {
  // A push: the object carried at 1 mm per sample, turning slowly, then sliding off.
  std::vector<SampleRecord> row;
  for (int i = 0; i < 501; ++i) {
    const double s = i * 1e-3;
    row.push_back(
        {0.05 + s - 0.02 * std::max(0.0, s - 0.3), 0.01 * std::sin(3.0 * s), 0.3 + 0.8 * s});
  }
  const CodedRow coded = encodeRow(row);
  EXPECT_EQ(coded.blocks.size(), (row.size() + kBlockSamples - 1) / kBlockSamples);
  expectWithinHalfAStep(row, decodeRow(coded, row.size()));
  // Three values per sample at half a byte each, plus an escape for the x step of each block's
  // second sample (it is predicted from the first alone).
  EXPECT_LE(coded.stream.size(), row.size() * 3 / 2 + 3 * coded.blocks.size());
}

TEST(TrajectoryCodec, AnyResidualRoundTrips) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<SampleRecord> row;
  for (int i = 0; i < 300; ++i) {
    // Jumps of every magnitude, up to the limit of what a table stores.
    const double scale = std::pow(10.0, static_cast<double>(i % 9) - 6.0);
    row.push_back({unit(rng) * scale * 1e2, unit(rng) * scale, unit(rng) * scale * 1e3});
  }
  row.push_back({2.1e4, -2.1e4, 2.1e5});  // near ±2³¹ steps
  row.push_back({-2.1e4, 2.1e4, -2.1e5});
  expectWithinHalfAStep(row, decodeRow(encodeRow(row), row.size()));
  // One sample, or none.
  expectWithinHalfAStep({row[0]}, decodeRow(encodeRow({row.data(), 1}), 1));
  EXPECT_TRUE(encodeRow({}).blocks.empty());
}

TEST(TrajectoryCodec, RoundsAsTheLibraryDoes) {
  // The coder (and a lookup, for the travels it reads) rounds without std::llround; halves go
  // away from zero as llround's do, so the bytes of a table do not depend on which of the two
  // rounded.
  std::vector<double> values = {0.0,
                                -0.0,
                                0.5,
                                -0.5,
                                1.5,
                                -1.5,
                                2.5,
                                -2.5,
                                0.49999999999999994,
                                -0.49999999999999994,
                                1e15 + 0.5,
                                -1e15 - 0.5,
                                0x1p52 + 1.0,
                                0x1p61,
                                -0x1p61,
                                0x1p63};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> any(-4e4, 4e4);
  for (int i = 0; i < 100000; ++i) {
    values.push_back(any(rng));
    values.push_back(std::round(any(rng)) + (i % 2 == 0 ? 0.5 : -0.5));
  }
  for (double v : values) {
    EXPECT_EQ(roundHalfAway(v), std::llround(v)) << v;
    EXPECT_EQ(quantised(v, 1.0), static_cast<double>(std::llround(v))) << v;
    EXPECT_EQ(quantised(v * kYawQuantum, kYawQuantum),
              static_cast<double>(std::llround(v * kYawQuantum / kYawQuantum)) * kYawQuantum)
        << v;
  }
}

TEST(TrajectoryCodec, RefusesWhatItCannotStore) {
  const std::vector<SampleRecord> far = {{0.0, 0.0, 0.0}, {3e4, 0.0, 0.0}};
  EXPECT_THROW(encodeRow(far), InvalidArgument);
  const std::vector<SampleRecord> nan = {{0.0, std::nan(""), 0.0}};
  EXPECT_THROW(encodeRow(nan), InvalidArgument);
}

TEST(TrajectoryCodec, DamagedResidualsAreDetectedWithinTheirBytes) {
  std::vector<SampleRecord> row;
  for (int i = 0; i < 32; ++i) row.push_back({i * 1e-3, 0.0, i * 0.5});  // long residuals
  const CodedRow coded = encodeRow(row);
  ASSERT_EQ(coded.blocks.size(), 1u);
  std::vector<SampleRecord> out(32);
  // Every shorter stream fails; the decoder is given exactly those bytes (a sanitizer run sees
  // any read past them).
  for (std::size_t n = 0; n < coded.stream.size(); ++n) {
    const std::vector<std::uint8_t> cut(coded.stream.begin(), coded.stream.begin() + n);
    EXPECT_EQ(decodeBlock(coded.blocks[0], 32, cut.data(), cut.size(), out.data()), 0u) << n;
    EXPECT_EQ(checkBlock(coded.blocks[0], 32, cut.data(), cut.size()), 0u) << n;
  }
  // A load's check answers as the decoder does, for the whole stream and for garbage.
  EXPECT_EQ(checkBlock(coded.blocks[0], 32, coded.stream.data(), coded.stream.size()),
            coded.stream.size());
  // Garbage decodes to something or fails, never beyond its bytes.
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> bytes(1 + rng() % 200);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    const auto count = static_cast<std::uint32_t>(1 + rng() % 32);
    const std::size_t used =
        decodeBlock(coded.blocks[0], count, bytes.data(), bytes.size(), out.data());
    EXPECT_LE(used, bytes.size());
    EXPECT_EQ(checkBlock(coded.blocks[0], count, bytes.data(), bytes.size()), used);
  }
  EXPECT_EQ(decodeBlock(coded.blocks[0], 0, coded.stream.data(), coded.stream.size(), out.data()),
            0u);
  EXPECT_EQ(decodeBlock(coded.blocks[0], 33, coded.stream.data(), coded.stream.size(), out.data()),
            0u);
  EXPECT_EQ(checkBlock(coded.blocks[0], 0, coded.stream.data(), coded.stream.size()), 0u);
  EXPECT_EQ(checkBlock(coded.blocks[0], 33, coded.stream.data(), coded.stream.size()), 0u);
}

// A check settles most blocks by scanning their nibbles and bounding how far the largest
// residual can move a channel; it must answer as the decoder does wherever it settles. Coded
// blocks of short and long residuals; blocks whose residuals are all one value R, so that they
// move exactly as far as the bound says, with first samples within two steps of where that
// reaches a limit; blocks cut short, and blocks with a bit changed.
TEST(TrajectoryCodec, ChecksAnswerAsTheDecoderOnCodedBlocks) {
  std::mt19937_64 rng(5);
  std::vector<SampleRecord> out(kBlockSamples);
  const double quanta[3] = {kPositionQuantum, kPositionQuantum, kYawQuantum};
  int decoded = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const auto count = static_cast<std::uint32_t>(2 + rng() % (kBlockSamples - 1));
    // One trial in three: every residual R (short or long, either sign). Else mostly short
    // residuals with a long one (up to 2^20 steps) here and there.
    const bool oneWay = rng() % 3 == 0;
    const std::int64_t sign = rng() % 2 == 0 ? 1 : -1;
    const std::int64_t R =
        sign * (rng() % 2 == 0 ? 7 : 8 + static_cast<std::int64_t>(rng() % (1 << 20)));
    std::vector<SampleRecord> samples(count);
    std::int64_t q[3] = {0, 0, 0};
    std::int64_t step[3] = {0, 0, 0};
    for (std::uint32_t i = 0; i < count; ++i) {
      for (int c = 0; c < 3; ++c) {
        if (i == 0) continue;
        std::int64_t r = static_cast<std::int64_t>(rng() % 15) - 7;
        if (rng() % 12 == 0) r = static_cast<std::int64_t>(rng() % (1 << (1 + rng() % 20)));
        step[c] += oneWay ? R : r;
        q[c] += step[c];
      }
      samples[i] = {q[0] * quanta[0], q[1] * quanta[1], q[2] * quanta[2]};
    }
    const CodedRow coded = encodeRow(samples);
    ASSERT_EQ(coded.blocks.size(), 1u);
    BlockRecord block = coded.blocks[0];
    const std::int64_t drift = (R < 0 ? -R : R) * (count - 1) * count / 2;
    for (auto& first : block.first) {
      if (rng() % 2 == 0) continue;
      const std::int64_t delta = static_cast<std::int64_t>(rng() % 5) - 2;
      // Where the drift ends within two steps of the limit it runs to; else anywhere near one.
      const std::int64_t inside =
          oneWay ? drift - delta : static_cast<std::int64_t>(rng() % (std::int64_t{1} << 30));
      const std::int64_t towards = oneWay ? sign : (rng() % 2 == 0 ? 1 : -1);
      first = static_cast<std::int32_t>(
          std::clamp<std::int64_t>(towards * (kMaxQuantised - inside), INT32_MIN, INT32_MAX));
    }
    std::vector<std::uint8_t> bytes = coded.stream;
    if (!bytes.empty() && rng() % 8 == 0) {
      bytes[rng() % bytes.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    }
    const std::size_t available = rng() % 4 == 0 ? rng() % (bytes.size() + 1) : bytes.size();
    const std::size_t used = decodeBlock(block, count, bytes.data(), available, out.data());
    EXPECT_EQ(checkBlock(block, count, bytes.data(), available), used)
        << "trial " << trial << ", " << count << " samples";
    if (used == 0) continue;
    ++decoded;
    // The lookups' decoder reads the same samples from a block that decodes, bit for bit.
    std::vector<SampleRecord> trusted(count);
    decodeTrustedBlock(block, count, bytes.data(), trusted.data());
    for (std::uint32_t i = 0; i < count; ++i) {
      ASSERT_EQ(trusted[i].x, out[i].x) << "trial " << trial << ", sample " << i;
      ASSERT_EQ(trusted[i].y, out[i].y) << "trial " << trial << ", sample " << i;
      ASSERT_EQ(trusted[i].yaw, out[i].yaw) << "trial " << trial << ", sample " << i;
    }
  }
  EXPECT_GT(decoded, 5000);  // most trials are blocks, not garbage
}

// The size target (docs/pushdb.md): the paper grid's table of every object the scene generator
// places, under its most demanding pressure distribution, fits in 1 MB.
TEST(TrajectoryCodec, HouseholdTablesFitInAMegabyte) {
  for (const CatalogObject& object : householdCatalog()) {
    PushTableInputs in;
    in.object = object.shape;
    in.pressure = PressureDistribution::kPeriphery;  // the longest trajectories
    const auto table = PushTable::build(in, {2, {}, {}});
    EXPECT_LE(table->bytes().size(), 1'000'000u) << object.name;
  }
}

}  // namespace
}  // namespace clutterplan::pushdb_detail
