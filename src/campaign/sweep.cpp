// quadtwist — campaign sweeps and margins (docs/campaigns.md#envelopes): the `sweep` list, the
// --set lines of a sweep point, and a controller's margin along a sweep.
#include <fmt/format.h>

#include <cmath>

#include "../detail/base_leaves.hpp"
#include "internal.hpp"

namespace quadtwist::campaign {

using detail::describe_node;
using detail::Reader;

namespace {

/// One listed value: a number, or (for vector keys) a list with one number per element.
std::vector<double> read_value(const Reader& r, const YAML::Node& n, const std::string& key,
                               const Sweep& s, bool allow_vector) {
  if (n.IsSequence()) {
    if (!allow_vector) r.fail(key, fmt::format("expected a number, got {}", describe_node(n)));
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i)
      v.push_back(r.number(n[i], fmt::format("{}[{}]", key, i)));
    for (const VaryKey& k : s.keys) {
      if (!k.is_vector || k.element >= 0) {
        r.fail(key, fmt::format("a list value needs a vector key, and '{}' is a scalar", k.path));
      }
      if (static_cast<int>(v.size()) != k.size) {
        r.fail(key, fmt::format("'{}' has {} elements, the value {}", k.path, k.size, v.size()));
      }
    }
    return v;
  }
  return {r.number(n, key)};
}

}  // namespace

void parse_sweeps(const Reader& r, const YAML::Node& n,
                  const std::map<std::string, YAML::Node>& leaves, Campaign& c) {
  if (!n.IsSequence() || n.size() == 0) {
    r.fail("campaign.sweep",
           fmt::format("expected a non-empty list of sweeps ({{key: K, values: [...]}}), got {}",
                       describe_node(n)));
  }
  for (std::size_t si = 0; si < n.size(); ++si) {
    const std::string at = fmt::format("campaign.sweep[{}]", si);
    const YAML::Node item = n[si];
    r.check_keys(item, at, {"key", "keys", "values", "grid", "scale"});
    Sweep s;
    std::vector<std::string> paths;
    if (item["key"] && item["keys"]) r.fail(at, "give either key or keys, not both");
    if (auto k = item["key"]) {
      paths.push_back(r.string(k, at + ".key"));
    } else if (auto ks = item["keys"]) {
      if (!ks.IsSequence() || ks.size() == 0) {
        r.fail(at + ".keys",
               fmt::format("expected a non-empty list of keys, got {}", describe_node(ks)));
      }
      for (std::size_t i = 0; i < ks.size(); ++i)
        paths.push_back(r.string(ks[i], fmt::format("{}.keys[{}]", at, i)));
    } else {
      r.fail(at, "missing key (the swept scenario key) or keys (several keys, one value)");
    }
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const std::string key = item["key"] ? at + ".key" : fmt::format("{}.keys[{}]", at, i);
      VaryKey vk = resolve_key(r, paths[i], key, leaves);
      if (vk.base_path == "seed") r.fail(key, "the flights' seeds cannot be swept");
      for (const VaryKey& v : c.vary) {
        if (v.base_path == vk.base_path &&
            (v.element < 0 || vk.element < 0 || v.element == vk.element)) {
          r.fail(key, fmt::format("'{}' is also in campaign.vary: a swept key takes the grid "
                                  "values, it cannot be drawn too",
                                  paths[i]));
        }
      }
      for (const VaryKey& v : s.keys) {
        if (v.base_path == vk.base_path &&
            (v.element < 0 || vk.element < 0 || v.element == vk.element)) {
          r.fail(key, fmt::format("'{}' is listed twice", paths[i]));
        }
      }
      s.keys.push_back(vk);
    }
    for (std::size_t i = 0; i < paths.size(); ++i) s.label += (i ? "+" : "") + paths[i];
    const int forms = (item["values"] ? 1 : 0) + (item["grid"] ? 1 : 0) + (item["scale"] ? 1 : 0);
    if (forms != 1) {
      r.fail(at, forms == 0 ? "missing values (give one of values, grid, scale)"
                            : "give only one of values, grid, scale");
    }
    if (auto g = item["grid"]) {
      const std::string gk = at + ".grid";
      r.check_keys(g, gk, {"from", "to", "steps"});
      for (const char* k : {"from", "to", "steps"}) {
        if (!g[k]) r.fail(gk + "." + k, "missing (a grid is {from: a, to: b, steps: n})");
      }
      const double from = r.number(g["from"], gk + ".from");
      const double to = r.number(g["to"], gk + ".to");
      const std::int64_t steps = r.positive_int(g["steps"], gk + ".steps");
      if (steps < 2) {
        r.fail(gk + ".steps", fmt::format("must be at least 2 (both ends), got {}", steps));
      }
      if (steps > 10000) r.fail(gk + ".steps", "more than 10000 values");
      for (std::int64_t k = 0; k < steps; ++k) {
        // Both ends exact.
        const double x = k == steps - 1 ? to
                                        : from + (to - from) * static_cast<double>(k) /
                                                     static_cast<double>(steps - 1);
        s.values.push_back({x});
      }
    } else {
      const bool scale = static_cast<bool>(item["scale"]);
      const std::string vk = at + (scale ? ".scale" : ".values");
      const YAML::Node vals = scale ? item["scale"] : item["values"];
      if (!vals.IsSequence() || vals.size() == 0) {
        r.fail(vk, fmt::format("expected a non-empty list of values, got {}", describe_node(vals)));
      }
      s.scale = scale;
      for (std::size_t i = 0; i < vals.size(); ++i)
        s.values.push_back(read_value(r, vals[i], fmt::format("{}[{}]", vk, i), s, !scale));
      if (scale) {
        for (const VaryKey& k : s.keys) {
          if (std::isnan(k.base[0])) {
            r.fail(vk, fmt::format("scale needs a base value, and '{}' is null", k.path));
          }
        }
      }
    }
    c.sweeps.push_back(std::move(s));
  }
}

