// quadtwist — the robustness envelope of a campaign with `sweep` (docs/campaigns.md#envelopes):
// per sweep, criterion and controller, along the sweep's grid values, the success rate with
// its 95 % Wilson interval and the margins.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"

namespace quadtwist::study {

/// One controller's curve along one sweep under one criterion (0: the first or only one).
struct EnvelopeCurve {
  std::size_t sweep = 0, criterion = 0;
  std::string controller;
  std::vector<std::int64_t> flights, successes, diverged;  ///< per grid value
  /// Per grid value: successes / flights, the Wilson ends, and over the flights that did not
  /// diverge the median and p95 of steady_rmse_p [m] and the median of chattering_u2 (NaN
  /// when none).
  std::vector<double> rate, low, high, rmse_median, rmse_p95, u2_median;
  campaign::Margins m;
};
struct Envelope {
  std::vector<EnvelopeCurve> curves;  ///< by sweep, criterion, controller
};

/// The envelope of sorted or unsorted records (empty without sweeps).
[[nodiscard]] Envelope envelope(const campaign::Campaign& c,
                                const std::vector<campaign::FlightRecord>& recs);

/// Criterion k's success of a record (k = 0 is the first named criterion, or `success`).
[[nodiscard]] bool passed(const campaign::FlightRecord& r, std::size_t k);

}  // namespace quadtwist::study
