#include "core/protocol/sample_block.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

// Packing is exact (every double bit for bit) and unpacking refuses, without reading out of
// bounds, anything that is not a block this build packs.

namespace hopsweep::protocol {
namespace {

SampleColumns Line(std::size_t n, std::size_t fields) {
  SampleColumns c;
  c.Clear(fields);
  std::vector<double> row(fields);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t f = 0; f < fields; ++f) row[f] = std::sin(0.01 * static_cast<double>(i) + static_cast<double>(f)) * 1e3;
    const auto status = i % 17 == 3 ? model::SampleStatus::kFalls : model::SampleStatus::kOk;
    c.Append(static_cast<std::uint32_t>(i), 0.1 + 1e-3 * static_cast<double>(i), status, SampleRole::kGridPoint,
             100.0f + static_cast<float>(i), row, status == model::SampleStatus::kOk ? "" : "fell at mid-stance");
  }
  return c;
}

TEST(SampleBlockTest, PackThenUnpackGivesBackEveryBit) {
  SampleColumns c = Line(500, 29);
  // Values whose bits a lossy or decimal path would change.
  c.values[0] = -0.0;
  c.values[1] = std::numeric_limits<double>::denorm_min();
  c.values[2] = std::nextafter(1.0, 2.0);
  c.values[3] = std::numeric_limits<double>::max();
  SampleColumns back;
  ASSERT_TRUE(Unpack(Pack(c), back));
  EXPECT_EQ(back, c);
  ASSERT_EQ(back.values.size(), c.values.size());
  for (std::size_t i = 0; i < c.values.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back.values[i]), std::bit_cast<std::uint64_t>(c.values[i])) << i;
  }
  EXPECT_EQ(back.message(3), "fell at mid-stance");
  EXPECT_EQ(back.message(4), "");
  EXPECT_EQ(PackedSampleCount(Pack(c)), 500u);
}

TEST(SampleBlockTest, AnEmptyAndAOneSampleBlockRoundTrip) {
  for (std::size_t n : {0u, 1u}) {
    const SampleColumns c = Line(n, 4);
    SampleColumns back;
    ASSERT_TRUE(Unpack(Pack(c), back)) << n;
    EXPECT_EQ(back, c);
  }
}

TEST(SampleBlockTest, SmoothLinesPackToAFractionOfTheirRawSize) {
  // The delta and plane layout must leave zstd long runs: a theta0 line of smooth values packs
  // well below the 8 bytes per double it holds raw (a broken shuffle gives ~8).
  const SampleColumns c = Line(2048, 29);
  const double bytes_per_value = static_cast<double>(Pack(c).size()) / static_cast<double>(c.values.size());
  EXPECT_LT(bytes_per_value, 6.0);
}

TEST(SampleBlockTest, TruncatedCorruptedOrLyingBlocksAreRefused) {
  const std::vector<std::uint8_t> good = Pack(Line(100, 5));
  SampleColumns out;
  for (std::size_t cut : {0u, 3u, 19u, 20u, 40u}) {
    EXPECT_FALSE(Unpack(std::span(good).first(cut), out)) << "cut at " << cut;
  }
  EXPECT_FALSE(Unpack(std::span(good).first(good.size() - 1), out));
  std::vector<std::uint8_t> wrong_magic = good;
  wrong_magic[0] ^= 0xff;
  EXPECT_FALSE(Unpack(wrong_magic, out));
  std::vector<std::uint8_t> huge = good;  // claims 2^31 samples
  const std::uint32_t n = 1u << 31;
  std::memcpy(huge.data() + 4, &n, 4);
  EXPECT_FALSE(Unpack(huge, out));
  std::vector<std::uint8_t> other_fields = good;  // claims 6 outputs per sample, not 5
  other_fields[8] = 6;
  EXPECT_FALSE(Unpack(other_fields, out));
}

TEST(SampleBlockTest, StatusAndRoleNumbersBeyondTheEnumsAreRefused) {
  SampleColumns c = Line(3, 2);
  c.statuses[1] = static_cast<model::SampleStatus>(5);  // one past kIntegratorFailed
  SampleColumns out;
  EXPECT_FALSE(Unpack(Pack(c), out));
  c = Line(3, 2);
  c.roles[2] = static_cast<SampleRole>(3);
  EXPECT_FALSE(Unpack(Pack(c), out));
}

