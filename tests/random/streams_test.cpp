// Counter-based random numbers (docs/realistic-world.md#random-numbers): Philox4x32-10 known
// answers, the key/counter convention, the (0, 1) uniforms, the Box–Muller normals, their
// statistics, the independence of the streams, and a golden table pinning the first numbers of
// every stream id.
#include "quadtwist/random/streams.hpp"

#include <Random123/philox.h>
#include <gtest/gtest.h>

#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <vector>

namespace quadtwist::random {
namespace {

using Block = std::array<std::uint32_t, 4>;

// An independent Philox4x32-10 written from Salmon et al. (SC11), checked below against
// Random123's published known-answer vectors (Random123 tests/kat_vectors).
Block reference_philox(Block c, std::array<std::uint32_t, 2> k) {
  constexpr std::uint64_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k[0] += 0x9E3779B9u;
      k[1] += 0xBB67AE85u;
    }
    const std::uint64_t p0 = kM0 * c[0];
    const std::uint64_t p1 = kM1 * c[2];
    c = {static_cast<std::uint32_t>(p1 >> 32) ^ c[1] ^ k[0], static_cast<std::uint32_t>(p1),
         static_cast<std::uint32_t>(p0 >> 32) ^ c[3] ^ k[1], static_cast<std::uint32_t>(p0)};
  }
  return c;
}

struct Kat {
  Block ctr;
  std::array<std::uint32_t, 2> key;
  Block expected;
};

// Random123 tests/kat_vectors, "philox4x32 10" lines: CTR (4 words), KEY (2 words), EXPECTED.
const Kat kKats[] = {
    {{0, 0, 0, 0}, {0, 0}, {0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}},
    {{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff},
     {0xffffffff, 0xffffffff},
     {0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}},
    {{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344},
     {0xa4093822, 0x299f31d0},
     {0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}},
};

TEST(Philox, Random123KnownAnswerVectors) {
  for (const Kat& kat : kKats) {
    const r123::Philox4x32::ctr_type c = {{kat.ctr[0], kat.ctr[1], kat.ctr[2], kat.ctr[3]}};
    const r123::Philox4x32::key_type k = {{kat.key[0], kat.key[1]}};
    const r123::Philox4x32::ctr_type r = r123::Philox4x32()(c, k);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(r[i], kat.expected[static_cast<std::size_t>(i)]) << i;
    EXPECT_EQ(reference_philox(kat.ctr, kat.key), kat.expected);
  }
}

