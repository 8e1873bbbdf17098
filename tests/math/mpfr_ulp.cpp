// quadtwist tests — the accuracy of the project's math (math/math.hpp, docs/determinism.md):
// every function against MPFR's correctly rounded value at 160 bits, on 10^6 arguments each
// over the domains the simulation uses plus the edge values. Prints the largest error in ulps
// per function and exits 1 if one exceeds 1 ulp.
//   quadtwist_math_ulp [ARGUMENTS_PER_FUNCTION]
#include <mpfr.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "quadtwist/math/math.hpp"

namespace {

namespace qm = quadtwist::math;
constexpr mpfr_prec_t kPrec = 160;

/// |y − exact| in units of the last place of the exact value, in double (53 bits) or float (24).
double ulps(double y, const mpfr_t exact, int mant_bits, int min_exp) {
  if (mpfr_nan_p(exact)) return std::isnan(y) ? 0.0 : INFINITY;
  // Beyond the format's range the right answer is the infinity the exact value rounds to.
  const double rounded = mant_bits == 24 ? static_cast<double>(mpfr_get_flt(exact, MPFR_RNDN))
                                         : mpfr_get_d(exact, MPFR_RNDN);
  if (std::isinf(rounded)) return (std::isinf(y) && (y > 0) == (rounded > 0)) ? 0.0 : INFINITY;
  if (!std::isfinite(y)) return INFINITY;
  mpfr_t d;
  mpfr_init2(d, kPrec);
  mpfr_set_d(d, y, MPFR_RNDN);
  mpfr_sub(d, d, exact, MPFR_RNDN);
  mpfr_abs(d, d, MPFR_RNDN);
  // MPFR's exponent: exact = m·2^e with ½ ≤ |m| < 1, so an ulp is 2^(e − bits); below the
  // normal range the ulp is the smallest subnormal (e = −1021 in double, −125 in float).
  long e = mpfr_zero_p(exact) ? min_exp : mpfr_get_exp(exact);
  if (e < min_exp) e = min_exp;
  mpfr_mul_2si(d, d, -(e - mant_bits), MPFR_RNDN);
  const double r = mpfr_get_d(d, MPFR_RNDN);
  mpfr_clear(d);
  return r;
}

struct Case {
  std::string name;
  double bound;
  bool is_float;
  std::function<void(std::mt19937_64&, double&, double&)> draw;  // the arguments
  std::function<double(double, double)> ours;
  std::function<void(mpfr_t, const mpfr_t, const mpfr_t)> exact;
  std::vector<std::pair<double, double>> edges;
};

double uniform(std::mt19937_64& g, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(g);
}
/// Spread over many magnitudes: ±10^[lo, hi].
double log_uniform(std::mt19937_64& g, double lo, double hi, bool sign) {
  const double v = std::pow(10.0, uniform(g, lo, hi));
  return sign && (g() & 1u) ? -v : v;
}

std::vector<Case> cases() {
  const double inf = INFINITY, nan = NAN, den = std::numeric_limits<double>::denorm_min();
  const double pi2 = M_PI / 2;
  const std::vector<std::pair<double, double>> common = {
      {0.0, 1.0}, {-0.0, 1.0}, {den, 1.0}, {-den, 1.0}, {inf, 1.0},  {-inf, 1.0},     {nan, 1.0},
      {1.0, 1.0}, {-1.0, 1.0}, {0.5, 1.0}, {pi2, 1.0},  {-pi2, 1.0}, {1e6 * pi2, 1.0}};
  auto angle = [](std::mt19937_64& g, double& x, double&) {
    // The plant's angles, ω t of references and disturbances (t ≤ a few hundred s), near kπ/2.
    const unsigned r = g() % 4u;
    if (r == 0) x = uniform(g, -4.0, 4.0);
    if (r == 1) x = uniform(g, -2000.0, 2000.0);
    if (r == 2)
      x = static_cast<double>(static_cast<int>(g() % 2001u) - 1000) * M_PI / 2 +
          uniform(g, -1e-9, 1e-9);
    if (r == 3) x = log_uniform(g, -12.0, 0.0, true);
  };
  std::vector<Case> c;
  auto unary = [&](std::string n, double bound, auto draw, auto ours, auto ex) {
    c.push_back({n, bound, false, draw, [ours](double x, double) { return ours(x); },
                 [ex](mpfr_t r, const mpfr_t x, const mpfr_t) { ex(r, x, MPFR_RNDN); }, common});
  };
  unary(
      "sin", 1.0, angle, [](double x) { return qm::sin(x); }, mpfr_sin);
  unary(
      "cos", 1.0, angle, [](double x) { return qm::cos(x); }, mpfr_cos);
  unary(
      "sincos.sin", 1.0, angle,
      [](double x) {
        double s, co;
        qm::sincos(x, s, co);
        return s;
      },
      mpfr_sin);
  unary(
      "sincos.cos", 1.0, angle,
      [](double x) {
        double s, co;
        qm::sincos(x, s, co);
        return co;
      },
      mpfr_cos);
  unary(
      "tan", 1.0, angle, [](double x) { return qm::tan(x); }, mpfr_tan);
  auto unit = [](std::mt19937_64& g, double& x, double&) {
    x = (g() & 1u) ? uniform(g, -1.0, 1.0) : log_uniform(g, -12.0, 0.0, true);
  };
  unary(
      "asin", 1.0, unit, [](double x) { return qm::asin(x); }, mpfr_asin);
  unary(
      "acos", 1.0, unit, [](double x) { return qm::acos(x); }, mpfr_acos);
  auto wide = [](std::mt19937_64& g, double& x, double&) { x = log_uniform(g, -10.0, 10.0, true); };
  unary(
      "atan", 1.0, wide, [](double x) { return qm::atan(x); }, mpfr_atan);
  unary(
      "cbrt", 1.0, wide, [](double x) { return qm::cbrt(x); }, mpfr_cbrt);
  auto expo = [](std::mt19937_64& g, double& x, double&) {
    // exp(−Ts/τ), exp(−2βTs) (≤ 0), lognormal draws exp(μ + σ n), the tuner's log scale.
    x = (g() % 3u == 0) ? uniform(g, -700.0, 700.0) : uniform(g, -30.0, 30.0);
  };
  unary(
      "exp", 1.0, expo, [](double x) { return qm::exp(x); }, mpfr_exp);
  unary(
      "expm1", 1.0,
      [](std::mt19937_64& g, double& x, double&) {
        x = (g() & 1u) ? uniform(g, -30.0, 5.0) : log_uniform(g, -15.0, 0.0, true);
      },
      [](double x) { return qm::expm1(x); }, mpfr_expm1);
  unary(
      "log", 1.0,
      [](std::mt19937_64& g, double& x, double&) {
        // Box–Muller's u0 in (0, 1] (to 2^-53), the tuner's bounds.
        x = (g() & 1u) ? uniform(g, 0x1p-53, 1.0) : log_uniform(g, -300.0, 300.0, false);
      },
      [](double x) { return qm::log(x); }, mpfr_log);
  unary(
      "pow_two_thirds", 1.0,
      [](std::mt19937_64& g, double& x, double&) {
        // |ė| of every axis: from 1e-12 to 1e6, and the guarded ranges beyond 2^±500.
        x = (g() % 8u == 0) ? log_uniform(g, -307.0, 307.0, true)
                            : log_uniform(g, -12.0, 6.0, true);
      },
      [](double x) { return qm::pow_two_thirds(x); },
      [](mpfr_t r, const mpfr_t x, mpfr_rnd_t) {
        mpfr_t a;
        mpfr_init2(a, kPrec);
        mpfr_abs(a, x, MPFR_RNDN);
        mpfr_sqr(a, a, MPFR_RNDN);
        mpfr_cbrt(r, a, MPFR_RNDN);
        mpfr_clear(a);
      });
  // Binary functions.
  c.push_back({"pow",
               1.0,
               false,
               [](std::mt19937_64& g, double& x, double& y) {
                 // sig(e)^α of every exponent the scenarios allow, Dryden's q^1.2 and q^0.4.
                 x = (g() & 1u) ? uniform(g, 0.0, 50.0) : log_uniform(g, -12.0, 6.0, false);
                 y = (g() % 4u == 0) ? uniform(g, -3.0, 3.0) : uniform(g, 0.01, 1.5);
               },
               [](double x, double y) { return qm::pow(x, y); },
               [](mpfr_t r, const mpfr_t x, const mpfr_t y) { mpfr_pow(r, x, y, MPFR_RNDN); },
               {{0.0, 0.5}, {-0.0, 0.5}, {2.0, 0.5}, {0.177, 1.2}, {0.3, 0.4}, {1.0, inf}}});
  c.push_back({"atan2",
               1.0,
               false,
               [](std::mt19937_64& g, double& x, double& y) {
                 x = log_uniform(g, -8.0, 4.0, true);
                 y = log_uniform(g, -8.0, 4.0, true);
               },
               [](double x, double y) { return qm::atan2(x, y); },
               [](mpfr_t r, const mpfr_t x, const mpfr_t y) { mpfr_atan2(r, x, y, MPFR_RNDN); },
               {{0.0, 1.0}, {1.0, 0.0}, {-1.0, -0.0}, {0.0, -1.0}, {3.0, 4.0}}});
  // The float functions of the law on the host (math::LawMath).
  auto unary_f = [&](std::string n, auto draw, auto ours, auto ex) {
    c.push_back(
        {n,
         1.0,
         true,
         draw,
         [ours](double x, double) { return static_cast<double>(ours(static_cast<float>(x))); },
         [ex](mpfr_t r, const mpfr_t x, const mpfr_t) { ex(r, x, MPFR_RNDN); },
         {{0.0, 1.0}, {1.0, 1.0}, {-0.5, 1.0}}});
  };
  auto angle_f = [](std::mt19937_64& g, double& x, double&) { x = uniform(g, -40.0, 40.0); };
  unary_f(
      "sinf", angle_f, [](float x) { return qm::sin(x); }, mpfr_sin);
  unary_f(
      "cosf", angle_f, [](float x) { return qm::cos(x); }, mpfr_cos);
  unary_f(
      "asinf", unit, [](float x) { return qm::asin(x); }, mpfr_asin);
  unary_f(
      "atanf", wide, [](float x) { return qm::atan(x); }, mpfr_atan);
  unary_f(
      "cbrtf", wide, [](float x) { return qm::cbrt(x); }, mpfr_cbrt);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 1000000;
  std::mt19937_64 g(0x5EEF2026);
  mpfr_t x, y, r;
  mpfr_inits2(kPrec, x, y, r, static_cast<mpfr_ptr>(nullptr));
  int failed = 0;
  for (const Case& c : cases()) {
    double worst = 0.0, wx = 0.0, wy = 0.0;
    auto one = [&](double a, double b) {
      if (c.is_float) a = static_cast<double>(static_cast<float>(a));
      mpfr_set_d(x, a, MPFR_RNDN);
      mpfr_set_d(y, b, MPFR_RNDN);
      c.exact(r, x, y);
      const double e =
          c.is_float ? ulps(c.ours(a, b), r, 24, -125) : ulps(c.ours(a, b), r, 53, -1021);
      if (!(e <= worst)) {
        worst = e;
        wx = a;
        wy = b;
      }
    };
    for (long i = 0; i < n; ++i) {
      double a = 0.0, b = 0.0;
      c.draw(g, a, b);
      one(a, b);
    }
    for (const auto& [a, b] : c.edges) one(a, b);
    const bool ok = worst <= c.bound;
    std::printf("%-15s %8ld arguments  max %.3f ulp (bound %.1f) at x = %.17g, y = %.17g  %s\n",
                c.name.c_str(), n + static_cast<long>(c.edges.size()), worst, c.bound, wx, wy,
                ok ? "ok" : "FAILED");
    failed += ok ? 0 : 1;
  }
  mpfr_clears(x, y, r, static_cast<mpfr_ptr>(nullptr));
  mpfr_free_cache();
  std::printf("%d of %zu functions within their bound\n", static_cast<int>(cases().size()) - failed,
              cases().size());
  return failed == 0 ? 0 : 1;
}
