// quadtwist tests — the project's math (docs/determinism.md): every lane width of SLEEF's vector
// forms (math/vector.hpp: SSE2, AVX, AVX-512 without FMA) returns, lane by lane, the bits of the
// scalar function of math/math.hpp, whatever the other lanes hold (±0, subnormals, ±inf, NaN,
// huge values, values near kπ/2) and however many lanes are filled.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "math/lanes_isa.hpp"
#include "quadtwist/math/math.hpp"

namespace {

using quadtwist::test::lanes::Fn;
namespace qm = quadtwist::math;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDenorm = std::numeric_limits<double>::denorm_min();

double scalar(Fn f, double x, double y) {
  double s = 0.0, c = 0.0;
  switch (f) {
    case Fn::kSin:
      qm::sincos(x, s, c);
      return s;
    case Fn::kCos:
      qm::sincos(x, s, c);
      return c;
    case Fn::kSinAlone:
      return qm::sin(x);
    case Fn::kLog:
      return qm::log(x);
    case Fn::kAsin:
      return qm::asin(x);
    case Fn::kAtan:
      return qm::atan(x);
    case Fn::kPow:
      return qm::pow(x, y);
    case Fn::kCbrt:
      return qm::cbrt(x);
  }
  return kNaN;
}

/// The same bits; two NaNs count as the same whatever their payloads.
bool same(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  std::uint64_t ua = 0, ub = 0;
  std::memcpy(&ua, &a, sizeof a);
  std::memcpy(&ub, &b, sizeof b);
  return ua == ub;
}

/// Values the other lanes hold.
std::vector<double> extremes() {
  const double pi2 = std::numbers::pi / 2;
  return {0.0,       -0.0,
          kDenorm,   -kDenorm,
          2.2e-308,  kInf,
          -kInf,     kNaN,
          1e300,     -1e300,
          pi2,       -pi2,
          1e6 * pi2, std::nextafter(pi2, 0.0),
          1.0,       -1.0,
          0.5,       1e-300,
          3.0,       std::numbers::pi * 12345.0};
}

/// The arguments: the domains the simulation uses, then the edges.
struct Args {
  std::vector<double> x, y;
};
Args arguments(Fn f) {
  std::mt19937_64 rng(20261225);
  Args a;
  auto add = [&](double x, double y) {
    a.x.push_back(x);
    a.y.push_back(y);
  };
  std::uniform_real_distribution<double> angle(-40.0, 40.0), unit(-1.0, 1.0), any(-1e3, 1e3),
      pos(0.0, 50.0), expo(-2.0, 2.0);
  for (int i = 0; i < 20000; ++i) {
    switch (f) {
      case Fn::kSin:
      case Fn::kCos:
      case Fn::kSinAlone:
        add(angle(rng), 0.0);
        break;
      case Fn::kAsin:
        add(unit(rng), 0.0);
        break;
      case Fn::kAtan:
      case Fn::kCbrt:
        add(any(rng) * std::pow(10.0, expo(rng) * 3.0), 0.0);
        break;
      case Fn::kLog:  // Box–Muller's u0 in (0, 1], and wider
        add(i % 2 == 0 ? (pos(rng) + 1e-12) / 50.0 : std::pow(10.0, expo(rng) * 100.0), 0.0);
        break;
      case Fn::kPow:
        add(pos(rng), expo(rng));
        break;
    }
  }
  for (double e : extremes()) {
    add(e, 0.5);
    add(e, 2.0 / 3.0);
  }
  for (int k = -1000; k <= 1000; k += 7) {  // near kπ/2
    const double v = k * (std::numbers::pi / 2);
    add(v, 1.2);
    add(std::nextafter(v, kInf), 0.4);
    add(std::nextafter(v, -kInf), 0.4);
  }
  add(0.0, 0.0);
  add(-0.0, -1.0);
  add(kInf, -0.5);
  add(-kInf, 3.0);
  add(kNaN, 1.0);
  add(2.0, kNaN);
  add(1.0, kInf);
  return a;
}

const char* name(Fn f) {
  switch (f) {
    case Fn::kSin:
      return "sin";
    case Fn::kCos:
      return "cos";
    case Fn::kSinAlone:
      return "sin_alone";
    case Fn::kLog:
      return "log";
    case Fn::kAsin:
      return "asin";
    case Fn::kAtan:
      return "atan";
    case Fn::kPow:
      return "pow";
    case Fn::kCbrt:
      return "cbrt";
  }
  return "?";
}

class LanesEqualScalar : public ::testing::TestWithParam<Fn> {};

TEST_P(LanesEqualScalar, EveryWidthFillAndNeighbour) {
  const Fn f = GetParam();
  const Args a = arguments(f);
  const std::vector<double> fills = extremes();
  int widths_tested = 0;
  for (const int w : {2, 4, 8}) {
    if (!quadtwist::test::lanes::has_width(w)) {
      std::cout << "[ note ] no " << w << "-lane vector form on this CPU: not compared\n";
      continue;
    }
    ++widths_tested;
    int mismatches = 0;
    // Full registers over every argument, each neighbour in turn at the register's end.
    const std::size_t n = a.x.size();
    for (std::size_t i = 0; i < n; i += static_cast<std::size_t>(w)) {
      const int m = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(w), n - i));
      double out[8];
      const double fill = fills[(i / static_cast<std::size_t>(w)) % fills.size()];
      quadtwist::test::lanes::eval(w, f, &a.x[i], &a.y[i], m, fill, 0.75, out);
      for (int l = 0; l < m; ++l) {
        const double want = scalar(f, a.x[i + l], a.y[i + l]);
        if (!same(out[l], want) && ++mismatches <= 5) {
          ADD_FAILURE() << name(f) << " width " << w << " lane " << l << " x = " << a.x[i + l]
                        << " y = " << a.y[i + l] << ": " << out[l] << " vs scalar " << want;
        }
      }
    }
    // Part-filled registers: every count of lanes, every neighbour, the first 300 arguments.
    for (int filled = 1; filled < w; ++filled) {
      for (const double fill : fills) {
        for (std::size_t i = 0; i + static_cast<std::size_t>(filled) <= 300; i += 3) {
          double out[8];
          quadtwist::test::lanes::eval(w, f, &a.x[i], &a.y[i], filled, fill, fill, out);
          for (int l = 0; l < filled; ++l) {
            const double want = scalar(f, a.x[i + l], a.y[i + l]);
            if (!same(out[l], want) && ++mismatches <= 5) {
              ADD_FAILURE() << name(f) << " width " << w << " with " << filled
                            << " lanes filled, neighbour " << fill << ": x = " << a.x[i + l]
                            << " gives " << out[l] << " vs scalar " << want;
            }
          }
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << name(f) << " width " << w;
  }
  EXPECT_GE(widths_tested, 1);  // SSE2 is on every x86-64 CPU
}

INSTANTIATE_TEST_SUITE_P(Math, LanesEqualScalar,
                         ::testing::Values(Fn::kSin, Fn::kCos, Fn::kSinAlone, Fn::kLog, Fn::kAsin,
                                           Fn::kAtan, Fn::kPow, Fn::kCbrt),
                         [](const auto& info) { return std::string(name(info.param)); });

// math::sincos3, the plant's three angles in one vector call (AVX where the CPU has it, else
// SSE2): each lane the bits of math::sincos.
TEST(MathSincos3, EachAngleHasTheBitsOfSincos) {
  const Args a = arguments(Fn::kSin);
  int mismatches = 0;
  for (std::size_t i = 0; i + 3 <= a.x.size(); ++i) {
    const double x[3] = {a.x[i], a.x[i + 1], a.x[i + 2]};
    double s[3], c[3];
    qm::sincos3(x, s, c);
    for (int l = 0; l < 3; ++l) {
      double ws = 0.0, wc = 0.0;
      qm::sincos(x[l], ws, wc);
      if ((!same(s[l], ws) || !same(c[l], wc)) && ++mismatches <= 5) {
        ADD_FAILURE() << "sincos3 lane " << l << " x = " << x[l] << ": " << s[l] << ", " << c[l]
                      << " vs " << ws << ", " << wc;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

// The other batched calls: sin_n (a disturbance's sines, any count), log_n and sincos_n
// (Box–Muller), pow_two_thirds3 (three axes' |ė|^(2/3), with the scaled forms beyond 2^±500):
// each value the scalar function's bits.
TEST(MathBatched, EveryBatchedCallHasTheScalarBits) {
  const Args a = arguments(Fn::kSin);
  int mismatches = 0;
  for (int n = 1; n <= 9; ++n) {
    for (std::size_t i = 0; i + static_cast<std::size_t>(n) <= 600; i += 5) {
      double y[9];
      qm::sin_n(&a.x[i], y, n);
      for (int l = 0; l < n; ++l) {
        if (!same(y[l], qm::sin(a.x[i + l])) && ++mismatches <= 5) {
          ADD_FAILURE() << "sin_n(" << n << ") lane " << l << " x = " << a.x[i + l];
        }
      }
    }
  }
  const Args lg = arguments(Fn::kLog);
  for (int n = 1; n <= 9; ++n) {
    for (std::size_t i = 0; i + static_cast<std::size_t>(n) <= 600; i += 7) {
      double y[9], s[9], co[9];
      qm::log_n(&lg.x[i], y, n);
      qm::sincos_n(&a.x[i], s, co, n);
      for (int l = 0; l < n; ++l) {
        double ws = 0.0, wc = 0.0;
        qm::sincos(a.x[i + l], ws, wc);
        if ((!same(y[l], qm::log(lg.x[i + l])) || !same(s[l], ws) || !same(co[l], wc)) &&
            ++mismatches <= 5) {
          ADD_FAILURE() << "log_n/sincos_n(" << n << ") lane " << l;
        }
      }
    }
  }
  const Args c = arguments(Fn::kCbrt);
  std::vector<double> v = c.x;
  for (double e : {1e300, -1e300, 1e-300, -1e-160, 0x1p-501, 0x1p501, 0.0, -0.0, kInf, kNaN}) {
    v.push_back(e);
  }
  for (std::size_t i = 0; i + 3 <= v.size(); ++i) {
    const double x[3] = {v[i], v[i + 1], v[i + 2]};
    double y[3];
    qm::pow_two_thirds3(x, y);
    for (int l = 0; l < 3; ++l) {
      if (!same(y[l], qm::pow_two_thirds(x[l])) && ++mismatches <= 10) {
        ADD_FAILURE() << "pow_two_thirds3 lane " << l << " x = " << x[l] << ": " << y[l] << " vs "
                      << qm::pow_two_thirds(x[l]);
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

// |x|^(2/3) (decision 158): cbrt(x·x) inside [2^-500, 2^500]; outside, |x| scaled exactly by
// 2^∓600 and the result by 2^±400; even in x.
TEST(MathPowTwoThirds, FormsGuardsAndSymmetry) {
  EXPECT_EQ(qm::pow_two_thirds(8.0), qm::cbrt(64.0));
  EXPECT_EQ(qm::pow_two_thirds(-8.0), qm::pow_two_thirds(8.0));
  EXPECT_EQ(qm::pow_two_thirds(0.0), 0.0);
  EXPECT_EQ(qm::pow_two_thirds(-0.0), 0.0);
  EXPECT_TRUE(std::isinf(qm::pow_two_thirds(kInf)));
  EXPECT_TRUE(std::isnan(qm::pow_two_thirds(kNaN)));
  // x·x would overflow (1e300² = inf) or underflow: the guard keeps the value finite and right.
  const double big = 1e300, tiny = 1e-300;
  const double bs = big * 0x1p-600, ts = tiny * 0x1p600;
  EXPECT_EQ(qm::pow_two_thirds(big), qm::cbrt(bs * bs) * 0x1p400);
  EXPECT_EQ(qm::pow_two_thirds(tiny), qm::cbrt(ts * ts) * 0x1p-400);
  EXPECT_NEAR(qm::pow_two_thirds(big) / 1e200, 1.0, 1e-15);
  EXPECT_NEAR(qm::pow_two_thirds(tiny) / 1e-200, 1.0, 1e-15);
  EXPECT_GT(qm::pow_two_thirds(kDenorm), 0.0);
  // 2^-501 sits just inside the guarded range, 2^-499 just outside it.
  const double in = std::ldexp(1.0, -501), out = std::ldexp(1.0, -499);
  const double ins = in * 0x1p600;
  EXPECT_EQ(qm::pow_two_thirds(in), qm::cbrt(ins * ins) * 0x1p-400);
  EXPECT_EQ(qm::pow_two_thirds(out), qm::cbrt(out * out));
}

}  // namespace
