// quadtwist — the run metrics by name (docs/tuning.md), for campaign success criteria
// (docs/campaigns.md) and tuning objectives. Every name gives one number of a finished run:
//   itae_p, iae_p        Σ over x, y, z of the per-axis ITAE, IAE
//   rmse_p, steady_rmse_p ‖(RMSE_x, RMSE_y, RMSE_z)‖ over the run / over t ≥ steady_after
//   max_ep               max ‖e_p‖ over t ≥ steady_after
//   settling_time        a never-settled run counts as the duration
//   chattering_u1..u4, energy_u1..u4, max_tilt_deg,
//   saturation_share     0 without rotors
//   limited_share        share of samples an eq. (2) guard engaged or the allocation
//                        saturated (docs/metrics.md)
// A diverged run has no meaningful metric: `metric_value` then returns +∞ (callers decide
// the penalty).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quadtwist/sim/simulator.hpp"

namespace quadtwist {

/// Every metric name, in a fixed order (columns of flights.csv, history.csv).
[[nodiscard]] const std::vector<std::string>& metric_names();

[[nodiscard]] bool is_metric_name(std::string_view name);

/// The value of `name` for run `r` of `duration` seconds (+∞ when it diverged).
/// `name` must be a metric name.
[[nodiscard]] double metric_value(const RunResult& r, std::string_view name, double duration);

}  // namespace quadtwist
