// Oracles shared by the wind tests (docs/realistic-world.md#wind): the 1-cosine gust written out,
// the Dryden filters' Q_d by quadrature, and the moderate-turbulence parameters of the tests.
#pragma once

#include <cmath>
#include <numbers>

#include "quadtwist/math/math.hpp"
#include "quadtwist/wind/wind.hpp"

namespace quadtwist::wind_oracles {

inline double gust_formula(double tau, double rise, double hold, double fall) {
  if (tau < 0) return 0.0;
  if (tau < rise) return (1 - quadtwist::math::cos(std::numbers::pi * tau / rise)) / 2;
  if (tau < rise + hold) return 1.0;
  if (tau < rise + hold + fall)
    return (1 + quadtwist::math::cos(std::numbers::pi * (tau - rise - hold) / fall)) / 2;
  return 0.0;
}

struct Qd {
  long double q11, q12, q22;
};

// Q_d = ∫_0^Ts e^(As) B Bᵀ e^(Aᵀs) ds with e^(As) B = e^(−βs) (s, 1 − βs): composite
// Simpson in long double, no cancellation for any βTs.
inline Qd qd_quadrature(long double beta, long double ts) {
  const int n = 20000;
  const long double h = ts / n;
  long double a = 0, b = 0, c = 0;
  for (int i = 0; i <= n; ++i) {
    const long double s = h * i;
    const long double w = (i == 0 || i == n) ? 1 : (i % 2 == 1 ? 4 : 2);
    const long double e2 = std::exp(-2 * beta * s);
    a += w * s * s * e2;
    b += w * s * (1 - beta * s) * e2;
    c += w * (1 - beta * s) * (1 - beta * s) * e2;
  }
  return {a * h / 3, b * h / 3, c * h / 3};
}

inline TurbulenceParams moderate(double airspeed, double heading = 0.0) {
  TurbulenceParams p;
  p.model = TurbulenceModel::kDryden;
  p.w20 = 15.43;
  p.altitude = 3.0;
  p.airspeed = airspeed;
  p.heading = heading;
  return p;
}

}  // namespace quadtwist::wind_oracles
