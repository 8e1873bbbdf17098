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

/// n0, n1 of (seed, k, stream): one Philox block, one Box–Muller pair.
[[nodiscard]] std::array<double, 2> normals2(std::uint64_t seed, std::uint64_t k,
                                             Stream stream) noexcept;

/// n0 … n3 of (seed, k, stream).
[[nodiscard]] std::array<double, 4> normals4(std::uint64_t seed, std::uint64_t k,
                                             Stream stream) noexcept;

}  // namespace quadtwist::random
