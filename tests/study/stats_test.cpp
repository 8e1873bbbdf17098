// Statistics of a set of flights (include/quadtwist/study/stats.hpp) on hand-made records:
// counts, the Wilson interval, the steady-RMSE percentiles without and with diverged flights
// (+∞), the settling median with a diverged flight counted as the duration, the per-
// controller split in campaign order.
#include "quadtwist/study/stats.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "quadtwist/metrics/named.hpp"

namespace quadtwist::study {
namespace {

std::size_t index_of(const std::string& m) {
  const auto& n = metric_names();
  return static_cast<std::size_t>(std::find(n.begin(), n.end(), m) - n.begin());
}

campaign::FlightRecord rec(const std::string& ctl, double rmse, double settle, bool ok,
                           bool success) {
  campaign::FlightRecord r;
  r.controller = ctl;
  r.ok = ok;
  r.success = success;
  r.metrics.assign(metric_names().size(), ok ? 1.0 : std::numeric_limits<double>::infinity());
  r.metrics[index_of("steady_rmse_p")] = ok ? rmse : std::numeric_limits<double>::infinity();
  r.metrics[index_of("settling_time")] = settle;
  r.metrics[index_of("chattering_u1")] = ok ? 10 * rmse : 1e9;
  return r;
}

TEST(FlightStats, CountsPercentilesAndDivergedFlights) {
  const std::vector<campaign::FlightRecord> recs = {
      rec("a", 0.01, 1.0, true, true), rec("a", 0.03, 3.0, true, false),
      rec("a", 0.02, 2.0, true, true), rec("a", 0, 0, false, false)};
  const FlightStats s = flight_stats(recs, "", 20.0);
  EXPECT_EQ(s.flights, 4);
  EXPECT_EQ(s.successes, 2);
  EXPECT_EQ(s.divergences, 1);
  const campaign::Interval w = campaign::wilson_interval(2, 4);
  EXPECT_EQ(s.wilson.low, w.low);
  EXPECT_EQ(s.wilson.high, w.high);
  // Finite RMSEs {0.01, 0.02, 0.03}: median 0.02, max 0.03, mean 0.02.
  EXPECT_DOUBLE_EQ(s.rmse_median, 0.02);
  EXPECT_DOUBLE_EQ(s.rmse_max, 0.03);
  EXPECT_DOUBLE_EQ(s.rmse_mean, 0.02);
  EXPECT_DOUBLE_EQ(s.rmse_p95, campaign::percentile_sorted({0.01, 0.02, 0.03}, 0.95));
  // With the diverged flight as +∞: {0.01, 0.02, 0.03, ∞}.
  const std::vector<double> all = {0.01, 0.02, 0.03, std::numeric_limits<double>::infinity()};
  EXPECT_DOUBLE_EQ(s.rmse_median_all, campaign::percentile_sorted(all, 0.5));
  EXPECT_TRUE(std::isinf(s.rmse_p95_all));
  // Settling {1, 3, 2, 20 (diverged = the duration)}: median of {1, 2, 3, 20}.
  EXPECT_DOUBLE_EQ(s.settling_median, campaign::percentile_sorted({1, 2, 3, 20}, 0.5));
  EXPECT_DOUBLE_EQ(s.chattering_median[0], campaign::percentile_sorted({0.1, 0.2, 0.3, 1e9}, 0.5));
}

TEST(FlightStats, NoFiniteRmseIsNaN) {
  const FlightStats s = flight_stats({rec("a", 0, 0, false, false)}, "a", 5.0);
  EXPECT_EQ(s.flights, 1);
  EXPECT_TRUE(std::isnan(s.rmse_max));
  EXPECT_TRUE(std::isnan(s.rmse_mean));
  EXPECT_DOUBLE_EQ(s.settling_median, 5.0);
}

TEST(FlightStats, PerControllerInCampaignOrder) {
  campaign::Campaign c;
  c.controllers = {"pid", "astsmc:shtessel"};
  c.duration = 10;
  const std::vector<campaign::FlightRecord> recs = {rec("astsmc:shtessel", 0.01, 1, true, true),
                                                    rec("pid", 0.5, 4, true, false),
                                                    rec("astsmc:shtessel", 0.02, 2, true, true)};
  const std::vector<FlightStats> s = controller_stats(c, recs);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].controller, "pid");
  EXPECT_EQ(s[0].flights, 1);
  EXPECT_EQ(s[0].successes, 0);
  EXPECT_EQ(s[1].controller, "astsmc:shtessel");
  EXPECT_EQ(s[1].flights, 2);
  EXPECT_DOUBLE_EQ(s[1].rmse_median, campaign::percentile_sorted({0.01, 0.02}, 0.5));
}

}  // namespace
}  // namespace quadtwist::study
