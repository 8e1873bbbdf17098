// quadtwist tests — SLEEF's vector forms (math/vector.hpp) at one register width, compiled in a
// file of their own for the instruction set (lanes_isa_*.cpp): each evaluates f on n ≤ 8 values
// packed into one register whose other lanes hold `fill`, and writes the first n lanes.
#pragma once

namespace quadtwist::test::lanes {

enum class Fn { kSin, kCos, kSinAlone, kLog, kAsin, kAtan, kPow, kCbrt };

/// Lane widths with a vector form in this build and on this CPU: 2 (SSE2), 4 (AVX), 8 (AVX-512).
bool has_width(int width) noexcept;

/// out[i] = f(x[i], y[i]) for i < n (y is pow's exponent; kSin and kCos both use sincos, kSinAlone
/// sin), the register's lanes n … width−1 holding fill_x and fill_y.
void eval(int width, Fn f, const double* x, const double* y, int n, double fill_x, double fill_y,
          double* out) noexcept;

}  // namespace quadtwist::test::lanes
