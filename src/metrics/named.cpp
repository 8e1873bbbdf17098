#include "quadtwist/metrics/named.hpp"

#include <cmath>
#include <limits>

namespace quadtwist {

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> k = {
      "steady_rmse_p", "rmse_p",        "max_ep",           "itae_p",        "iae_p",
      "settling_time", "max_tilt_deg",  "saturation_share", "limited_share", "chattering_u1",
      "chattering_u2", "chattering_u3", "chattering_u4",    "energy_u1",     "energy_u2",
      "energy_u3",     "energy_u4"};
  return k;
}

bool is_metric_name(std::string_view name) {
  for (const std::string& n : metric_names()) {
    if (n == name) return true;
  }
  return false;
}

double metric_value(const RunResult& r, std::string_view name, double duration) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (r.status != RunStatus::kOk) return inf;
  const RunMetrics& m = r.metrics;
  auto norm3 = [&](auto get) {
    const double a = get(m.axes[0]), b = get(m.axes[1]), c = get(m.axes[2]);
    return std::sqrt(a * a + b * b + c * c);
  };
  if (name == "steady_rmse_p") {
    return m.steady_samples > 0 ? norm3([](const AxisMetrics& a) { return a.rmse_steady; }) : inf;
  }
  if (name == "rmse_p") return norm3([](const AxisMetrics& a) { return a.rmse; });
  if (name == "max_ep") return m.steady_samples > 0 ? m.max_ep_steady : inf;
  if (name == "itae_p") return m.axes[0].itae + m.axes[1].itae + m.axes[2].itae;
  if (name == "iae_p") return m.axes[0].iae + m.axes[1].iae + m.axes[2].iae;
  if (name == "settling_time") return m.settling_time ? *m.settling_time : duration;
  if (name == "max_tilt_deg") return m.max_tilt_deg;
  if (name == "saturation_share") return m.saturation_share ? *m.saturation_share : 0.0;
  if (name == "limited_share") return m.limited_share;
  for (int i = 0; i < 4; ++i) {
    if (name == "chattering_u" + std::to_string(i + 1)) return m.chattering[i];
    if (name == "energy_u" + std::to_string(i + 1)) return m.energy[i];
  }
  return inf;
}

}  // namespace quadtwist