TEST(Philox, ZeroSeedZeroCounterIsTheFirstKnownAnswer) {
  // key (0, 0), counter (0, 0, 0, 0): stream id 0 is not a named stream but is the KAT.
  const Words w = philox(0, 0, static_cast<Stream>(0));
  EXPECT_EQ(w, (Words{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
}

// key = (seed lo, seed hi), counter = (k lo, k hi, stream, 0): checked word for word against
// the independent implementation over seeds and counters that fill both halves.
TEST(Philox, KeyIsTheSeedAndCounterIsSampleAndStream) {
  const std::uint64_t seeds[] = {
      0, 1, 2, 0xffffffffu, 1ull << 32, (1ull << 40) + 3, ~0ull, 0x0123456789abcdefull};
  const std::uint64_t ks[] = {0, 1, 2, 999, 0xffffffffu, (1ull << 32) + 5, ~0ull};
  for (std::uint64_t seed : seeds) {
    for (std::uint64_t k : ks) {
      for (std::uint32_t s = 1; s <= 11; ++s) {
        const Block expected = reference_philox(
            {static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k >> 32), s, 0},
            {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)});
        EXPECT_EQ(philox(seed, k, static_cast<Stream>(s)), expected)
            << "seed " << seed << " k " << k << " stream " << s;
      }
    }
  }
}

TEST(Philox, StreamIdsAreFixed) {
  EXPECT_EQ(static_cast<std::uint32_t>(Stream::kTurbulenceU), 1u);
  EXPECT_EQ(static_cast<std::uint32_t>(Stream::kTurbulenceV), 2u);
  EXPECT_EQ(static_cast<std::uint32_t>(Stream::kTurbulenceW), 3u);
  EXPECT_EQ(static_cast<std::uint32_t>(Stream::kNoisePosition), 4u);
  EXPECT_EQ(static_cast<std::uint32_t>(Stream::kNoiseVelocity), 5u);
  EXPECT_EQ(static_cast<std::uint32_t>(Stream::kNoiseAttitude), 6u);
  EXPECT_EQ(static_cast<std::uint32_t>(Stream::kNoiseRates), 7u);
  EXPECT_EQ(static_cast<std::uint32_t>(Stream::kBiasPosition), 8u);
  EXPECT_EQ(static_cast<std::uint32_t>(Stream::kBiasVelocity), 9u);
  EXPECT_EQ(static_cast<std::uint32_t>(Stream::kBiasAttitude), 10u);
  EXPECT_EQ(static_cast<std::uint32_t>(Stream::kBiasRates), 11u);
}

// The four-lane Philox (SSE2 where available) and the blocks drawn ahead give the words of
// philox() exactly: counters above 2^32, every stream id, seeds with both key words set.
TEST(Philox, FourLanesAreFourScalarBlocks) {
  const std::uint64_t seeds[] = {0, 1, 0xFFFFFFFFu, 0x123456789ABCDEF0ull, ~0ull};
  const std::uint64_t bases[] = {0, 7, 0xFFFFFFFEull, 0x1'0000'0003ull, ~0ull - 5};
  for (const std::uint64_t seed : seeds) {
    for (const std::uint64_t base : bases) {
      for (std::uint32_t id = 1; id <= 11; ++id) {
        const auto stream = static_cast<Stream>(id);
        const std::array<std::uint64_t, 4> k = {base, base + 1, base + 3 * id, base ^ 0x5555};
        std::array<Words, 4> out{};
        philox_x4(seed, k, stream, out);
        for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(out[i], philox(seed, k[i], stream));
      }
    }
  }
}

TEST(Philox, BlocksDrawnAheadMatchOneAtATime) {
  for (const std::uint64_t step : {1u, 5u}) {
    PhiloxBlocks blocks(42, Stream::kNoiseRates, step);
    // Forward by step (the usual walk), a repeat, a jump back, off-stride and far ahead.
    std::vector<std::uint64_t> ks;
    for (std::uint64_t j = 0; j < 40; ++j) ks.push_back(j * step);
    for (const std::uint64_t k : {3u, 3u, 0u, 2u, 1000u, 1001u, 17u}) ks.push_back(k);
    for (const std::uint64_t k : ks) {
      EXPECT_EQ(blocks.at(k), philox(42, k, Stream::kNoiseRates)) << "step " << step << " k " << k;
    }
  }
  const Words r = philox(9, 4, Stream::kTurbulenceV);
  EXPECT_EQ(normals2_of(r), normals2(9, 4, Stream::kTurbulenceV));
  EXPECT_EQ(normals4_of(r), normals4(9, 4, Stream::kTurbulenceV));
}

// The cosine-only normals (docs/performance.md#per-sample-cost-second-pass-2026-12-21) are the
// bits of the pair they come from, and the round keys are Random123's.
TEST(Normals, CosineOnlyDrawsAreTheBitsOfTheFullPairs) {
  for (std::uint64_t k = 0; k < 20000; ++k) {
    const Words r = philox(0x5EED, k, Stream::kNoiseAttitude);
    const auto n4 = normals4_of(r);
    const auto n3 = normals3_of(r);
    EXPECT_EQ(normal0_of(r), normals2_of(r)[0]) << k;
    EXPECT_EQ(n3[0], n4[0]) << k;
    EXPECT_EQ(n3[1], n4[1]) << k;
    EXPECT_EQ(n3[2], n4[2]) << k;
  }
  const KeySchedule ks = key_schedule(0x123456789ABCDEF0ull);
  r123::Philox4x32::key_type key = {{0x9ABCDEF0u, 0x12345678u}};
  for (const auto& round : ks.w) {
    for (std::size_t lane = 0; lane < 4; ++lane) {
      EXPECT_EQ(round[0][lane], key[0]);
      EXPECT_EQ(round[1][lane], key[1]);
    }
    key = _philox4x32bumpkey(key);  // Random123's key schedule
  }
}

TEST(Uniform, IsROffsetByAHalfTimesTwoToTheMinus32) {
  EXPECT_EQ(uniform(0), 0x1p-33);
  EXPECT_EQ(uniform(1), 1.5 * 0x1p-32);
  EXPECT_EQ(uniform(0x80000000u), 0.5 + 0x1p-33);
  EXPECT_EQ(uniform(0xffffffffu), 1.0 - 0x1p-33);
  // Never 0 or 1, at both ends of the range and everywhere in between.
  EXPECT_GT(uniform(0), 0.0);
  EXPECT_LT(uniform(0xffffffffu), 1.0);
  for (std::uint64_t r = 0; r <= 0xffffffffull; r += 0x10001ull) {
    const double u = uniform(static_cast<std::uint32_t>(r));
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  // The extreme uniforms give finite normals.
  for (std::uint32_t a : {0u, 1u, 0xfffffffeu, 0xffffffffu}) {
    for (std::uint32_t b : {0u, 0x40000000u, 0xffffffffu}) {
      const auto n = box_muller(uniform(a), uniform(b));
      EXPECT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1])) << a << " " << b;
    }
  }
}

TEST(BoxMuller, MatchesTheFormula) {
  const double u0 = 0.3, u1 = 0.8;
  const auto n = box_muller(u0, u1);
  const double r = std::sqrt(-2.0 * std::log(u0));
  EXPECT_EQ(n[0], r * std::cos(2.0 * std::numbers::pi * u1));
  EXPECT_EQ(n[1], r * std::sin(2.0 * std::numbers::pi * u1));
  // u0 = e^(-1/2): radius 1; u1 = 1/4: angle π/2.
  const auto m = box_muller(std::exp(-0.5), 0.25);
  EXPECT_NEAR(m[0], 0.0, 1e-15);
  EXPECT_NEAR(m[1], 1.0, 1e-15);
}

TEST(Normals, PairsAreBoxMullerOfTheWordPairs) {
  for (std::uint64_t seed : {1ull, 77ull, (1ull << 40) + 3}) {
    for (std::uint64_t k : {0ull, 5ull, (1ull << 32) + 5}) {
      for (std::uint32_t s = 1; s <= 11; ++s) {
        const auto st = static_cast<Stream>(s);
        const Words w = philox(seed, k, st);
        const auto a = box_muller(uniform(w[0]), uniform(w[1]));
        const auto b = box_muller(uniform(w[2]), uniform(w[3]));
        const auto n4 = normals4(seed, k, st);
        const auto n2 = normals2(seed, k, st);
        EXPECT_EQ(n4[0], a[0]);
        EXPECT_EQ(n4[1], a[1]);
        EXPECT_EQ(n4[2], b[0]);
        EXPECT_EQ(n4[3], b[1]);
        EXPECT_EQ(n2[0], n4[0]);
        EXPECT_EQ(n2[1], n4[1]);
      }
    }
  }
}

