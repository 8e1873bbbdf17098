// quadtwist — the paper's theory conditions (docs/controller.md#theory-checks).
//   0 < α1 < 1 (eq. 9), ε > 4 (eq. 24), β, ω1, γ1, χ > 0, and the eq. (24) lower bound
//     λ1 > [ε²/4 + (εχ + ε³/4 + ε²/4 + ε/4 + δ²)(ε/4 − 1)] / [(2χ + ε²/4)(ε/4 − 1)]
//   for a disturbance-derivative bound δ (|ḋ| ≤ δ, Assumption 2). With ε = 5, χ = 1 it is
//   (17.1875 + δ²/4)/2.0625 = 25/3 + 4δ²/33.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "quadtwist/sim/scenario.hpp"

namespace quadtwist {

/// Eq. (24); +∞ when δ is infinite, NaN when ε ≤ 4 (no bound exists).
[[nodiscard]] double lambda1_bound(double epsilon, double chi, double delta) noexcept;

struct Condition {
  std::string name;   ///< e.g. "epsilon > 4 (eq. 24)"
  std::string value;  ///< the values checked
  bool holds = false;
};

struct TheoryReport {
  std::vector<Condition> conditions;
  Vec6 delta = Vec6::Zero();
  bool delta_from_scenario = true;
  bool has_bound = false;  ///< astsmc with paper or shtessel: eq. (24) applies
  std::string bound_note;  ///< when no bound applies and the reason is not the type
  Vec6 bound = Vec6::Zero();
  std::array<std::optional<double>, 6> met_at;  ///< first t with λ1 > bound (simulated)
  Vec6 lambda1_max = Vec6::Zero();
  bool simulated = false;
  bool diverged = false;
  double diverged_at = 0.0;
  [[nodiscard]] bool all_hold() const noexcept {
    for (const Condition& c : conditions) {
      if (!c.holds) return false;
    }
    return true;
  }
};

/// Checks `sc` against docs/controller.md#theory-checks. `delta` overrides the bound implied by the
/// scenario's deterministic disturbances (Σ|a·w| over sines; a step makes it unbounded). For astsmc
/// the scenario is simulated to find when λ1 first exceeds the bound.
[[nodiscard]] TheoryReport check_theory(const Scenario& sc, const std::optional<Vec6>& delta);

}  // namespace quadtwist
