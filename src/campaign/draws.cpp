// quadtwist — a campaign's flights (docs/campaigns.md#how-the-draws-are-made): each flight's draws
// (Philox, by flight and key), the drawn columns, the scenario a flight flies with one contender,
// and the statistics of the records (Wilson intervals, percentiles). The campaign file is read in
// campaign.cpp.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/math/math.hpp"
#include "quadtwist/random/streams.hpp"
#include "quadtwist/study/controller_name.hpp"

namespace quadtwist::campaign {

namespace fs = std::filesystem;

std::uint32_t path_stream(const std::string& path) noexcept {
  std::uint32_t h = 2166136261u;
  for (unsigned char ch : path) {
    h ^= ch;
    h *= 16777619u;
  }
  return h;
}

Interval wilson_interval(std::int64_t successes, std::int64_t n) noexcept {
  if (n <= 0) return {0.0, 1.0};
  constexpr double z = 1.959963984540054;
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double denom = 1.0 + z * z / nn;
  const double center = (p + z * z / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn)) / denom;
  // Exact ends: no success gives 0, all successes give 1 (no rounding residue).
  return {successes == 0 ? 0.0 : std::max(0.0, center - half),
          successes == n ? 1.0 : std::min(1.0, center + half)};
}

double percentile_sorted(const std::vector<double>& v, double p) noexcept {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = static_cast<double>(v.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

namespace {

double draw_value(const Distribution& d, const random::Words& w) noexcept {
  const double u = random::uniform(w[0]);
  double v = 0.0;
  switch (d.kind) {
    case DistKind::kUniform:
      v = d.a + (d.b - d.a) * u;
      break;
    case DistKind::kNormal:
      v = d.a + d.b * random::box_muller(u, random::uniform(w[1]))[0];
      break;
    case DistKind::kLognormal:
      v = math::exp(d.a + d.b * random::box_muller(u, random::uniform(w[1]))[0]);
      break;
    case DistKind::kChoice: {
      const auto n = d.choices.size();
      const auto idx = std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
      v = d.choices[idx];
      break;
    }
  }
  if (d.min && v < *d.min) v = *d.min;
  if (d.max && v > *d.max) v = *d.max;
  return v;
}

}  // namespace

std::vector<std::string> drawn_columns(const Campaign& c) {
  std::vector<std::string> out;
  for (const VaryKey& v : c.vary) {
    if (v.is_vector && v.element < 0) {
      for (int j = 0; j < v.size; ++j) out.push_back(fmt::format("{}[{}]", v.path, j));
    } else {
      out.push_back(v.path);
    }
  }
  return out;
}

FlightDraw draw_flight(const Campaign& c, std::int64_t i, SweepPoint p) {
  FlightDraw d = draw_flight(c, i);
  d.sweep = p.sweep;
  d.sweep_index = p.index;
  return d;
}

FlightDraw draw_flight(const Campaign& c, std::int64_t i) {
  FlightDraw d;
  d.flight = i;
  const auto lo = static_cast<std::uint32_t>(static_cast<std::uint64_t>(i) & 0xffffffffu);
  const auto hi = static_cast<std::uint32_t>(static_cast<std::uint64_t>(i) >> 32);
  const random::Words sw = random::philox_counter(c.seed, {lo, hi, path_stream("seed"), 0u});
  d.seed = static_cast<std::uint64_t>(sw[0]) | (static_cast<std::uint64_t>(sw[1]) << 32);
  for (const VaryKey& v : c.vary) {
    const std::uint32_t stream = path_stream(v.path);
    for (int j = 0; j < v.size; ++j) {
      const random::Words w =
          random::philox_counter(c.seed, {lo, hi, stream, static_cast<std::uint32_t>(j)});
      double x = draw_value(v.dist, w);
      if (v.dist.scale) x *= v.base[static_cast<std::size_t>(j)];
      d.values.push_back(x);
    }
  }
  return d;
}

Scenario flight_scenario(const Campaign& c, const FlightDraw& d, const std::string& controller) {
  // Group the drawn values by scenario key; element draws replace one element of the base.
  std::map<std::string, std::vector<double>> full;
  std::map<std::string, bool> vector_key;
  std::size_t at = 0;
  for (const VaryKey& v : c.vary) {
    auto [it, fresh] = full.try_emplace(v.base_path);
    if (fresh) {
      if (v.element >= 0) {
        it->second = v.full_base;
      } else {
        it->second.assign(static_cast<std::size_t>(v.size), 0.0);
      }
    }
    vector_key[v.base_path] = v.is_vector;
    for (int j = 0; j < v.size; ++j) {
      const std::size_t slot =
          v.element >= 0 ? static_cast<std::size_t>(v.element) : static_cast<std::size_t>(j);
      it->second[slot] = d.values[at++];
    }
  }
  std::vector<std::string> sets = c.sets;
  const auto labelled = c.contender_sets.find(controller);
  if (labelled != c.contender_sets.end())
    sets.insert(sets.end(), labelled->second.begin(), labelled->second.end());
  if (const auto it = c.controller_sets.find(controller); it != c.controller_sets.end())
    sets.insert(sets.end(), it->second.begin(), it->second.end());
  for (const auto& [key, vals] : full) {
    if (vector_key[key]) {
      std::string s = key + "=[";
      for (std::size_t j = 0; j < vals.size(); ++j)
        s += fmt::format("{}{}", j ? ", " : "", vals[j]);
      sets.push_back(s + "]");
    } else {
      sets.push_back(fmt::format("{}={}", key, vals[0]));
    }
  }
  // A swept key is never varied, so its place among the sets does not matter.
  const std::vector<std::string> swept = sweep_sets(c, {d.sweep, d.sweep_index});
  sets.insert(sets.end(), swept.begin(), swept.end());
  sets.push_back(fmt::format("seed={}", d.seed));
  if (labelled == c.contender_sets.end()) {
    std::string reason;
    const auto name = study::parse_controller_name(controller, reason);
    for (const std::string& s :
         name ? name->overrides() : std::vector<std::string>{"controller.type=" + controller})
      sets.push_back(s);
  }
  try {
    Scenario sc = parse_scenario(c.base_text, c.base_source, sets);
    sc.name = fmt::format("{}-flight{}-{}", fs::path(c.base).stem().string(), d.flight,
                          labelled == c.contender_sets.end()
                              ? controller
                              : study::ControllerName::controller_file_name(controller));
    if (d.sweep >= 0) sc.name += fmt::format("-sweep{}-{}", d.sweep, d.sweep_index);
    return sc;
  } catch (const InputError& e) {
    if (d.sweep >= 0) {
      const Sweep& s = c.sweeps[static_cast<std::size_t>(d.sweep)];
      throw InputError(
          c.file, e.key(),
          fmt::format("flight {} at {} = {}: a drawn or swept value fails "
                      "validation: {}",
                      d.flight, s.label, sweep_value_text(s, d.sweep_index), e.reason()));
    }
    throw InputError(
        c.file, e.key(),
        fmt::format("flight {}: a drawn value fails validation: {}", d.flight, e.reason()));
  }
}

}  // namespace quadtwist::campaign