TEST(Normals, DependOnlyOnSeedCounterAndStream) {
  // No hidden state: the same call in any order gives the same numbers.
  const auto a = normals4(9, 12345, Stream::kNoiseRates);
  for (int i = 0; i < 100; ++i)
    (void)normals4(9, static_cast<std::uint64_t>(i), Stream::kBiasRates);
  EXPECT_EQ(normals4(9, 12345, Stream::kNoiseRates), a);
  // Each of seed, counter (both halves) and stream changes the numbers.
  EXPECT_NE(normals4(10, 12345, Stream::kNoiseRates), a);
  EXPECT_NE(normals4(9, 12346, Stream::kNoiseRates), a);
  EXPECT_NE(normals4(9, 12345 + (1ull << 32), Stream::kNoiseRates), a);
  EXPECT_NE(normals4(9 + (1ull << 32), 12345, Stream::kNoiseRates), a);
  EXPECT_NE(normals4(9, 12345, Stream::kNoiseAttitude), a);
}

// Moments of 10^6 normals (250 000 blocks of stream 4, seed 1). Standard errors for N draws:
// mean 1/√N, E[n²] √(2/N), E[n⁴] √(96/N) (E n⁸ = 105); bounds are 5 standard errors.
TEST(Normals, MeanVarianceAndKurtosisOfAMillionDraws) {
  constexpr std::uint64_t kBlocks = 250000;
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  std::array<double, 4> slot_s2{};
  for (std::uint64_t k = 0; k < kBlocks; ++k) {
    const auto n = normals4(1, k, Stream::kNoisePosition);
    for (std::size_t i = 0; i < 4; ++i) {
      const double x = n[i], x2 = x * x;
      s1 += x;
      s2 += x2;
      s3 += x2 * x;
      s4 += x2 * x2;
      slot_s2[i] += x2;
    }
  }
  const double nn = 4.0 * kBlocks;
  EXPECT_NEAR(s1 / nn, 0.0, 5.0 / std::sqrt(nn));
  EXPECT_NEAR(s2 / nn, 1.0, 5.0 * std::sqrt(2.0 / nn));
  EXPECT_NEAR(s3 / nn, 0.0, 5.0 * std::sqrt(15.0 / nn));  // E n⁶ = 15
  EXPECT_NEAR(s4 / nn, 3.0, 5.0 * std::sqrt(96.0 / nn));
  // Each of the four outputs of a block (cos and sin of both pairs) is unit-variance.
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(slot_s2[i] / kBlocks, 1.0, 5.0 * std::sqrt(2.0 / kBlocks)) << "slot " << i;
  }
}

TEST(Normals, TailFrequenciesMatchTheGaussian) {
  // P(|n| > 2) = 0.0455003, P(|n| > 3) = 0.0026998 over 4·10^5 draws (binomial 5 sigma).
  constexpr std::uint64_t kBlocks = 100000;
  double over2 = 0, over3 = 0;
  for (std::uint64_t k = 0; k < kBlocks; ++k) {
    for (double x : normals4((1ull << 40) + 3, k, Stream::kTurbulenceW)) {
      over2 += std::abs(x) > 2.0;
      over3 += std::abs(x) > 3.0;
    }
  }
  const double nn = 4.0 * kBlocks;
  const double p2 = 0.0455002638963584, p3 = 0.0026997960632601866;
  EXPECT_NEAR(over2 / nn, p2, 5.0 * std::sqrt(p2 * (1 - p2) / nn));
  EXPECT_NEAR(over3 / nn, p3, 5.0 * std::sqrt(p3 * (1 - p3) / nn));
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  const double n = static_cast<double>(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    sa += a[i];
    sb += b[i];
    saa += a[i] * a[i];
    sbb += b[i] * b[i];
    sab += a[i] * b[i];
  }
  const double ca = saa / n - (sa / n) * (sa / n), cb = sbb / n - (sb / n) * (sb / n);
  return (sab / n - (sa / n) * (sb / n)) / std::sqrt(ca * cb);
}

