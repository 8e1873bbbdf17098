#include "quadtwist/random/streams.hpp"

#include <Random123/philox.h>

#include <cmath>
#include <numbers>

#include "quadtwist/math/math.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace quadtwist::random {

Words philox(std::uint64_t seed, std::uint64_t k, Stream stream) noexcept {
  // docs/realistic-world.md#random-numbers: key = the 64-bit seed, counter = (sample index k,
  // stream id).
  const r123::Philox4x32::ctr_type ctr = {{static_cast<std::uint32_t>(k & 0xffffffffu),
                                           static_cast<std::uint32_t>(k >> 32),
                                           static_cast<std::uint32_t>(stream), 0u}};
  const r123::Philox4x32::key_type key = {
      {static_cast<std::uint32_t>(seed & 0xffffffffu), static_cast<std::uint32_t>(seed >> 32)}};
  const r123::Philox4x32 gen;
  const r123::Philox4x32::ctr_type r = gen(ctr, key);
  return {r[0], r[1], r[2], r[3]};
}

Words philox_counter(std::uint64_t seed, const Words& c) noexcept {
  const r123::Philox4x32::ctr_type ctr = {{c[0], c[1], c[2], c[3]}};
  const r123::Philox4x32::key_type key = {
      {static_cast<std::uint32_t>(seed & 0xffffffffu), static_cast<std::uint32_t>(seed >> 32)}};
  const r123::Philox4x32 gen;
  const r123::Philox4x32::ctr_type r = gen(ctr, key);
  return {r[0], r[1], r[2], r[3]};
}

std::array<double, 2> box_muller(double u0, double u1) noexcept {
  const double radius = std::sqrt(-2.0 * math::log(u0));
  const double angle = 2.0 * std::numbers::pi * u1;
  double s, c;  // math/math.hpp: the same bits on every machine
  math::sincos(angle, s, c);
  return {radius * c, radius * s};
}

double box_muller_cos(double u0, double u1) noexcept {
  const double radius = std::sqrt(-2.0 * math::log(u0));
  const double angle = 2.0 * std::numbers::pi * u1;
  double s, c;  // the n0 of box_muller, bit for bit
  math::sincos(angle, s, c);
  return radius * c;
}

void box_muller_n(const double* u0, const double* u1, double* n0, double* n1, int n) noexcept {
  constexpr int kMax = 16;
  double lg[kMax], angle[kMax], s[kMax], c[kMax];
  for (int i = 0; i < n; i += kMax) {
    const int m = n - i < kMax ? n - i : kMax;
    for (int l = 0; l < m; ++l) angle[l] = 2.0 * std::numbers::pi * u1[i + l];
    math::log_n(u0 + i, lg, m);
    math::sincos_n(angle, s, c, m);
    for (int l = 0; l < m; ++l) {
      const double radius = std::sqrt(-2.0 * lg[l]);
      n0[i + l] = radius * c[l];
      n1[i + l] = radius * s[l];
    }
  }
}

std::array<double, 2> normals2(std::uint64_t seed, std::uint64_t k, Stream stream) noexcept {
  const Words r = philox(seed, k, stream);
  return box_muller(uniform(r[0]), uniform(r[1]));
}

std::array<double, 4> normals4(std::uint64_t seed, std::uint64_t k, Stream stream) noexcept {
  const Words r = philox(seed, k, stream);
  const auto a = box_muller(uniform(r[0]), uniform(r[1]));
  const auto b = box_muller(uniform(r[2]), uniform(r[3]));
  return {a[0], a[1], b[0], b[1]};
}

KeySchedule key_schedule(std::uint64_t seed) noexcept {
  KeySchedule ks{};
  ks.seed = seed;
  auto key0 = static_cast<std::uint32_t>(seed & 0xffffffffu);
  auto key1 = static_cast<std::uint32_t>(seed >> 32);
  for (auto& keys : ks.w) {
#if defined(__SSE2__)
    // Stored as vectors: g++ 12 -O2 miscompiled the plain loop over the lanes (every lane of
    // the second word got key0).
    _mm_store_si128(reinterpret_cast<__m128i*>(keys[0]), _mm_set1_epi32(static_cast<int>(key0)));
    _mm_store_si128(reinterpret_cast<__m128i*>(keys[1]), _mm_set1_epi32(static_cast<int>(key1)));
#else
    for (std::size_t lane = 0; lane < 4; ++lane) {
      keys[0][lane] = key0;
      keys[1][lane] = key1;
    }
#endif
    key0 += 0x9E3779B9u;
    key1 += 0xBB67AE85u;
  }
  return ks;
}

