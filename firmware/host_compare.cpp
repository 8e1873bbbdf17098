// quadtwist test firmware — the host side of the docs/embedded.md test. Runs the embeddable law in
// double and in float over the recorded trajectory and compares
//   1. the double law with the simulator's applied inputs (must be bit-identical: the
//      recording and the law's one source are right),
//   2. the emulated Cortex-M4F's float outputs (QEMU_OUT, printed by main.cpp) with the
//      host's float law (same source, same inputs; the target's libm and the host's SLEEF
//      may differ in the last ulp),
//   3. both float runs with the double law (the cost of single precision).
// Exit 0 when every check holds, 1 otherwise.
//   quadtwist_fw_compare QEMU_OUT
#include <algorithm>
#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "quadtwist/math/math.hpp"
#include "trajectory_data.hpp"

namespace {

using namespace quadtwist;

using U4f = std::array<float, 4>;
using U4d = std::array<double, 4>;

template <class T>
std::vector<std::array<T, 4>> run_law(embedded::Params<T> p) {
  // The host's math policy (docs/embedded.md#math): the simulator's law, bit for bit, in double.
  embedded::Cascade<T, T, math::LawMath> law(p);
  const T ts = static_cast<T>(fw::kSampleTime);
  std::vector<std::array<T, 4>> u(fw::kSamples);
  for (int k = 0; k < fw::kSamples; ++k) {
    T x[embedded::kStateSize];
    embedded::Reference<T> r;
    fw::to_law_inputs(fw::kTrajectory[k], x, r);
    embedded::Output<T> out;
    law.compute(x, r, out);
    law.advance(ts);
    u[k] = {out.input.u1, out.input.torque[0], out.input.torque[1], out.input.torque[2]};
  }
  return u;
}

std::uint32_t bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}
float from_bits(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}
/// Distance in units in the last place (ordered integer representation).
std::int64_t ulps(float a, float b) {
  auto ord = [](float f) {
    const auto i = static_cast<std::int64_t>(static_cast<std::int32_t>(bits(f)));
    return i < 0 ? std::int64_t{INT32_MIN} - i : i;
  };
  const std::int64_t d = ord(a) - ord(b);
  return d < 0 ? -d : d;
}