// Different streams (and the four outputs of one block, and successive counters, and two
// seeds) are uncorrelated: |ρ| < 5/√N for N = 10^5 pairs.
TEST(Normals, StreamsOutputsCountersAndSeedsAreUncorrelated) {
  constexpr std::size_t kN = 100000;
  const double bound = 5.0 / std::sqrt(static_cast<double>(kN));
  std::vector<std::vector<double>> by_stream(12, std::vector<double>(kN));
  std::vector<std::vector<double>> slot(4, std::vector<double>(kN));
  for (std::size_t k = 0; k < kN; ++k) {
    for (std::uint32_t s = 1; s <= 11; ++s) {
      const auto n = normals4(1, k, static_cast<Stream>(s));
      by_stream[s][k] = n[0];
      if (s == 2) {
        for (std::size_t i = 0; i < 4; ++i) slot[i][k] = n[i];
      }
    }
  }
  for (std::uint32_t a = 1; a <= 11; ++a) {
    for (std::uint32_t b = a + 1; b <= 11; ++b) {
      EXPECT_LT(std::abs(correlation(by_stream[a], by_stream[b])), bound)
          << "streams " << a << " and " << b;
    }
  }
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = i + 1; j < 4; ++j) {
      EXPECT_LT(std::abs(correlation(slot[i], slot[j])), bound) << "outputs " << i << ", " << j;
    }
  }
  // Lag 1 in the counter.
  std::vector<double> head(by_stream[1].begin(), by_stream[1].end() - 1);
  std::vector<double> tail(by_stream[1].begin() + 1, by_stream[1].end());
  EXPECT_LT(std::abs(correlation(head, tail)), bound);
  // Squares too (Box–Muller's cos/sin pair shares the radius: n0² and n1² are correlated
  // only through it, which for true Box–Muller gives ρ = 0 exactly for independent pairs
  // across blocks; across streams every moment is independent).
  std::vector<double> sq_a(kN), sq_b(kN), seed2(kN);
  for (std::size_t k = 0; k < kN; ++k) {
    sq_a[k] = by_stream[4][k] * by_stream[4][k];
    sq_b[k] = by_stream[5][k] * by_stream[5][k];
    seed2[k] = normals4(2, k, Stream::kTurbulenceU)[0];
  }
  EXPECT_LT(std::abs(correlation(sq_a, sq_b)), bound);
  EXPECT_LT(std::abs(correlation(by_stream[1], seed2)), bound) << "seed 1 vs seed 2";
}

// Golden table (docs/realistic-world.md#random-numbers: "a golden test pins the first numbers of
// each stream"). Printed once by DISABLED_PrintGoldenTable (--gtest_also_run_disabled_tests) and
// pasted here; the 88 rows were cross-checked against an independent Python Philox + Box–Muller.
// The words are exact on every platform, and so are the normals: their log, sin and cos are the
// project's math (math/math.hpp, docs/determinism.md), compared bit for bit.
struct Golden {
  std::uint64_t seed;
  std::uint64_t k;
  std::uint32_t stream;
  Words words;
  std::array<double, 4> normals;
};

constexpr std::uint64_t kGoldenSeeds[] = {1, (1ull << 40) + 3};
constexpr std::uint64_t kGoldenCounters[] = {0, 1, 2, (1ull << 32) + 5};

TEST(Golden, DISABLED_PrintGoldenTable) {
  for (std::uint64_t seed : kGoldenSeeds) {
    for (std::uint32_t s = 1; s <= 11; ++s) {
      for (std::uint64_t k : kGoldenCounters) {
        const Words w = philox(seed, k, static_cast<Stream>(s));
        const auto n = normals4(seed, k, static_cast<Stream>(s));
        std::printf("    {%" PRIu64 "ull, %" PRIu64
                    "ull, %u, {0x%08x, 0x%08x, 0x%08x, 0x%08x}, {%.17g, %.17g, %.17g, %.17g}},\n",
                    seed, k, s, w[0], w[1], w[2], w[3], n[0], n[1], n[2], n[3]);
      }
    }
  }
}

