// quadtwist — deterministic disturbances (docs/model.md#disturbances): additive accelerations per
// axis (m/s² on x, y, z; rad/s² on φ, θ, ψ), 6-vectors in the order (x, y, z, φ, θ, ψ).
//   sine:  d = a sin(w t + p) + b
//   step:  d = offset  for t_on ≤ t < t_off   (t_off = +∞ when absent)
// Several terms add. They are evaluated at the RK4 stage times
// (docs/model.md#discrete-time-execution).
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "quadtwist/types.hpp"

namespace quadtwist {

enum class DisturbanceType { kSine, kStep };

struct DisturbanceTerm {
  DisturbanceType type = DisturbanceType::kSine;
  Vec6 amplitude = Vec6::Zero();                                         ///< sine a
  Vec6 omega = Vec6::Zero();                                             ///< sine w [rad/s]
  Vec6 phase = Vec6::Zero();                                             ///< sine p [rad]
  Vec6 offset = Vec6::Zero();                                            ///< sine b; step value
  Vec6 t_on = Vec6::Zero();                                              ///< step start [s]
  Vec6 t_off = Vec6::Constant(std::numeric_limits<double>::infinity());  ///< step end [s]
};

/// A sum of deterministic terms. Built once at the edge; `operator()` is allocation-free.
class DisturbanceModel {
 public:
  DisturbanceModel() = default;
  explicit DisturbanceModel(std::vector<DisturbanceTerm> terms);

  /// d(t), the sum of all terms.
  void operator()(double t, Vec6& d) const noexcept;
  [[nodiscard]] Vec6 at(double t) const noexcept {
    Vec6 d;
    (*this)(t, d);
    return d;
  }
  /// Bound on |ḋ| per axis: Σ |a·w| over sines; +∞ on an axis where a step acts
  /// (docs/controller.md#theory-checks; a step has an unbounded derivative).
  [[nodiscard]] Vec6 derivative_bound() const noexcept;
  [[nodiscard]] const std::vector<DisturbanceTerm>& terms() const noexcept { return terms_; }

 private:
  std::vector<DisturbanceTerm> terms_;
  /// Per term and axis: the first axis whose sine has the same (w, p), so its sin is reused.
  std::vector<std::array<int, kNumAxes>> same_;
};

}  // namespace quadtwist
