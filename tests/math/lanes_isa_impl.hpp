// quadtwist tests — the body of lanes_isa.hpp's eval at one register width, included by each
// lanes_isa_*.cpp (built for its instruction set) with its register type's load and store.
#pragma once

#include "math/lanes_isa.hpp"
#include "quadtwist/math/vector.hpp"

namespace quadtwist::test::lanes {

template <int kW, class Load, class Store>
inline void eval_width(Fn f, const double* x, const double* y, int n, double fill_x, double fill_y,
                       double* out, Load load, Store store) noexcept {
  double a[kW], b[kW], r[kW] = {};
  for (int i = 0; i < kW; ++i) {
    a[i] = i < n ? x[i] : fill_x;
    b[i] = i < n ? y[i] : fill_y;
  }
  const auto va = load(a), vb = load(b);
  decltype(load(a)) s, c;
  switch (f) {
    case Fn::kSin:
    case Fn::kCos:
      math::vec::sincos(va, s, c);
      store(r, f == Fn::kSin ? s : c);
      break;
    case Fn::kSinAlone:
      store(r, math::vec::sin(va));
      break;
    case Fn::kLog:
      store(r, math::vec::log(va));
      break;
    case Fn::kAsin:
      store(r, math::vec::asin(va));
      break;
    case Fn::kAtan:
      store(r, math::vec::atan(va));
      break;
    case Fn::kPow:
      store(r, math::vec::pow(va, vb));
      break;
    case Fn::kCbrt:
      store(r, math::vec::cbrt(va));
      break;
  }
  for (int i = 0; i < n; ++i) out[i] = r[i];
}

}  // namespace quadtwist::test::lanes