// clang-format off
const Golden kGolden[] = {
    {1ull, 0ull, 1, {0x07071c12, 0x428264b6, 0x3909104b, 0x6da2bda2}, {-0.16504769051095722, 2.6764481434228307, -1.5598536268430374, 0.75489543971240947}},
    {1ull, 1ull, 1, {0x3b539b4f, 0xf04a5080, 0xd17763c2, 0x5a36f3a3}, {1.5844941140158377, -0.64313150429420229, -0.38000662371886379, 0.50677755534196223}},
    {1ull, 2ull, 1, {0x7d34a749, 0xa9b8bbe8, 0x7ba423d7, 0x2fb324d9}, {-0.62186665204430414, -1.0216267147513538, 0.46989950457249657, 1.1112075204192082}},
    {1ull, 4294967301ull, 1, {0xe5f25256, 0x29ed660e, 0x898c797a, 0xf0cff9ac}, {0.23889993274143503, 0.39697325563567371, 1.0380830443451265, -0.40593348407882685}},
    {1ull, 0ull, 2, {0xe73404cf, 0x8cedc5d3, 0x3f071736, 0x0a0afddd}, {-0.42886274184391632, -0.14084635730154696, 1.6236722342626888, 0.4085276062604169}},
    {1ull, 1ull, 2, {0xb7b4c173, 0xdb04b052, 0x44541f91, 0x0e0b3cf3}, {0.50149693375085491, -0.64201368417873417, 1.5297290389706255, 0.54920571807773966}},
    {1ull, 2ull, 2, {0x93ef3e55, 0x5a8567b3, 0xa12d4446, 0x7e9e77d3}, {-0.63457711358874935, 0.8331428163850505, -0.96139905219537347, 0.032598575727940123}},
    {1ull, 4294967301ull, 2, {0x2594fc40, 0x56af6367, 0xd1c2600e, 0xc885a265}, {-1.035187285776944, 1.6630373201087449, 0.13106559236849713, -0.61745893913026151}},
    {1ull, 0ull, 3, {0x89e3af3f, 0xdce68da6, 0xecdcb84f, 0x021d8df2}, {0.72453742486245953, -0.84409518653505966, 0.39367420387635071, 0.020458300304346859}},
    {1ull, 1ull, 3, {0x57dd12f7, 0xba17170b, 0x77c0b89e, 0x91f23e31}, {-0.21138423588159774, -1.447100907903238, -1.1150219923052369, -0.52556762125514367}},
    {1ull, 2ull, 3, {0xf045e74a, 0x517630e6, 0x1d8af405, 0xb5e59a96}, {-0.14798347926020336, 0.32388844023242142, -0.51004732636206185, -2.0145787263834833}},
    {1ull, 4294967301ull, 3, {0x93f97f6c, 0x857f1b4b, 0x4e83c1f2, 0xbf3d9a18}, {-1.0375176965752406, -0.14082128937312541, -0.028653032789212881, -1.5371931278915192}},
    {1ull, 0ull, 4, {0xbb315460, 0x70ae55c5, 0x5fb941cd, 0xae0508c1}, {-0.73597909596792033, 0.29053845016735702, -0.59909761576213139, -1.2682688718862796}},
    {1ull, 1ull, 4, {0xe7d94e07, 0x41eefac7, 0x1e131774, 0x866c39b5}, {-0.021118258253479242, 0.44467699915328857, -2.0438790863430802, -0.32488890263622539}},
    {1ull, 2ull, 4, {0xb75c0ed3, 0x1961e3d9, 0x1fb0edc2, 0x62ebd171}, {0.66350614518146678, 0.47667176002913769, -1.5452125758136468, 1.3381328235198136}},
    {1ull, 4294967301ull, 4, {0x1a034e4d, 0x7def7a0b, 0x6a7a6efc, 0x1b2a5ed0}, {-2.1357520146035069, 0.1083145477780563, 1.0408973828934207, 0.81914952014017461}},
    {1ull, 0ull, 5, {0xe799099e, 0xe403d27b, 0x7faeb60e, 0x7aa0c986}, {0.34610749213458081, -0.28383088922382099, -1.1692804110473443, 0.15506554371720821}},
    {1ull, 1ull, 5, {0xa564ffbd, 0x9ccff584, 0x5e8713c2, 0x8450a6ca}, {-0.71057708925423102, -0.6072624643430915, -1.4036752991771824, -0.14921754298412632}},
    {1ull, 2ull, 5, {0xc1d9ce46, 0x3edf83fc, 0xd06bc038, 0x2f56a5ce}, {0.020624031308937994, 0.74548770442579915, 0.25499264881044709, 0.58839989392615299}},
    {1ull, 4294967301ull, 5, {0x249589fe, 0xd4730f0f, 0x920dbbbf, 0x61f4c01f}, {0.9490077576306758, -1.7293090266120599, -0.78422328254908591, 0.71232067646801323}},
    {1ull, 0ull, 6, {0x5642b3eb, 0xc6f8b326, 0x66ac855d, 0x7a25e9fe}, {0.25115070690942887, -1.4534556390178808, -1.3378354126757375, 0.1934818083862262}},
    {1ull, 1ull, 6, {0x15256169, 0x90a43e2e, 0xe78a29b7, 0x5ff4868d}, {-2.0495507356527263, -0.88701379800173463, -0.31655195977472927, 0.31724920132008377}},
    {1ull, 2ull, 6, {0x51a64d16, 0xefe1453a, 0x72e1df13, 0x7aeb0c3e}, {1.3949926813819282, -0.58264580125183318, -1.2560800024977072, 0.15748488207841435}},
    {1ull, 4294967301ull, 6, {0x689dbe75, 0xdab841b1, 0xc078621f, 0xaddd5403}, {0.81579447170617392, -1.0603007491334471, -0.32519841203702377, -0.68170207407587369}},
    {1ull, 0ull, 7, {0x08e4d831, 0x50d9a6a3, 0xe1f3bcba, 0x16d75aa2}, {-1.0417555253918607, 2.3736814559517869, 0.4232193213404899, 0.26569578149496681}},
    {1ull, 1ull, 7, {0x81cca714, 0xa6b896f1, 0xe7f05f29, 0x04b62f34}, {-0.6776085378951151, -0.94827254427643359, 0.44133697957287432, 0.051265589813051855}},
    {1ull, 2ull, 7, {0x2d14dcc4, 0x3b185c0a, 0x2ac5df78, 0xdf6630e4}, {0.22381740978890527, 1.8502208009677301, 1.3177667830278581, -1.3572156136000895}},
    {1ull, 4294967301ull, 7, {0xbb4d25c8, 0xf93d0eb1, 0x4d0bfcc0, 0xc9a6c387}, {0.77965653593390016, -0.13058659073180337, 0.36366859612564406, -1.5064107414463535}},
    {1ull, 0ull, 8, {0xa226a945, 0x80c1a618, 0x3d059fdd, 0x417bdf60}, {-0.95550189352167991, -0.017741740731496394, -0.061662747150225114, 1.6923606732558589}},
    {1ull, 1ull, 8, {0x91ad4871, 0xffdc3740, 0xc2b79377, 0x46632155}, {1.0618660411154759, -0.0036430266403111788, -0.11549644704978879, 0.73069833056111777}},
    {1ull, 2ull, 8, {0xa5ab0f08, 0x770537b4, 0x4a1af5ba, 0x01c6274c}, {-0.91037571285622176, 0.20395339427380207, 1.5731124810066064, 0.068538873986021806}},
    {1ull, 4294967301ull, 8, {0xe2941eb4, 0x617362b5, 0xbd26a540, 0xf6505a47}, {-0.3616244122258212, 0.33674756336670952, 0.75610574250351448, -0.18321613577119511}},
    {1ull, 0ull, 9, {0x05279f01, 0xbd44aa27, 0x861800b5, 0xde6a637b}, {-0.18724044504783136, -2.7884495531744973, 0.77226716687951469, -0.83479325954513828}},
    {1ull, 1ull, 9, {0xe64d5964, 0xc180fed7, 0x2a78e85a, 0x0c345bf4}, {0.016974017638640707, -0.45965479207195975, 1.8110275690477755, 0.55931212277713005}},
    {1ull, 2ull, 9, {0xf84657e9, 0x48c86319, 0x9222cb9b, 0x96000a8b}, {-0.052950643750178918, 0.24182409626952289, -0.9082512896916678, -0.54438974843190868}},
    {1ull, 4294967301ull, 9, {0xa77c7267, 0x62b4be8f, 0xc94f66ad, 0x33186260}, {-0.69315868250282264, 0.60670005562650786, 0.21593514485593565, 0.65881202988332088}},
    {1ull, 0ull, 10, {0xee458670, 0xbf777aaf, 0x90740b36, 0x2c1d9fbc}, {-0.0049586283994502729, -0.37882456064238096, 0.50161206812674086, 0.94489561978022907}},
    {1ull, 1ull, 10, {0xd0819a5a, 0x65bb1536, 0x2fa90be8, 0xc694efd5}, {-0.51203231801673454, 0.38501902597309712, 0.29491847120034204, -1.8097455233014395}},
    {1ull, 2ull, 10, {0xe31e265e, 0x3e9b1cee, 0x11dd15aa, 0x2f714e09}, {0.016738781040263061, 0.48901665514324177, 0.91214663758992309, 2.1196253981115367}},
    {1ull, 4294967301ull, 10, {0x6631cce7, 0x17cb312f, 0x50fc1121, 0x81380024}, {1.1306147471653716, 0.74720065523131829, -1.5165015555834531, -0.045376158395805694}},
    {1ull, 0ull, 11, {0x8f8b093a, 0x62e6c43d, 0x6c594c95, 0x24a5162e}, {-0.81281108183834549, 0.70457236948657642, 0.81576500609673808, 1.0267280945167065}},
    {1ull, 1ull, 11, {0x2709ef1b, 0x1ba81d7b, 0xc4b9a77f, 0xc8c643da}, {1.5094838456580888, 1.2176621531034875, 0.15509453162245657, -0.70900267305646369}},
    {1ull, 2ull, 11, {0x7b4cb596, 0xa132b680, 0xb82f7895, 0x61e01411}, {-0.82922818007114463, -0.87948873736714073, -0.59958228853109208, 0.54678138603894855}},
    {1ull, 4294967301ull, 11, {0x8b4e68df, 0x96b05f4c, 0xcc01a96a, 0x12f93a22}, {-0.93650357111480265, -0.58306596070908367, 0.60208084300216391, 0.30257217362305727}},
    {1099511627779ull, 0ull, 1, {0x719d02f6, 0x110ed742, 0x08f22f99, 0x8981689b}, {1.1645687254292831, 0.51820165295073517, -2.5198023055875809, -0.5987733650325241}},
    {1099511627779ull, 1ull, 1, {0x345c1bfd, 0xc3e6ef7b, 0x6b4638a1, 0x6a4c930b}, {0.17036562230202507, -1.7734294801160295, -1.1362315665584464, 0.66974209573661658}},
    {1099511627779ull, 2ull, 1, {0x653868ed, 0xffe6f577, 0xae4e39dc, 0xac57cc8f}, {1.3622571432953641, -0.0032704992559124246, -0.40678558155250316, -0.77669849894074894}},
    {1099511627779ull, 4294967301ull, 1, {0x23260ab9, 0xe2cda15c, 0xbe10f892, 0x27cb2af4}, {1.502649813840522, -1.3089036574464661, 0.43201008357455489, 0.63951257525877248}},
    {1099511627779ull, 0ull, 2, {0x660cb5e1, 0x2a5f0496, 0x06e89e6c, 0xaab381ba}, {0.68662985278109834, 1.1696048091519775, -1.3419761714639005, -2.3289270749646023}},
    {1099511627779ull, 1ull, 2, {0x139142cc, 0x27edb7e5, 0x2ca206b6, 0x3b0ea524}, {1.2631890447866938, 1.8833416804745391, 0.22618895323039606, 1.8553302312171895}},
    {1099511627779ull, 2ull, 2, {0xf3a5cd32, 0x1c12f998, 0x1e373f09, 0xd25043ca}, {0.24274632484953737, 0.19995689822561646, 0.89822842197203889, -1.8619372401281509}},
    {1099511627779ull, 4294967301ull, 2, {0x2fcc7f5a, 0xff74d896, 0xec3e2950, 0x284003f6}, {1.8318721844805523, -0.024440856617748016, 0.2206188823477061, 0.33460703319216045}},
    {1099511627779ull, 0ull, 3, {0x621968e7, 0x67258788, 0xa585bc73, 0x3f8dfe31}, {-1.1352674780381931, 0.793450097835255, 0.010207433561247705, 0.93382950749858329}},
    {1099511627779ull, 1ull, 3, {0xc7628ff4, 0x51e44138, 0xe8a217ab, 0x763b6354}, {-0.30058947952270387, 0.63994179784991168, -0.42501252184623312, 0.10389197826104407}},
    {1099511627779ull, 2ull, 3, {0x6692d79e, 0xb53f9f21, 0x2eab58ea, 0x91e4ebdc}, {-0.35276537715090345, -1.3056608471692199, -1.6699407394475452, -0.7845244425924579}},
    {1099511627779ull, 4294967301ull, 3, {0x29a036e8, 0xa9d8c372, 0x2e4fbd6d, 0x1c24ab7f}, {-0.98603313038339269, -1.6311503310008126, 1.4253249360816342, 1.1781442091879273}},
    {1099511627779ull, 0ull, 4, {0xd9c39956, 0xdaabf939, 0x7be84d8f, 0x38fd51bb}, {0.34631848433708212, -0.4512139668939199, 0.20626165316646322, 1.1869041469785144}},
    {1099511627779ull, 1ull, 4, {0x88f992dc, 0xe0b427a9, 0x2ab63a90, 0x26c95cd6}, {0.80434990037497611, -0.77703331539346432, 1.0977836217074526, 1.5415168160660133}},
    {1099511627779ull, 2ull, 4, {0xf0f15a65, 0x49376b35, 0x8b10aa85, 0xdf4aa1f7}, {-0.078092705281091065, 0.33931904765831616, 0.76747478230881527, -0.79464015867887461}},
    {1099511627779ull, 4294967301ull, 4, {0xd93dc529, 0x60996a67, 0x6d26be17, 0xc877572b}, {-0.41109298726424459, 0.39917427889694912, 0.26936722438065369, -1.2776249463487523}},
    {1099511627779ull, 0ull, 5, {0x02db55b3, 0xad2939da, 0x497bb9b7, 0x8547af48}, {-1.3375603667724556, -2.6836354837004901, -1.5667007169792597, -0.20417478681392787}},
    {1099511627779ull, 1ull, 5, {0x3fc74743, 0x46771464, 0x2997f1d5, 0xfe7ed1d7}, {-0.26343899870332022, 1.6462456244797405, 1.905127627963042, -0.070385883925369652}},
    {1099511627779ull, 2ull, 5, {0x562e9e77, 0xfec7a310, 0x945c0eb7, 0x8f04d3de}, {1.4749500062688776, -0.044184172252913316, -0.97437999162886479, -0.37637801988264202}},
    {1099511627779ull, 4294967301ull, 5, {0xbe35a322, 0xcd62aa1e, 0xbd5093ab, 0xef6fe298}, {0.24869191115576103, -0.72955795813182978, 0.71356172728459033, -0.30718490876775301}},
    {1099511627779ull, 0ull, 6, {0xf14903b0, 0xb4d8d725, 0xc97a7368, 0xd670c1e2}, {-0.093016642338352357, -0.33127543915336688, 0.36220285491981191, -0.58974603103086465}},
    {1099511627779ull, 1ull, 6, {0xc694417f, 0xd54a73dd, 0x59bd9910, 0x1359bdb2}, {0.3557193623895587, -0.61761100977126071, 1.2876793759501795, 0.66211008575332198}},
    {1099511627779ull, 2ull, 6, {0xdd738344, 0x008a16b5, 0x8f02b223, 0x7c3049f0}, {0.53842304620999992, 0.0071286471046016235, -1.0744103959422722, 0.10080006304373196}},
    {1099511627779ull, 4294967301ull, 6, {0x6df4fc45, 0x3482f7d2, 0x43e19d8a, 0xa7a1526c}, {0.36173919123167347, 1.2487278936361579, -0.91748718526769657, -1.3464957006848479}},
    {1099511627779ull, 0ull, 7, {0x439928db, 0x7a2a178e, 0xe08a5bdb, 0x7edc4932}, {-1.6152182661636194, 0.23293727280161516, -0.51189642829892679, 0.014320318367835868}},
    {1099511627779ull, 1ull, 7, {0xbc5a98c3, 0xa679af30, 0xce3f93e6, 0xebd78530}, {-0.45929620006350891, -0.63463113585307218, 0.57858008337504085, -0.31215047744232843}},
    {1099511627779ull, 2ull, 7, {0x4bb6172a, 0x7ed4f01b, 0x8f6a042e, 0x00e58a4a}, {-1.5602877276653282, 0.044749173024035291, 1.076253159335562, 0.023688810261340325}},
    {1099511627779ull, 4294967301ull, 7, {0x8f5aaad4, 0x107a5e0f, 0x74fefed2, 0xa69b3d82}, {0.99002470406783871, 0.42375632492968573, -0.73043303616846, -1.0161405812483628}},
    {1099511627779ull, 0ull, 8, {0x8589ea4e, 0xafa0eaa7, 0x2457225a, 0x7754d283}, {-0.44618012683747649, -1.0499976499372807, -1.931424762808579, 0.41724680790298235}},
    {1099511627779ull, 1ull, 8, {0x5d7995e2, 0x3553f50c, 0x9cd633cd, 0x65690214}, {0.36757341703577123, 1.3710790798732013, -0.78649273531453556, 0.60114344092690963}},
    {1099511627779ull, 2ull, 8, {0x3befe7fd, 0x03671b1d, 0x6781e0c2, 0xfb50b628}, {1.6981035962399802, 0.14214986766936644, 1.336873977109571, -0.15439521715539517}},
    {1099511627779ull, 4294967301ull, 8, {0x6177b2f3, 0x661ce8f9, 0x60522a0d, 0x3cd100a4}, {-1.1185220382232146, 0.82475683420900991, 0.10914044050024083, 1.3939409878487243}},
    {1099511627779ull, 0ull, 9, {0xdb4ead59, 0x92a71e75, 0x46d51475, 0x6179b940}, {-0.49896318214005708, -0.24585046120423087, -1.1738142238201736, 1.0917342203805454}},
    {1099511627779ull, 1ull, 9, {0xef046b04, 0x04483c62, 0x68ee67cc, 0xcc7f448a}, {0.3684732086453319, 0.038869869521121266, 0.40326030507413951, -1.2732340165416245}},
    {1099511627779ull, 2ull, 9, {0xe646edeb, 0xbd46ce63, 0x8a85ec29, 0xc7828617}, {-0.030738390478320846, -0.45917707547141345, 0.20312271525795758, -1.0895050948235858}},
    {1099511627779ull, 4294967301ull, 9, {0x28405e5d, 0x920d3030, 0xe07ad2ca, 0x33f20a19}, {-1.7378317362317302, -0.824623666449666, 0.14946341085089473, 0.49035121577823326}},
    {1099511627779ull, 0ull, 10, {0x6496a909, 0x8bba9f63, 0x97a48842, 0xe8388a9c}, {-1.3106040021558141, -0.38806678599750316, 0.85397648768453527, -0.56393687674432458}},
    {1099511627779ull, 1ull, 10, {0x3d64aa3e, 0x7aba46af, 0x610aa2fa, 0xcde1ff51}, {-1.675769128904635, 0.21806837407637378, 0.46546824407298748, -1.312789298177889}},
    {1099511627779ull, 2ull, 10, {0x019a6b23, 0x20e4edd9, 0x63f7adc1, 0xf0ba53c2}, {2.2023972701519812, 2.3012607957070914, 1.2761560739072408, -0.50208604502865872}},
    {1099511627779ull, 4294967301ull, 10, {0x93ec372c, 0xa8031a74, 0x5b657d5d, 0x44d9cc4f}, {-0.58162609513831909, -0.8710258699162412, -0.17047156093580734, 1.4250898878752838}},
    {1099511627779ull, 0ull, 11, {0x29194fe1, 0x587e5a87, 0x9aae817b, 0x7574f489}, {-1.0818221451963668, 1.5773567227529213, -0.97038050135885368, 0.25686208859047593}},
    {1099511627779ull, 1ull, 11, {0xd2152ddb, 0x876ed166, 0xd1426639, 0xb124973d}, {-0.61833626518612284, -0.11407160802823561, -0.22644820683956171, -0.5932344407482284}},
    {1099511627779ull, 2ull, 11, {0x8a751776, 0x4252ee75, 0xa11fa9f8, 0xfbc5bc64}, {-0.063204483806554079, 1.1069032672609698, 0.95711874207378256, -0.099669324746177415}},
    {1099511627779ull, 4294967301ull, 11, {0x02fac7dc, 0x85f0b89d, 0xb2e63e15, 0xaa350d92}, {-2.9527574281320583, -0.43358065335268747, -0.43153311098711866, -0.72834535719893534}},
};
// clang-format on

