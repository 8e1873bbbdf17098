#include "quadtwist/disturbance/disturbance.hpp"

#include "quadtwist/math/math.hpp"

namespace quadtwist {

DisturbanceModel::DisturbanceModel(std::vector<DisturbanceTerm> terms) : terms_(std::move(terms)) {
  same_.resize(terms_.size());
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const DisturbanceTerm& term = terms_[k];
    for (int i = 0; i < kNumAxes; ++i) {
      int j = 0;
      while (j < i && !(term.amplitude[j] != 0.0 && term.omega[j] == term.omega[i] &&
                        term.phase[j] == term.phase[i])) {
        ++j;
      }
      same_[k][static_cast<std::size_t>(i)] = j;
    }
  }
}

void DisturbanceModel::operator()(double t, Vec6& d) const noexcept {
  d.setZero();
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const DisturbanceTerm& term = terms_[k];
    if (term.type == DisturbanceType::kSine) {
      double sn[kNumAxes] = {};
      for (int i = 0; i < kNumAxes; ++i) {
        if (term.amplitude[i] != 0.0) {
          // Axes with the same (w, p) share one sin (bit-identical: same argument).
          const int j = same_[k][static_cast<std::size_t>(i)];
          sn[i] = j < i ? sn[j] : math::sin(term.omega[i] * t + term.phase[i]);
          d[i] += term.amplitude[i] * sn[i] + term.offset[i];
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