TEST(SampleBlockTest, RandomBytesNeverCrashTheReader) {
  // A bounded fuzz: every flipped byte of a good block, and random blocks, are read safely
  // (refused, or read as some block within the limits).
  const std::vector<std::uint8_t> good = Pack(Line(64, 6));
  std::mt19937 rng(7);
  SampleColumns out;
  for (int k = 0; k < 2000; ++k) {
    std::vector<std::uint8_t> bad = good;
    bad[rng() % bad.size()] ^= static_cast<std::uint8_t>(1 + rng() % 255);
    if (Unpack(bad, out)) {
      EXPECT_LE(out.size(), kMaxBlockSamples);
    }
  }
  for (int k = 0; k < 200; ++k) {
    std::vector<std::uint8_t> noise(20 + rng() % 200);
    for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
    EXPECT_FALSE(Unpack(noise, out) && out.size() > kMaxBlockSamples);
  }
}

// The summary a receiver checks must agree with the whole unpacking: same keys, and a row is
// finite exactly when every one of its decoded outputs is.
void ExpectSummaryAgrees(const std::vector<std::uint8_t>& packed) {
  SampleColumns whole;
  SampleSummary summary;
  const bool unpacked = Unpack(packed, whole);
  ASSERT_EQ(UnpackSummary(packed, summary), unpacked);
  if (!unpacked) return;
  EXPECT_EQ(summary.field_count, whole.field_count);
  EXPECT_EQ(summary.offsets, whole.offsets);
  EXPECT_EQ(summary.statuses, whole.statuses);
  EXPECT_EQ(summary.roles, whole.roles);
  ASSERT_EQ(summary.theta0_rad.size(), whole.theta0_rad.size());
  for (std::size_t i = 0; i < whole.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(summary.theta0_rad[i]), std::bit_cast<std::uint64_t>(whole.theta0_rad[i]));
    const auto row = whole.row_values(i);
    const bool finite = std::all_of(row.begin(), row.end(), [](double v) { return std::isfinite(v); });
    ASSERT_EQ(summary.finite[i] != 0, finite) << "row " << i;
  }
}

TEST(SampleBlockTest, TheSummaryFindsEveryNonFiniteOutput) {
  SampleColumns c = Line(300, 7);
  const double specials[] = {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                             std::bit_cast<double>(std::uint64_t{0x7ff0000000000001}),  // a signalling NaN
                             std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::denorm_min(), -0.0};
  // Each special value in a different row and output; the finite extremes next to them must stay
  // finite (their exponent bytes differ from all ones by one bit).
  for (std::size_t k = 0; k < std::size(specials); ++k) c.values[(10 + 31 * k) * 7 + k % 7] = specials[k];
  ExpectSummaryAgrees(Pack(c));
  SampleSummary summary;
  ASSERT_TRUE(UnpackSummary(Pack(c), summary));
  EXPECT_EQ(std::count(summary.finite.begin(), summary.finite.end(), 0), 5);
}

TEST(SampleBlockTest, TheSummaryAgreesWithUnpackOnRandomBitsAndDamagedBlocks) {
  std::mt19937_64 rng(11);
  SampleColumns c = Line(261, 5);  // not a multiple of 8: the summary reads 8 rows at a time
  // Random bit patterns: about one in 2048 has an all-ones exponent; force more of them.
  for (double& v : c.values) {
    std::uint64_t bits = rng();
    if (rng() % 8 == 0) bits |= std::uint64_t{0x7ff} << 52;
    v = std::bit_cast<double>(bits);
  }
  const std::vector<std::uint8_t> good = Pack(c);
  ExpectSummaryAgrees(good);
  for (int k = 0; k < 1000; ++k) {
    std::vector<std::uint8_t> bad = good;
    bad[rng() % bad.size()] ^= static_cast<std::uint8_t>(1 + rng() % 255);
    ExpectSummaryAgrees(bad);
  }
  ExpectSummaryAgrees(Pack(Line(0, 3)));
}

}  // namespace
}  // namespace hopsweep::protocol
