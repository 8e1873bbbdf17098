#include "quadtwist/control/theory.hpp"

#include <fmt/format.h>

#include <limits>

#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {

double lambda1_bound(double eps, double chi, double delta) noexcept {
  if (!(eps > 4.0)) return std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(delta)) return std::numeric_limits<double>::infinity();
  const double k = eps / 4.0 - 1.0;
  const double num =
      eps * eps / 4.0 +
      (eps * chi + eps * eps * eps / 4.0 + eps * eps / 4.0 + eps / 4.0 + delta * delta) * k;
  return num / ((2.0 * chi + eps * eps / 4.0) * k);
}

namespace {

std::string axes_text(const Vec6& v) {
  std::string s = "[";
  for (int i = 0; i < 6; ++i) s += fmt::format("{}{:g}", i ? ", " : "", v[i]);
  return s + "]";
}

Condition all_positive(const std::string& name, const Vec6& v) {
  return {name + " > 0", axes_text(v), (v.array() > 0.0).all()};
}

/// Records the first sample time at which λ1 exceeds the bound on each axis.
class BoundWatcher final : public RowSink {
 public:
  explicit BoundWatcher(const Vec6& bound) : bound_(bound) {}
  void on_row(std::int64_t, double t, const Vec12&, const ControlOutput& c) override {
    for (int i = 0; i < 6; ++i) {
      auto& m = met_[static_cast<std::size_t>(i)];
      if (!m && c.lambda1[i] > bound_[i]) m = t;
    }
  }
  std::array<std::optional<double>, 6> met_;

 private:
  Vec6 bound_;
};

}  // namespace

TheoryReport check_theory(const Scenario& sc, const std::optional<Vec6>& delta) {
  TheoryReport rep;
  const ControllerParams& c = sc.controller;
  if (delta) {
    rep.delta = *delta;
    rep.delta_from_scenario = false;
  } else {
    rep.delta = DisturbanceModel(sc.disturbance).derivative_bound();
  }
  if (c.type != ControllerType::kPid) {
    rep.conditions.push_back({"0 < alpha1 < 1 (eq. 9)", fmt::format("{:g}", c.alpha1),
                              c.alpha1 > 0.0 && c.alpha1 < 1.0});
    rep.conditions.push_back(all_positive("beta1", c.beta1));
    rep.conditions.push_back(all_positive("beta2", c.beta2));
    rep.conditions.push_back(all_positive("beta3", c.beta3));
  }
  const bool adapts_l =
      c.type == ControllerType::kAstsmc &&
      (c.adaptation == Adaptation::kDualLayer || c.adaptation == Adaptation::kBarrier);
  if (adapts_l) {
    // The L laws (docs/controller.md#dual-layer, #barrier): no bound on the perturbation is
    // needed, so eq. (24) does not apply; check the relations between their parameters.
    if (c.adaptation == Adaptation::kDualLayer) {
      const DualLayerParams& d = c.dual_layer;
      rep.conditions.push_back(all_positive("dual_layer.a0", d.a0));
      rep.conditions.push_back({"0 < dual_layer.alpha < 1", fmt::format("{:g}", d.alpha),
                                d.alpha > 0.0 && d.alpha < 1.0});
      rep.conditions.push_back({"dual_layer.tau > 0", fmt::format("{:g}", d.tau), d.tau > 0.0});
      rep.conditions.push_back(
          {"dual_layer.l_min <= l_init <= l_max",
           axes_text(d.l_min) + " <= " + axes_text(d.l_init) + " <= " + axes_text(d.l_max),
           (d.l_min.array() <= d.l_init.array()).all() &&
               (d.l_init.array() <= d.l_max.array()).all()});
    } else {
      const BarrierParams& b = c.barrier;
      rep.conditions.push_back(all_positive("barrier.a0", b.a0));
      rep.conditions.push_back(all_positive("barrier.width", b.width));
      rep.conditions.push_back(all_positive("barrier.l_floor", b.l_floor));
      rep.conditions.push_back(
          {"barrier.l_init <= l_max and l_floor <= l_max",
           axes_text(b.l_init) + ", " + axes_text(b.l_floor) + " <= " + axes_text(b.l_max),
           (b.l_init.array() <= b.l_max.array()).all() &&
               (b.l_floor.array() <= b.l_max.array()).all()});
    }
    rep.bound_note = fmt::format(
        "no gain bound is needed: adaptation {} adapts lambda2 = L and lambda1 = a0 sqrt(L) "
        "(eq. (24) applies to the paper and shtessel laws only)",
        to_string(c.adaptation));
    return rep;
  }
  switch (c.type) {
    case ControllerType::kAstsmc:
      rep.conditions.push_back(
          {"epsilon > 4 (eq. 24)", axes_text(c.epsilon), (c.epsilon.array() > 4.0).all()});
      rep.conditions.push_back(all_positive("omega1", c.omega1));
      rep.conditions.push_back(all_positive("gamma1", c.gamma1));
      rep.conditions.push_back(all_positive("chi", c.chi));
      if (c.adaptation == Adaptation::kShtessel) {
        rep.conditions.push_back(all_positive("mu (the shtessel law needs a dead band)", c.mu));
      }
      break;
    case ControllerType::kStsmc:
      rep.conditions.push_back(all_positive("lambda1", c.lambda1));
      rep.conditions.push_back(all_positive("lambda2", c.lambda2));
      break;
    case ControllerType::kSmc:
      rep.conditions.push_back(all_positive("k", c.k));
      break;
    case ControllerType::kPid:
      rep.conditions.push_back(all_positive("kp", c.kp));
      rep.conditions.push_back(all_positive("kd", c.kd));
      break;
  }
  if (c.type == ControllerType::kAstsmc) {
    rep.has_bound = true;
    for (int i = 0; i < 6; ++i) rep.bound[i] = lambda1_bound(c.epsilon[i], c.chi[i], rep.delta[i]);
    Scenario s = sc;
    s.decimation = 1;
    BoundWatcher w(rep.bound);
    const RunResult r = simulate(s, &w);
    rep.simulated = true;
    rep.met_at = w.met_;
    rep.lambda1_max = r.metrics.lambda1_max;
    rep.diverged = r.status == RunStatus::kDiverged;
    rep.diverged_at = r.diverged_at;
    if (c.adaptation == Adaptation::kPaper) {
      // The proof of the paper's law needs λ1 above the bound: say whether its adaptation gets
      // there in this run (the Shtessel law keeps λ1 near what s needs, by design).
      bool all_met = true;
      std::string which;
      for (int i = 0; i < 6; ++i) {
        if (!rep.met_at[static_cast<std::size_t>(i)]) {
          all_met = false;
          which +=
              (which.empty() ? "" : ", ") + std::string(kAxisNames[static_cast<std::size_t>(i)]);
        }
      }
      rep.conditions.push_back({"lambda1 exceeds the eq. (24) bound on every axis within the run",
                                all_met ? "yes" : "not on " + which, all_met});
    }
  }
  return rep;
}

}  // namespace quadtwist
