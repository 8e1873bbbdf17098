// quadtwist — the robustness envelope of a campaign (study/envelope.hpp).
#include "quadtwist/study/envelope.hpp"

#include <algorithm>
#include <cmath>

#include "quadtwist/metrics/named.hpp"

namespace quadtwist::study {

namespace {

std::size_t metric_index(const std::string& name) {
  const auto& n = metric_names();
  return static_cast<std::size_t>(std::find(n.begin(), n.end(), name) - n.begin());
}

/// One grid value of one sweep, one controller, one criterion.
struct Point {
  std::int64_t flights = 0, successes = 0, diverged = 0;
  campaign::Interval wilson;
  double rate = 0.0, rmse_median = NAN, rmse_p95 = NAN, u2_median = NAN;
};

double median_of(std::vector<double> v, double p = 0.5) {
  std::sort(v.begin(), v.end());
  return campaign::percentile_sorted(v, p);
}

Point point_of(const std::vector<campaign::FlightRecord>& recs, int sweep, int index,
               const std::string& ctl, std::size_t k) {
  Point p;
  std::vector<double> rmse, u2;
  const std::size_t kr = metric_index("steady_rmse_p"), ku = metric_index("chattering_u2");
  for (const campaign::FlightRecord& r : recs) {
    if (r.sweep != sweep || r.sweep_index != index || r.controller != ctl) continue;
    ++p.flights;
    p.successes += passed(r, k) ? 1 : 0;
    p.diverged += r.ok ? 0 : 1;
    // The medians are over the flights that did not diverge (finite metrics), as elsewhere.
    if (std::isfinite(r.metrics[kr])) rmse.push_back(r.metrics[kr]);
    if (std::isfinite(r.metrics[ku])) u2.push_back(r.metrics[ku]);
  }
  p.wilson = campaign::wilson_interval(p.successes, p.flights);
  p.rate = p.flights ? static_cast<double>(p.successes) / static_cast<double>(p.flights) : 0.0;
  p.rmse_median = median_of(rmse);
  p.rmse_p95 = median_of(rmse, 0.95);
  p.u2_median = median_of(u2);
  return p;
}

}  // namespace

bool passed(const campaign::FlightRecord& r, std::size_t k) {
  return r.criteria.empty() ? r.success : static_cast<bool>(r.criteria[k]);
}

Envelope envelope(const campaign::Campaign& c, const std::vector<campaign::FlightRecord>& recs) {
  Envelope e;
  const std::size_t ncrit = std::max<std::size_t>(1, c.criteria.size());
  for (std::size_t s = 0; s < c.sweeps.size(); ++s) {
    const campaign::Sweep& sw = c.sweeps[s];
    for (std::size_t k = 0; k < ncrit; ++k) {
      for (const std::string& ctl : c.controllers) {
        EnvelopeCurve curve;
        curve.sweep = s;
        curve.criterion = k;
        curve.controller = ctl;
        for (std::size_t v = 0; v < sw.values.size(); ++v) {
          const Point p = point_of(recs, static_cast<int>(s), static_cast<int>(v), ctl, k);
          curve.flights.push_back(p.flights);
          curve.successes.push_back(p.successes);
          curve.diverged.push_back(p.diverged);
          curve.rate.push_back(p.rate);
          curve.low.push_back(p.wilson.low);
          curve.high.push_back(p.wilson.high);
          curve.rmse_median.push_back(p.rmse_median);
          curve.rmse_p95.push_back(p.rmse_p95);
          curve.u2_median.push_back(p.u2_median);
        }
        curve.m = campaign::margins(curve.low, curve.rate, c.target);
        e.curves.push_back(std::move(curve));
      }
    }
  }
  return e;
}

}  // namespace quadtwist::study
