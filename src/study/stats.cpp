// quadtwist — statistics of a set of flights (study/stats.hpp).
#include "quadtwist/study/stats.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "quadtwist/metrics/named.hpp"

namespace quadtwist::study {
namespace {

std::size_t metric_index(const std::string& name) {
  const auto& n = metric_names();
  return static_cast<std::size_t>(std::find(n.begin(), n.end(), name) - n.begin());
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return campaign::percentile_sorted(v, 0.5);
}

}  // namespace

FlightStats flight_stats(const std::vector<campaign::FlightRecord>& records,
                         const std::string& controller, double duration) {
  FlightStats s;
  s.controller = controller;
  const std::size_t k = metric_index("steady_rmse_p");
  const std::size_t ks = metric_index("settling_time");
  std::size_t kc[4];
  for (std::size_t u = 0; u < 4; ++u) kc[u] = metric_index(fmt::format("chattering_u{}", u + 1));
  std::vector<double> rmse, rmse_all, settle, ch[4];
  for (const campaign::FlightRecord& r : records) {
    if (!controller.empty() && r.controller != controller) continue;
    ++s.flights;
    s.successes += r.success ? 1 : 0;
    s.divergences += r.ok ? 0 : 1;
    if (std::isfinite(r.metrics[k])) rmse.push_back(r.metrics[k]);
    rmse_all.push_back(r.metrics[k]);
    settle.push_back(r.ok ? r.metrics[ks] : duration);
    for (std::size_t u = 0; u < 4; ++u) ch[u].push_back(r.metrics[kc[u]]);
  }
  s.wilson = campaign::wilson_interval(s.successes, s.flights);
  std::sort(rmse.begin(), rmse.end());
  s.rmse_median = campaign::percentile_sorted(rmse, 0.5);
  s.rmse_p95 = campaign::percentile_sorted(rmse, 0.95);
  s.rmse_max = rmse.empty() ? std::nan("") : rmse.back();
  double sum = 0;
  for (double v : rmse) sum += v;
  s.rmse_mean = rmse.empty() ? std::nan("") : sum / static_cast<double>(rmse.size());
  std::sort(rmse_all.begin(), rmse_all.end());
  s.rmse_median_all = campaign::percentile_sorted(rmse_all, 0.5);
  s.rmse_p95_all = campaign::percentile_sorted(rmse_all, 0.95);
  s.settling_median = median_of(settle);
  for (std::size_t u = 0; u < 4; ++u) s.chattering_median[u] = median_of(ch[u]);
  return s;
}

std::vector<FlightStats> controller_stats(const campaign::Campaign& c,
                                          const std::vector<campaign::FlightRecord>& records) {
  std::vector<FlightStats> out;
  for (const std::string& ctl : c.controllers)
    out.push_back(flight_stats(records, ctl, c.duration));
  return out;
}

}  // namespace quadtwist::study