struct Diff {
  double max_rel[4] = {};  ///< max |a − b| / max |b| of the channel
  double max_abs[4] = {};
};
template <class A>
Diff compare(const std::vector<A>& a, const std::vector<U4d>& ref) {
  Diff d;
  double scale[4] = {};
  for (const U4d& r : ref)
    for (int c = 0; c < 4; ++c) scale[c] = std::max(scale[c], std::abs(r[c]));
  for (std::size_t k = 0; k < ref.size(); ++k) {
    for (int c = 0; c < 4; ++c) {
      const double e = std::abs(static_cast<double>(a[k][c]) - ref[k][c]);
      d.max_abs[c] = std::max(d.max_abs[c], e);
      d.max_rel[c] = std::max(d.max_rel[c], e / scale[c]);
    }
  }
  return d;
}
double worst(const Diff& d) {
  double w = 0.0;
  for (double v : d.max_rel) w = std::max(w, v);
  return w;
}
void print(const char* what, const Diff& d) {
  std::printf(
      "%s: max |diff| u1 %.3g N, u2 %.3g, u3 %.3g, u4 %.3g N·m; relative to the "
      "channel's peak %.3g %.3g %.3g %.3g\n",
      what, d.max_abs[0], d.max_abs[1], d.max_abs[2], d.max_abs[3], d.max_rel[0], d.max_rel[1],
      d.max_rel[2], d.max_rel[3]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s QEMU_OUT\n", argv[0]);
    return 2;
  }
  bool ok = true;
  // 1. The double law on the recorded inputs is the simulator's law.
  const auto ud = run_law<double>(fw::params());
  int sim_mismatch = 0;
  for (int k = 0; k < fw::kSamples; ++k) {
    for (int c = 0; c < 4; ++c) sim_mismatch += ud[k][c] != fw::kSimulatorU[k][c];
  }
  std::printf("double law vs the simulator's applied inputs: %d of %d values differ\n",
              sim_mismatch, 4 * fw::kSamples);
  ok = ok && sim_mismatch == 0;
  // 2. The target's float outputs.
  const auto uf = run_law<float>(embedded::convert<float>(fw::params()));
  std::FILE* f = std::fopen(argv[1], "r");
  if (f == nullptr) {
    std::perror(argv[1]);
    return 1;
  }
  std::vector<U4f> uq;
  char line[256];
  bool done = false;
  std::uint32_t checksum = 0, fnv = 2166136261u;
  while (std::fgets(line, sizeof line, f) != nullptr) {
    int k = 0;
    unsigned w[4];
    if (std::sscanf(line, "%d %x %x %x %x", &k, &w[0], &w[1], &w[2], &w[3]) == 5) {
      if (k != static_cast<int>(uq.size())) {
        std::printf("QEMU output: sample %d out of order\n", k);
        ok = false;
      }
      uq.push_back({from_bits(w[0]), from_bits(w[1]), from_bits(w[2]), from_bits(w[3])});
      for (unsigned v : w)
        for (int b = 0; b < 4; ++b) fnv = (fnv ^ ((v >> (8 * b)) & 0xFFu)) * 16777619u;
    } else if (std::sscanf(line, "checksum %x", &checksum) == 1) {
    } else if (std::strncmp(line, "done", 4) == 0) {
      done = true;
    }
  }
  std::fclose(f);
  if (!done || static_cast<int>(uq.size()) != fw::kSamples || checksum != fnv) {
    std::printf(
        "QEMU output incomplete or corrupt: %zu of %d samples, done %d, checksum "
        "%08" PRIx32 " vs %08" PRIx32 "\n",
        uq.size(), fw::kSamples, done, checksum, fnv);
    return 1;
  }
  std::vector<U4d> ufd(uf.size());
  for (std::size_t k = 0; k < uf.size(); ++k)
    for (int c = 0; c < 4; ++c) ufd[k][c] = uf[k][c];
  // ulp distances, counted over every value and over those away from a zero crossing
  // (|u| ≥ 1e-3 of the channel's peak), where an ulp is a meaningful relative size.
  double peak[4] = {};
  for (const U4f& u : uf)
    for (int c = 0; c < 4; ++c) peak[c] = std::max(peak[c], std::abs(static_cast<double>(u[c])));
  int exact = 0, within4 = 0;
  std::int64_t max_ulp_away = 0;
  for (int k = 0; k < fw::kSamples; ++k) {
    for (int c = 0; c < 4; ++c) {
      const std::int64_t d = ulps(uq[k][c], uf[k][c]);
      exact += d == 0;
      within4 += d <= 4;
      if (std::abs(static_cast<double>(uf[k][c])) >= 1e-3 * peak[c]) {
        max_ulp_away = std::max(max_ulp_away, d);
      }
    }
  }
  // The first sample at which the target and the double law leave the tolerances below
  // (diagnostics: where the divergence starts).
  double peak_d[4] = {};
  for (const U4d& u : ud)
    for (int c = 0; c < 4; ++c) peak_d[c] = std::max(peak_d[c], std::abs(u[c]));
  int first_q = -1, first_d = -1;
  for (int k = 0; k < fw::kSamples; ++k) {
    for (int c = 0; c < 4; ++c) {
      const double dq = std::abs(static_cast<double>(uq[k][c]) - ufd[k][c]) / peak[c];
      const double dd = std::abs(ufd[k][c] - ud[k][c]) / peak_d[c];
      if (first_q < 0 && dq > 1e-4) first_q = k;
      if (first_d < 0 && dd > 1e-2) first_d = k;
    }
  }
  std::printf(
      "first sample beyond 1e-4 (target vs host float): %d; beyond 1e-2 (float vs "
      "double): %d\n",
      first_q, first_d);
  const Diff q_vs_f = compare(uq, ufd);
  std::printf(
      "Cortex-M4F (QEMU) float vs host float: %d of %d values bit-identical, %d within "
      "4 ulp; max %" PRId64 " ulp where |u| >= 1e-3 of the channel's peak\n",
      exact, 4 * fw::kSamples, within4, max_ulp_away);
  print("  QEMU float vs host float", q_vs_f);
  // 3. Single vs double precision.
  const Diff f_vs_d = compare(uf, ud);
  const Diff q_vs_d = compare(uq, ud);
  print("host float vs double", f_vs_d);
  print("QEMU float vs double", q_vs_d);
  // Tolerances: the target and the host run the same float operations; only libm's
  // transcendental functions may round differently. Float vs double: ~1e-7 per operation,
  // amplified by the law's integrators and the switching terms.
#ifndef QUADTWIST_FW_TARGET_TOL
#define QUADTWIST_FW_TARGET_TOL 1e-4
#endif
#ifndef QUADTWIST_FW_DOUBLE_TOL
#define QUADTWIST_FW_DOUBLE_TOL 1e-2
#endif
  const double kTargetTol = QUADTWIST_FW_TARGET_TOL, kDoubleTol = QUADTWIST_FW_DOUBLE_TOL;
#ifdef QUADTWIST_FW_COMPARE_SAMPLES
  // An open-loop replay of a law whose states integrate sign(s) and sign(δ) (dual_layer)
  // has no feedback to pull the float states back: last-ulp differences flip a sign near 0
  // and the states drift apart (docs/embedded.md). The tolerances then hold over the first
  // QUADTWIST_FW_COMPARE_SAMPLES samples; the closed loop is compared on the host
  // (EmbeddedLaw.FloatLawTracksTheDoubleLawWithTheGainLaws).
  const std::size_t n_cmp = QUADTWIST_FW_COMPARE_SAMPLES;
  const std::vector<U4f> uq_w(uq.begin(), uq.begin() + n_cmp), uf_w(uf.begin(), uf.begin() + n_cmp);
  const std::vector<U4d> ud_w(ud.begin(), ud.begin() + n_cmp),
      ufd_w(ufd.begin(), ufd.begin() + n_cmp);
  const Diff q_vs_f_w = compare(uq_w, ufd_w), q_vs_d_w = compare(uq_w, ud_w),
             f_vs_d_w = compare(uf_w, ud_w);
  std::printf("over the first %zu samples:\n", n_cmp);
  print("  QEMU float vs host float", q_vs_f_w);
  print("  host float vs double", f_vs_d_w);
  const Diff& q_vs_f_tol = q_vs_f_w;
  const Diff& q_vs_d_tol = q_vs_d_w;
  const Diff& f_vs_d_tol = f_vs_d_w;
#else
  const Diff& q_vs_f_tol = q_vs_f;
  const Diff& q_vs_d_tol = q_vs_d;
  const Diff& f_vs_d_tol = f_vs_d;
#endif
  if (worst(q_vs_f_tol) > kTargetTol) {
    std::printf("FAIL: QEMU vs host float exceeds %.0e of the channel peak\n", kTargetTol);
    ok = false;
  }
  if (worst(q_vs_d_tol) > kDoubleTol || worst(f_vs_d_tol) > kDoubleTol) {
    std::printf("FAIL: float vs double exceeds %.0e of the channel peak\n", kDoubleTol);
    ok = false;
  }
  std::printf("%s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
