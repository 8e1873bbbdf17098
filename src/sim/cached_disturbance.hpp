// quadtwist — the disturbance of a run as the sample loop evaluates it
// (docs/model.md#disturbances): a plan of its sines made once per run and a one-entry cache in
// front of it. Private to src/sim/ (the loop and the tabulated time inputs use the same code, so
// the same values).
#pragma once

#include <cmath>
#include <vector>

#include "quadtwist/disturbance/disturbance.hpp"
#include "quadtwist/math/math.hpp"

namespace quadtwist::sim_detail {

/// d(t) of a disturbance whose terms are all sines, planned once per run: per term the
/// distinct (w, p) pairs (one sin each), per axis which of them it uses. The operations and
/// their order are DisturbanceModel's: d_i = 0, then per term d_i += a_i sin(w t + p) + b_i
/// (d_i += b_i where a_i = 0); only the bookkeeping moves out of the sample loop.
class SinePlan {
 public:
  /// False when some term is not a sine (the model is then asked directly).
  bool build(const std::vector<DisturbanceTerm>& terms) {
    for (const DisturbanceTerm& term : terms) {
      if (term.type != DisturbanceType::kSine) return false;
    }
    for (const DisturbanceTerm& term : terms) {
      Term pt;
      for (int i = 0; i < kNumAxes; ++i) {
        pt.amplitude[i] = term.amplitude[i];
        pt.offset[i] = term.offset[i];
        if (term.amplitude[i] == 0.0) continue;
        // Axes with the same (w, p) share one sin (bit-identical: same argument).
        int j = 0;
        while (j < pt.sines && !(pt.omega[j] == term.omega[i] && pt.phase[j] == term.phase[i])) {
          ++j;
        }
        if (j == pt.sines) {
          pt.omega[j] = term.omega[i];
          pt.phase[j] = term.phase[i];
          ++pt.sines;
        }
        pt.sine[i] = j;
      }
      terms_.push_back(pt);
    }
    return true;
  }
  void operator()(double t, Vec6& d) const noexcept {
    for (int i = 0; i < kNumAxes; ++i) d[i] = 0.0;
    for (const Term& term : terms_) {
      double arg[kNumAxes], sn[kNumAxes];
      for (int j = 0; j < term.sines; ++j) arg[j] = term.omega[j] * t + term.phase[j];
      math::sin_n(arg, sn, term.sines);  // the distinct sines in vector calls: sin's bits
      for (int i = 0; i < kNumAxes; ++i) {
        if (term.amplitude[i] != 0.0) {
          d[i] += term.amplitude[i] * sn[term.sine[i]] + term.offset[i];
        } else {
          d[i] += term.offset[i];
        }
      }
    }
  }

 private:
  struct Term {
    double amplitude[kNumAxes] = {}, offset[kNumAxes] = {};
    int sine[kNumAxes] = {};  // which of the distinct sines an axis uses
    double omega[kNumAxes] = {}, phase[kNumAxes] = {};
    int sines = 0;  // distinct (w, p) pairs
  };
  std::vector<Term> terms_;
};

/// One-entry cache in front of the disturbance: rk4_step asks for d(t), d(t + h/2), d(t + h),
/// and the next step's d(t_{k+1}) is often the same double as this one's t + h.
class CachedDisturbance {
 public:
  explicit CachedDisturbance(const DisturbanceModel& m) : m_(m) {
    planned_ = plan_.build(m.terms());
  }
  void operator()(double t, Vec6& d) const noexcept {
    if (valid_ && t == t_) {
      d = d_;
      return;
    }
    if (planned_) {
      plan_(t, d);
    } else {
      m_(t, d);
    }
    t_ = t;
    d_ = d;
    valid_ = true;
  }

 private:
  const DisturbanceModel& m_;
  SinePlan plan_;
  bool planned_ = false;
  mutable bool valid_ = false;
  mutable double t_ = 0.0;
  mutable Vec6 d_ = Vec6::Zero();
};

}  // namespace quadtwist::sim_detail