TEST(Golden, FirstNumbersOfEveryStreamForTwoSeeds) {
  std::size_t i = 0;
  for (std::uint64_t seed : kGoldenSeeds) {
    for (std::uint32_t s = 1; s <= 11; ++s) {
      for (std::uint64_t k : kGoldenCounters) {
        ASSERT_LT(i, std::size(kGolden));
        const Golden& g = kGolden[i++];
        ASSERT_EQ(g.seed, seed);
        ASSERT_EQ(g.k, k);
        ASSERT_EQ(g.stream, s);
        const auto st = static_cast<Stream>(s);
        EXPECT_EQ(philox(seed, k, st), g.words) << "seed " << seed << " stream " << s << " k " << k;
        const auto n = normals4(seed, k, st);
        for (std::size_t j = 0; j < 4; ++j) {
          EXPECT_EQ(n[j], g.normals[j])
              << "seed " << seed << " stream " << s << " k " << k << " normal " << j;
        }
      }
    }
  }
  EXPECT_EQ(i, std::size(kGolden));
}

}  // namespace
}  // namespace quadtwist::random

namespace {

// box_muller_n (the sensors' and the turbulence's batched normals) gives, pair by pair, the bits
// of box_muller, and its cosine half those of box_muller_cos: for every count of pairs, over
// uniforms from Philox blocks and the edges of (0, 1].
TEST(BoxMullerN, EachPairHasTheBitsOfBoxMuller) {
  std::vector<double> u0, u1;
  for (std::uint64_t k = 0; k < 400; ++k) {
    const quadtwist::random::Words w =
        quadtwist::random::philox(7, k, quadtwist::random::Stream::kNoisePosition);
    u0.push_back(quadtwist::random::uniform(w[0]));
    u1.push_back(quadtwist::random::uniform(w[1]));
  }
  for (double e : {0x1p-53, 0.5, 1.0, std::nextafter(1.0, 0.0)}) {
    u0.push_back(e);
    u1.push_back(1.0 - e);
  }
  int mismatches = 0;
  for (int n = 1; n <= 20; ++n) {
    for (std::size_t i = 0; i + static_cast<std::size_t>(n) <= u0.size(); i += 13) {
      double n0[20], n1[20];
      quadtwist::random::box_muller_n(&u0[i], &u1[i], n0, n1, n);
      for (int l = 0; l < n; ++l) {
        const auto want = quadtwist::random::box_muller(u0[i + l], u1[i + l]);
        const bool ok = std::memcmp(&n0[l], &want[0], sizeof(double)) == 0 &&
                        std::memcmp(&n1[l], &want[1], sizeof(double)) == 0 &&
                        n0[l] == quadtwist::random::box_muller_cos(u0[i + l], u1[i + l]);
        if (!ok && ++mismatches <= 5) ADD_FAILURE() << "n = " << n << " pair " << l;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
