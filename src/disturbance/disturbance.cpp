#include "quadtwist/disturbance/disturbance.hpp"

namespace quadtwist {

void DisturbanceModel::operator()(double t, Vec6& d) const noexcept {
  d.setZero();
  for (const DisturbanceTerm& term : terms_) {
    if (term.type == DisturbanceType::kSine) {
      for (int i = 0; i < kNumAxes; ++i) {
        if (term.amplitude[i] != 0.0) {
          d[i] += term.amplitude[i] * std::sin(term.omega[i] * t + term.phase[i]) + term.offset[i];
        } else {
          d[i] += term.offset[i];
        }
      }
    } else {
      for (int i = 0; i < kNumAxes; ++i) {
        if (term.t_on[i] <= t && t < term.t_off[i]) d[i] += term.offset[i];
      }
    }
  }
}

Vec6 DisturbanceModel::derivative_bound() const noexcept {
  Vec6 b = Vec6::Zero();
  for (const DisturbanceTerm& term : terms_) {
    for (int i = 0; i < kNumAxes; ++i) {
      if (term.type == DisturbanceType::kSine) {
        b[i] += std::abs(term.amplitude[i] * term.omega[i]);
      } else if (term.offset[i] != 0.0) {
        b[i] = std::numeric_limits<double>::infinity();
      }
    }
  }
  return b;
}

}  // namespace quadtwist
