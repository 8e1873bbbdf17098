// quadtwist — tuning parameters and objectives (tune/tune.hpp): the optimizer's unit variable
// y ∈ [0, 1] to a value and back (linear or log scale), the aggregates, the algorithm names,
// the built-in parameters of each controller type, and the `--set` lines that put values
// into a scenario. The tuning file is read in tune.cpp, its parameters in read_parameters.cpp.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "quadtwist/math/math.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::tune {

double to_value(const Parameter& p, double y) noexcept {
  if (!(y > 0.0)) return p.lower;
  if (y >= 1.0) return p.upper;
  const double x =
      p.log ? math::exp(math::log(p.lower) + y * (math::log(p.upper) - math::log(p.lower)))
            : p.lower + y * (p.upper - p.lower);
  return std::clamp(x, p.lower, p.upper);
}

double to_unit(const Parameter& p, double x) noexcept {
  if (std::isnan(x)) return 0.5;
  if (x <= p.lower) return 0.0;
  if (x >= p.upper) return 1.0;
  return p.log ? (math::log(x) - math::log(p.lower)) / (math::log(p.upper) - math::log(p.lower))
               : (x - p.lower) / (p.upper - p.lower);
}

const char* to_string(Aggregate a) noexcept {
  switch (a) {
    case Aggregate::kMean:
      return "mean";
    case Aggregate::kP95:
      return "p95";
    case Aggregate::kMax:
      return "max";
  }
  return "mean";
}

double aggregate(Aggregate a, const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  switch (a) {
    case Aggregate::kMean: {
      double s = 0.0;
      for (double x : v) s += x;  // flight order
      return s / static_cast<double>(v.size());
    }
    case Aggregate::kP95: {
      std::vector<double> s = v;
      std::sort(s.begin(), s.end());
      return campaign::percentile_sorted(s, 0.95);
    }
    case Aggregate::kMax:
      return *std::max_element(v.begin(), v.end());
  }
  return v[0];
}

std::vector<std::string> Objective::part_names() const {
  std::vector<std::string> out{metric};
  for (const auto& [m, w] : plus) out.push_back(m);
  return out;
}

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> k = {"bobyqa", "neldermead", "cobyla",
                                             "sbplx",  "crs2",       "isres"};
  return k;
}

bool is_global(const std::string& a) { return a == "crs2" || a == "isres"; }

std::vector<std::pair<std::string, std::pair<double, double>>> default_parameters(
    const std::string& controller) {
  if (controller == "astsmc") {
    return {{"controller.beta1[0:3]", {0.1, 20}},
            {"controller.beta2[0:3]", {0.1, 20}},
            {"controller.mu[0:3]", {0.001, 0.5}}};
  }
  if (controller == "stsmc") {
    return {{"controller.beta1[0:3]", {0.1, 20}},
            {"controller.lambda1[0:3]", {0.1, 50}},
            {"controller.lambda2[0:3]", {0.05, 50}}};
  }
  if (controller == "smc") {
    return {{"controller.beta1[0:3]", {0.1, 20}},
            {"controller.beta2[0:3]", {0.1, 20}},
            {"controller.k[0:3]", {0.1, 50}}};
  }
  return {{"controller.kp[0:3]", {0.5, 50}},
          {"controller.ki[0:3]", {0.01, 20}},
          {"controller.kd[0:3]", {0.1, 20}}};
}

std::vector<std::pair<std::string, std::pair<double, double>>> default_parameters(
    const std::string& controller, const std::string& adaptation) {
  if (controller == "astsmc" && adaptation == "dual_layer") {
    return {{"controller.dual_layer.alpha", {0.5, 0.99}},
            {"controller.dual_layer.margin[0:3]", {0.005, 0.5}},
            {"controller.dual_layer.r0[0:3]", {0.05, 5}},
            {"controller.dual_layer.gamma[0:3]", {0.1, 10}},
            {"controller.dual_layer.tau", {0.01, 1}}};
  }
  if (controller == "astsmc" && adaptation == "barrier") {
    return {{"controller.barrier.width[0:3]", {0.01, 1}},
            {"controller.barrier.l_floor[0:3]", {0.1, 20}},
            {"controller.barrier.k_reach[0:3]", {1, 100}}};
  }
  return default_parameters(controller);
}

std::vector<std::string> parameter_sets(const Tuning& t, const ControllerTuning& ct,
                                        const std::vector<double>& x) {
  (void)t;
  std::vector<std::pair<std::string, std::vector<double>>> vectors;  // first-appearance order
  std::vector<std::string> out;
  for (std::size_t k = 0; k < ct.parameters.size(); ++k) {
    const Parameter& p = ct.parameters[k];
    if (!p.is_vector) {
      out.push_back(fmt::format("{}={}", p.key, x[k]));
      continue;
    }
    auto it = std::find_if(vectors.begin(), vectors.end(),
                           [&](const auto& kv) { return kv.first == p.key; });
    if (it == vectors.end()) {
      vectors.emplace_back(p.key, p.full_base);
      it = vectors.end() - 1;
    }
    for (int j = p.begin; j < p.end; ++j) it->second[static_cast<std::size_t>(j)] = x[k];
  }
  for (const auto& [key, vals] : vectors) {
    std::string s = key + "=[";
    for (std::size_t j = 0; j < vals.size(); ++j) s += fmt::format("{}{}", j ? ", " : "", vals[j]);
    out.push_back(s + "]");
  }
  return out;
}

std::vector<double> base_values(const ControllerTuning& ct) {
  std::vector<double> x;
  for (const Parameter& p : ct.parameters) {
    x.push_back(std::isnan(p.base) ? to_value(p, 0.5) : std::clamp(p.base, p.lower, p.upper));
  }
  return x;
}

}  // namespace quadtwist::tune
