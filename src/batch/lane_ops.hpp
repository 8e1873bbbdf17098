// quadtwist — the simulator's lane type (docs/embedded.md#lanes): one double of each of
// Lane::size flights in an xsimd batch of the build's default instruction set (two with SSE2 or
// NEON), and the LaneOps that let embedded::Cascade run on it. Private to src/batch/.
//
// Every operation is the IEEE operation of the scalar law, lane by lane: +, −, ×, ÷, sqrt, abs
// and copysign are exact in SIMD; pow, asin, atan and sincos call glibc's scalar functions on
// each lane's own argument, so each lane gets the bits of the scalar law.
#pragma once

#include <cmath>
#include <cstddef>
#include <xsimd/xsimd.hpp>

#include "quadtwist/embedded/scalar.hpp"

namespace quadtwist::batch {

using Lane = xsimd::batch<double>;
using LaneMask = Lane::batch_bool_type;
inline constexpr int kWidth = static_cast<int>(Lane::size);

/// f(v) of glibc on each lane.
template <class F>
[[gnu::always_inline]] inline Lane per_lane(const Lane& v, F f) noexcept {
  alignas(Lane::arch_type::alignment()) double a[Lane::size];
  v.store_aligned(a);
  for (std::size_t l = 0; l < Lane::size; ++l) a[l] = f(a[l]);
  return Lane::load_aligned(a);
}

/// sin v and cos v of glibc on each lane (sincos, what the scalar plant calls).
[[gnu::always_inline]] inline void sincos_lanes(const Lane& v, Lane& s, Lane& c) noexcept {
  alignas(Lane::arch_type::alignment()) double a[Lane::size], sa[Lane::size], ca[Lane::size];
  v.store_aligned(a);
  for (std::size_t l = 0; l < Lane::size; ++l) ::sincos(a[l], &sa[l], &ca[l]);
  s = Lane::load_aligned(sa);
  c = Lane::load_aligned(ca);
}

/// Lane l of v.
[[nodiscard]] inline double lane(const Lane& v, int l) noexcept {
  return v.get(static_cast<std::size_t>(l));
}

}  // namespace quadtwist::batch

namespace quadtwist::embedded {

template <>
struct LaneOps<batch::Lane> {
  using L = batch::Lane;
  using Mk = batch::LaneMask;
  [[gnu::always_inline]] static L select(const Mk& m, const L& a, const L& b) noexcept {
    return xsimd::select(m, a, b);
  }
  [[gnu::always_inline]] static L sqrt(const L& v) noexcept { return xsimd::sqrt(v); }
  [[gnu::always_inline]] static L abs(const L& v) noexcept { return xsimd::abs(v); }
  [[gnu::always_inline]] static L copysign(const L& m, const L& s) noexcept {
    return xsimd::copysign(m, s);
  }
  [[gnu::always_inline]] static L pow(const L& b, double e) noexcept {
    return batch::per_lane(b, [e](double v) { return std::pow(v, e); });
  }
  [[gnu::always_inline]] static L asin(const L& v) noexcept {
    return batch::per_lane(v, [](double a) { return std::asin(a); });
  }
  [[gnu::always_inline]] static L atan(const L& v) noexcept {
    return batch::per_lane(v, [](double a) { return std::atan(a); });
  }
};

}  // namespace quadtwist::embedded
