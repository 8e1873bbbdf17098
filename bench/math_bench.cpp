// quadtwist — the cost of the project's math (docs/determinism.md, docs/performance.md#math):
// one call of each function the sample loop makes, SLEEF's deterministic scalar form and its
// batched form against the C library's, on arguments that change every call (a dependency
// through the argument, as in the loop).
//   BM_Sincos/{glibc,sleef}       one sincos                 BM_Sincos3/sleef   three angles
//   BM_TwoThirds/{glibc_pow,sleef_cbrt}  one |x|^(2/3)       BM_TwoThirds3/sleef three axes
//   BM_Sin/{glibc,sleef}, BM_Log/{glibc,sleef}, BM_SinN/sleef4, BM_LogN/sleef4
#include <benchmark/benchmark.h>

#include <cmath>

#include "quadtwist/math/math.hpp"

namespace {

namespace qm = quadtwist::math;

// glibc through a volatile function pointer: the compiler cannot fold or vectorize the call.
double (*volatile glibc_sin)(double) = &::sin;
double (*volatile glibc_log)(double) = &::log;
double (*volatile glibc_pow)(double, double) = &::pow;

void BM_Sincos_glibc(benchmark::State& st) {
  double x = 0.1, acc = 0.0;
  for (auto _ : st) {
    double s, c;
    ::sincos(x, &s, &c);
    acc += s + c;
    x += 1e-7 + 1e-18 * acc;
  }
  benchmark::DoNotOptimize(acc);
}
void BM_Sincos_sleef(benchmark::State& st) {
  double x = 0.1, acc = 0.0;
  for (auto _ : st) {
    double s, c;
    qm::sincos(x, s, c);
    acc += s + c;
    x += 1e-7 + 1e-18 * acc;
  }
  benchmark::DoNotOptimize(acc);
}
void BM_Sincos3_sleef(benchmark::State& st) {
  double a[3] = {0.1, 0.2, 0.3}, acc = 0.0;
  for (auto _ : st) {
    double s[3], c[3];
    qm::sincos3(a, s, c);
    acc += s[0] + c[2];
    a[0] += 1e-7 + 1e-18 * acc;
  }
  benchmark::DoNotOptimize(acc);
}
void BM_TwoThirds_glibc_pow(benchmark::State& st) {
  double x = 0.1, acc = 0.0;
  for (auto _ : st) {
    acc += glibc_pow(x, 2.0 / 3.0);
    x += 1e-7 + 1e-18 * acc;
  }
  benchmark::DoNotOptimize(acc);
}
void BM_TwoThirds_sleef_cbrt(benchmark::State& st) {
  double x = 0.1, acc = 0.0;
  for (auto _ : st) {
    acc += qm::pow_two_thirds(x);
    x += 1e-7 + 1e-18 * acc;
  }
  benchmark::DoNotOptimize(acc);
}
void BM_TwoThirds3_sleef(benchmark::State& st) {
  double v[3] = {0.1, -0.2, 0.3}, acc = 0.0;
  for (auto _ : st) {
    double y[3];
    qm::pow_two_thirds3(v, y);
    acc += y[0] + y[2];
    v[0] += 1e-7 + 1e-18 * acc;
  }
  benchmark::DoNotOptimize(acc);
}
template <double (*F)(double)>
void unary(benchmark::State& st, double x0) {
  double x = x0, acc = 0.0;
  for (auto _ : st) {
    acc += F(x);
    x += 1e-7 + 1e-18 * acc;
  }
  benchmark::DoNotOptimize(acc);
}
double call_glibc_sin(double x) { return glibc_sin(x); }
double call_glibc_log(double x) { return glibc_log(x); }
double call_sleef_sin(double x) { return qm::sin(x); }
double call_sleef_log(double x) { return qm::log(x); }
void BM_Sin_glibc(benchmark::State& st) { unary<call_glibc_sin>(st, 0.1); }
void BM_Sin_sleef(benchmark::State& st) { unary<call_sleef_sin>(st, 0.1); }
void BM_Log_glibc(benchmark::State& st) { unary<call_glibc_log>(st, 0.3); }
void BM_Log_sleef(benchmark::State& st) { unary<call_sleef_log>(st, 0.3); }
void BM_SinN_sleef4(benchmark::State& st) {
  double x[4] = {0.1, 0.2, 0.3, 0.4}, acc = 0.0;
  for (auto _ : st) {
    double y[4];
    qm::sin_n(x, y, 4);
    acc += y[0] + y[3];
    x[0] += 1e-7 + 1e-18 * acc;
  }
  benchmark::DoNotOptimize(acc);
}
void BM_LogN_sleef4(benchmark::State& st) {
  double x[4] = {0.3, 0.4, 0.5, 0.6}, acc = 0.0;
  for (auto _ : st) {
    double y[4];
    qm::log_n(x, y, 4);
    acc += y[0] + y[3];
    x[0] += 1e-7 + 1e-18 * acc;
  }
  benchmark::DoNotOptimize(acc);
}

}  // namespace

BENCHMARK(BM_Sincos_glibc)->Name("BM_Sincos/glibc");
BENCHMARK(BM_Sincos_sleef)->Name("BM_Sincos/sleef");
BENCHMARK(BM_Sincos3_sleef)->Name("BM_Sincos3/sleef");
BENCHMARK(BM_TwoThirds_glibc_pow)->Name("BM_TwoThirds/glibc_pow");
BENCHMARK(BM_TwoThirds_sleef_cbrt)->Name("BM_TwoThirds/sleef_cbrt");
BENCHMARK(BM_TwoThirds3_sleef)->Name("BM_TwoThirds3/sleef");
BENCHMARK(BM_Sin_glibc)->Name("BM_Sin/glibc");
BENCHMARK(BM_Sin_sleef)->Name("BM_Sin/sleef");
BENCHMARK(BM_SinN_sleef4)->Name("BM_SinN/sleef4");
BENCHMARK(BM_Log_glibc)->Name("BM_Log/glibc");
BENCHMARK(BM_Log_sleef)->Name("BM_Log/sleef");
BENCHMARK(BM_LogN_sleef4)->Name("BM_LogN/sleef4");

BENCHMARK_MAIN();
