// The barrier law in the simulated ideal world (docs/controller.md#barrier): once an axis
// has entered the barrier phase, its |s| stays below the width on every later sample; and
// the logged gains are a0√L_k, L_k with L_k the barrier function of s_k.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {
namespace {

/// Entry (the first sample with |s_k| ≤ w/2: the phase begins at k + 1) and the largest
/// |s| after it, per axis; checks the logged gains of the barrier phase.
class BarrierWatch final : public RowSink {
 public:
  explicit BarrierWatch(const BarrierParams& b) : b_(b) {}
  void on_row(std::int64_t k, double, const Vec12&, const ControlOutput& c) override {
    for (int i = 0; i < 6; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const double a = std::abs(c.s[i]), w = b_.width[i];
      if (entered_at[u] >= 0) {
        max_after[u] = std::max(max_after[u], a);
        const double l = a < w ? std::min(b_.l_floor[i] * w / (w - a), b_.l_max[i]) : b_.l_max[i];
        max_gain_err = std::max(max_gain_err, std::abs(c.lambda2[i] - l) / l);
        max_gain_err =
            std::max(max_gain_err, std::abs(c.lambda1[i] - b_.a0[i] * std::sqrt(l)) / std::sqrt(l));
      } else if (a <= w / 2.0) {
        entered_at[u] = k;
      }
    }
  }
  std::array<std::int64_t, 6> entered_at{-1, -1, -1, -1, -1, -1};
  std::array<double, 6> max_after{};
  double max_gain_err = 0.0;

 private:
  BarrierParams b_;
};

TEST(BarrierSim, SlidingVariablesStayBelowTheWidthAfterEntry) {
  const Scenario sc = load_scenario("paper", {"controller.adaptation=barrier"}).scenario;
  BarrierWatch w(sc.controller.barrier);
  const RunResult r = simulate(sc, nullptr, nullptr, &w);
  ASSERT_EQ(r.status, RunStatus::kOk) << r.reason;
  for (int i = 0; i < 6; ++i) {
    const auto u = static_cast<std::size_t>(i);
    EXPECT_GE(w.entered_at[u], 0) << kAxisNames[u];
    EXPECT_LT(w.max_after[u], sc.controller.barrier.width[i]) << kAxisNames[u];
  }
  EXPECT_LT(w.max_gain_err, 1e-12);
}

}  // namespace
}  // namespace quadtwist
