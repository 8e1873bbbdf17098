// quadtwist tests — the dispatch of lanes_isa.hpp: a width's file is called only where the CPU
// has its instruction set.
#include "math/lanes_isa.hpp"

namespace quadtwist::test::lanes {

void eval_sse2(Fn f, const double* x, const double* y, int n, double fx, double fy,
               double* out) noexcept;
void eval_avx(Fn f, const double* x, const double* y, int n, double fx, double fy,
              double* out) noexcept;
void eval_avx512(Fn f, const double* x, const double* y, int n, double fx, double fy,
                 double* out) noexcept;

bool has_width(int width) noexcept {
  __builtin_cpu_init();
  switch (width) {
    case 2:
      return __builtin_cpu_supports("sse2");
    case 4:
      return __builtin_cpu_supports("avx");
    case 8:
      return __builtin_cpu_supports("avx512f");
    default:
      return false;
  }
}

void eval(int width, Fn f, const double* x, const double* y, int n, double fx, double fy,
          double* out) noexcept {
  if (width == 2) eval_sse2(f, x, y, n, fx, fy, out);
  if (width == 4) eval_avx(f, x, y, n, fx, fy, out);
  if (width == 8) eval_avx512(f, x, y, n, fx, fy, out);
}

}  // namespace quadtwist::test::lanes