void philox_x4(std::uint64_t seed, const std::array<std::uint64_t, 4>& k, Stream stream,
               std::array<Words, 4>& out) noexcept {
  philox_x4(key_schedule(seed), k, stream, out);
}

void philox_x4(const KeySchedule& keys, const std::array<std::uint64_t, 4>& k, Stream stream,
               std::array<Words, 4>& out) noexcept {
#if defined(__SSE2__)
  // Philox4x32-10 (Salmon et al., SC11; Random123's philox4x32round) on four counters in the
  // 32-bit lanes: word j of the four blocks lives in x[j]. Integer arithmetic only, so each
  // lane is bit for bit philox(seed, k[i], stream).
  auto lanes = [](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    return _mm_set_epi32(static_cast<int>(d), static_cast<int>(c), static_cast<int>(b),
                         static_cast<int>(a));
  };
  __m128i x0 = lanes(static_cast<std::uint32_t>(k[0]), static_cast<std::uint32_t>(k[1]),
                     static_cast<std::uint32_t>(k[2]), static_cast<std::uint32_t>(k[3]));
  __m128i x1 =
      lanes(static_cast<std::uint32_t>(k[0] >> 32), static_cast<std::uint32_t>(k[1] >> 32),
            static_cast<std::uint32_t>(k[2] >> 32), static_cast<std::uint32_t>(k[3] >> 32));
  __m128i x2 = _mm_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(stream)));
  __m128i x3 = _mm_setzero_si128();
  const __m128i m0 = _mm_set1_epi32(static_cast<int>(0xD2511F53u));
  const __m128i m1 = _mm_set1_epi32(static_cast<int>(0xCD9E8D57u));
  // hi and lo 32-bit halves of the lane-wise 32 × 32 → 64 product a·m (m is the same in every
  // lane). The halves come out in the lane order (0, 2, 1, 3): the round below puts x1 and x3
  // in that order too, so after an even number of rounds (10) the lanes are back in place.
  auto mulhilo = [](__m128i a, __m128i m, __m128i& hi, __m128i& lo) {
    const __m128 p02 = _mm_castsi128_ps(_mm_mul_epu32(a, m));                      // lanes 0, 2
    const __m128 p13 = _mm_castsi128_ps(_mm_mul_epu32(_mm_srli_epi64(a, 32), m));  // 1, 3
    lo = _mm_castps_si128(_mm_shuffle_ps(p02, p13, _MM_SHUFFLE(2, 0, 2, 0)));
    hi = _mm_castps_si128(_mm_shuffle_ps(p02, p13, _MM_SHUFFLE(3, 1, 3, 1)));
  };
  constexpr int kSwap12 = _MM_SHUFFLE(3, 1, 2, 0);  // lanes (0, 2, 1, 3)
  for (const auto& key : keys.w) {
    __m128i hi0, lo0, hi1, lo1;
    mulhilo(x0, m0, hi0, lo0);
    mulhilo(x2, m1, hi1, lo1);
    const __m128i k0 = _mm_load_si128(reinterpret_cast<const __m128i*>(key[0]));
    const __m128i k1 = _mm_load_si128(reinterpret_cast<const __m128i*>(key[1]));
    const __m128i y0 = _mm_xor_si128(_mm_xor_si128(hi1, _mm_shuffle_epi32(x1, kSwap12)), k0);
    const __m128i y2 = _mm_xor_si128(_mm_xor_si128(hi0, _mm_shuffle_epi32(x3, kSwap12)), k1);
    x0 = y0;
    x1 = lo1;
    x2 = y2;
    x3 = lo0;
  }
  alignas(16) std::uint32_t w[4][4];
  _mm_store_si128(reinterpret_cast<__m128i*>(w[0]), x0);
  _mm_store_si128(reinterpret_cast<__m128i*>(w[1]), x1);
  _mm_store_si128(reinterpret_cast<__m128i*>(w[2]), x2);
  _mm_store_si128(reinterpret_cast<__m128i*>(w[3]), x3);
  for (std::size_t i = 0; i < 4; ++i) out[i] = {w[0][i], w[1][i], w[2][i], w[3][i]};
#else
  for (std::size_t i = 0; i < 4; ++i) out[i] = philox(keys.seed, k[i], stream);
#endif
}

}  // namespace quadtwist::random