std::vector<SweepPoint> sweep_points(const Campaign& c) {
  if (c.sweeps.empty()) return {SweepPoint{}};
  std::vector<SweepPoint> out;
  for (std::size_t s = 0; s < c.sweeps.size(); ++s) {
    for (std::size_t v = 0; v < c.sweeps[s].values.size(); ++v)
      out.push_back({static_cast<int>(s), static_cast<int>(v)});
  }
  return out;
}

std::vector<std::string> sweep_sets(const Campaign& c, SweepPoint p) {
  if (p.sweep < 0) return {};
  const Sweep& s = c.sweeps[static_cast<std::size_t>(p.sweep)];
  const std::vector<double>& v = s.values[static_cast<std::size_t>(p.index)];
  std::vector<std::string> out;
  for (const VaryKey& k : s.keys) {
    std::vector<double> x(static_cast<std::size_t>(k.size));
    for (std::size_t j = 0; j < x.size(); ++j) {
      x[j] = s.scale ? k.base[j] * v[0] : (v.size() == 1 ? v[0] : v[j]);
    }
    if (!k.is_vector) {
      out.push_back(fmt::format("{}={}", k.base_path, x[0]));
      continue;
    }
    std::vector<double> full = x;
    if (k.element >= 0) {
      full = k.full_base;
      full[static_cast<std::size_t>(k.element)] = x[0];
    }
    std::string line = k.base_path + "=[";
    for (std::size_t j = 0; j < full.size(); ++j)
      line += fmt::format("{}{}", j ? ", " : "", full[j]);
    out.push_back(line + "]");
  }
  return out;
}

std::string sweep_value_text(const Sweep& s, int index) {
  const std::vector<double>& v = s.values[static_cast<std::size_t>(index)];
  if (v.size() == 1) return fmt::format("{}", v[0]);
  return fmt::format("[{}]", fmt::join(v, " "));
}

Margins margins(const std::vector<double>& wilson_low, const std::vector<double>& rate,
                double target) noexcept {
  Margins m;
  for (std::size_t k = 0; k < wilson_low.size(); ++k) {
    if (!(wilson_low[k] >= target)) break;
    m.margin = static_cast<int>(k);
  }
  // The last grid value whose point estimate reaches the target, wherever the curve dips
  // before it (docs/decisions.md).
  for (std::size_t k = 0; k < rate.size(); ++k) {
    if (rate[k] >= target) m.point_margin = static_cast<int>(k);
  }
  return m;
}

}  // namespace quadtwist::campaign
