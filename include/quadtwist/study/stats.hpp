// quadtwist — the statistics of a set of flights: one controller's flights of a campaign,
// or a flight set of a tuning. One type for the campaign report, the tuning report and the
// claim verdicts of `reproduce` (docs/campaigns.md#outputs, docs/tuning.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"

namespace quadtwist::study {

struct FlightStats {
  std::string controller;  ///< the controller name of the flights ("" = every record)
  std::int64_t flights = 0, successes = 0, divergences = 0;
  campaign::Interval wilson;  ///< 95 % Wilson interval of successes / flights
  /// Steady RMSE ‖e_p‖ [m] over the flights that have one (diverged flights left out):
  /// median, 95th percentile, largest, mean; NaN when no flight has one.
  double rmse_median = 0, rmse_p95 = 0, rmse_max = 0, rmse_mean = 0;
  /// The same median and 95th percentile with a diverged flight counted as +∞ (the
  /// tuning report's reading: a diverged flight is the worst flight).
  double rmse_median_all = 0, rmse_p95_all = 0;
  double settling_median = 0;                  ///< [s]; a diverged flight counts the duration
  double chattering_median[4] = {0, 0, 0, 0};  ///< u1..u4, total variation per second
  /// The tuning objective aggregated over the set (filled by the tuning report).
  double objective = 0;
};

/// The statistics of `records` — only those of `controller` unless it is empty; `duration`
/// is the flights' duration (the settling time of a diverged flight).
[[nodiscard]] FlightStats flight_stats(const std::vector<campaign::FlightRecord>& records,
                                       const std::string& controller, double duration);

/// One FlightStats per controller of `c`, in its order.
[[nodiscard]] std::vector<FlightStats> controller_stats(
    const campaign::Campaign& c, const std::vector<campaign::FlightRecord>& records);

}  // namespace quadtwist::study
