// quadtwist — counter-based random numbers (docs/realistic-world.md#random-numbers).
//
// Generator: Philox4x32-10 (Random123), a stateless function of (key, counter):
//   key     = (seed mod 2³², ⌊seed / 2³²⌋)            — the scenario's 64-bit `seed`
//   counter = (k mod 2³², ⌊k / 2³²⌋, stream id, 0)     — k the sample index
// giving four 32-bit words r0..r3. Uniforms on (0, 1): u_i = (r_i + 0.5)·2⁻³².
// Normals by the project's own Box–Muller (never std::normal_distribution, which differs
// between standard libraries):
//   n0 = √(−2 ln u0) cos(2π u1),  n1 = √(−2 ln u0) sin(2π u1),
//   n2 = √(−2 ln u2) cos(2π u3),  n3 = √(−2 ln u2) sin(2π u3).
// Every noise source has its own fixed stream id (`Stream`), so turning one source on or
// off never changes another's numbers, and a draw depends only on (seed, k, stream):
// never on threads, processes or the order of evaluation. docs/realistic-world.md lists them.
#pragma once

#include <array>
#include <cstdint>

namespace quadtwist::random {

/// Fixed stream ids (docs/realistic-world.md#random-numbers). Never renumber: golden tests pin
/// them.
enum class Stream : std::uint32_t {
  kTurbulenceU = 1,    ///< Dryden longitudinal (docs/realistic-world.md#wind): n0 at counter k
  kTurbulenceV = 2,    ///< Dryden lateral: (n0, n1) at counter k
  kTurbulenceW = 3,    ///< Dryden vertical: (n0, n1) at counter k
  kNoisePosition = 4,  ///< sensor white noise (docs/realistic-world.md#sensors): (n0, n1, n2) at
                       ///< the measurement's sample
  kNoiseVelocity = 5,
  kNoiseAttitude = 6,
  kNoiseRates = 7,
  kBiasPosition =
      8,  ///< sensor turn-on bias (docs/realistic-world.md#sensors): (n0, n1, n2) at counter 0
  kBiasVelocity = 9,
  kBiasAttitude = 10,
  kBiasRates = 11,
};

using Words = std::array<std::uint32_t, 4>;

/// Philox4x32-10 of a whole 4-word counter under the 64-bit key `seed`.
[[nodiscard]] Words philox_counter(std::uint64_t seed, const Words& counter) noexcept;

/// Philox4x32-10 of counter (k, stream) under key `seed`.
[[nodiscard]] Words philox(std::uint64_t seed, std::uint64_t k, Stream stream) noexcept;

/// (r + 0.5)·2⁻³² ∈ (0, 1): never 0, so ln u is finite.
[[nodiscard]] inline double uniform(std::uint32_t r) noexcept {
  return (static_cast<double>(r) + 0.5) * 0x1p-32;
}

/// Box–Muller on two uniforms: (√(−2 ln u0) cos 2πu1, √(−2 ln u0) sin 2πu1).
[[nodiscard]] std::array<double, 2> box_muller(double u0, double u1) noexcept;

/// The cosine half of box_muller alone, √(−2 ln u0) cos 2πu1: the same bits as
/// box_muller(u0, u1)[0] (the cosine of the same sincos, math/math.hpp).
[[nodiscard]] double box_muller_cos(double u0, double u1) noexcept;

/// box_muller of n pairs at once (n0[i], n1[i] = box_muller(u0[i], u1[i])), the logarithms and
/// the sines and cosines in vector calls: the same bits, pair by pair.
void box_muller_n(const double* u0, const double* u1, double* n0, double* n1, int n) noexcept;

/// n0, n1 of (seed, k, stream): one Philox block, one Box–Muller pair.
[[nodiscard]] std::array<double, 2> normals2(std::uint64_t seed, std::uint64_t k,
                                             Stream stream) noexcept;

/// n0 … n3 of (seed, k, stream).
[[nodiscard]] std::array<double, 4> normals4(std::uint64_t seed, std::uint64_t k,
                                             Stream stream) noexcept;

/// Philox4x32-10 of four counters (k_i, stream) at once, `out[i] = philox(seed, k[i], stream)`
/// word for word; with SSE2 the four blocks run in the four 32-bit lanes.
void philox_x4(std::uint64_t seed, const std::array<std::uint64_t, 4>& k, Stream stream,
               std::array<Words, 4>& out) noexcept;

/// The round keys of Philox4x32-10 under `seed`, each word in four lanes: round r uses
/// (k0 + r·0x9E3779B9, k1 + r·0xBB67AE85) mod 2³² (Random123's philox4x32bumpkey).
struct KeySchedule {
  alignas(16) std::uint32_t w[10][2][4];
  std::uint64_t seed = 0;
};
[[nodiscard]] KeySchedule key_schedule(std::uint64_t seed) noexcept;

/// philox_x4 with the round keys of `seed` computed beforehand.
void philox_x4(const KeySchedule& keys, const std::array<std::uint64_t, 4>& k, Stream stream,
               std::array<Words, 4>& out) noexcept;

/// The Philox blocks of one stream drawn four counters ahead: counters c, c + step,
/// c + 2 step, c + 3 step come from one philox_x4. `at(k)` is philox(seed, k, stream) for any
/// k; it is cheapest when k walks forward by `step` (a sample's stream: step 1; a sensor
/// sampled every n_s samples: step n_s). The values, and hence every normal made of them, are
/// the same as drawing one counter at a time.
class PhiloxBlocks {
 public:
  PhiloxBlocks(std::uint64_t seed, Stream stream, std::uint64_t step = 1) noexcept
      : keys_(key_schedule(seed)), stream_(stream), step_(step == 0 ? 1 : step) {}
  [[nodiscard]] const Words& at(std::uint64_t k) noexcept {
    for (std::size_t i = 0; i < 4; ++i) {
      if (valid_ && k == counters_[i]) return words_[i];
    }
    fill(k);
    return words_[0];
  }

 private:
  void fill(std::uint64_t k) noexcept {
    valid_ = true;
    counters_ = {k, k + step_, k + 2 * step_, k + 3 * step_};
    philox_x4(keys_, counters_, stream_, words_);
  }
  KeySchedule keys_;
  Stream stream_;
  std::uint64_t step_;
  bool valid_ = false;
  std::array<std::uint64_t, 4> counters_{};
  std::array<Words, 4> words_{};
};

/// n0, n1 of a block's words (as normals2).
[[nodiscard]] inline std::array<double, 2> normals2_of(const Words& r) noexcept {
  return box_muller(uniform(r[0]), uniform(r[1]));
}

/// n0 of a block's words (as normals2_of(r)[0]).
[[nodiscard]] inline double normal0_of(const Words& r) noexcept {
  return box_muller_cos(uniform(r[0]), uniform(r[1]));
}

/// n0, n1, n2 of a block's words (as normals4_of, without n3).
[[nodiscard]] inline std::array<double, 3> normals3_of(const Words& r) noexcept {
  const auto a = box_muller(uniform(r[0]), uniform(r[1]));
  return {a[0], a[1], box_muller_cos(uniform(r[2]), uniform(r[3]))};
}

/// n0 … n3 of a block's words (as normals4).
[[nodiscard]] inline std::array<double, 4> normals4_of(const Words& r) noexcept {
  const auto a = box_muller(uniform(r[0]), uniform(r[1]));
  const auto b = box_muller(uniform(r[2]), uniform(r[3]));
  return {a[0], a[1], b[0], b[1]};
}

}  // namespace quadtwist::random
