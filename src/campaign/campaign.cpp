// quadtwist — campaign files (docs/campaigns.md): the base and its overrides, flights, seed,
// contenders, the varied keys and their distributions, success criteria, target, sweeps, and
// the manifest that decides the results. Each flight's draws and scenario, and the statistics,
// are in draws.cpp.
#include "quadtwist/campaign/campaign.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "../detail/base_file.hpp"
#include "../detail/base_leaves.hpp"
#include "../detail/yaml_reader.hpp"
#include "contenders.hpp"
#include "internal.hpp"
#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/schema.hpp"
#include "quadtwist/metrics/named.hpp"

namespace quadtwist::campaign {

namespace fs = std::filesystem;
using detail::describe_node;
using detail::flatten;
using detail::numeric;
using detail::Reader;
using nlohmann::json;

namespace {

Distribution read_distribution(const Reader& r, const YAML::Node& n, const std::string& key,
                               bool inner = false) {
  r.require_map(n, key);
  Distribution d;
  int kinds = 0;
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    if (k == "min" || k == "max") continue;
    if (k == "scale" && !inner) {
      d = read_distribution(r, kv.second, key + ".scale", true);
      d.scale = true;
      ++kinds;
      continue;
    }
    const std::string sub = key + "." + k;
    const YAML::Node v = kv.second;
    if (k == "uniform" || k == "normal" || k == "lognormal") {
      if (!v.IsSequence() || v.size() != 2) {
        r.fail(sub, fmt::format("expected two numbers [{}], got {}",
                                k == "uniform" ? "a, b" : "mean, std", describe_node(v)));
      }
      d.a = r.number(v[0], sub + "[0]");
      d.b = r.number(v[1], sub + "[1]");
      if (k == "uniform") {
        d.kind = DistKind::kUniform;
        if (!(d.b > d.a)) {
          r.fail(sub, fmt::format("empty or reversed range [{}, {}]: the upper bound must be "
                                  "greater than the lower",
                                  d.a, d.b));
        }
      } else {
        d.kind = k == "normal" ? DistKind::kNormal : DistKind::kLognormal;
        if (d.b < 0.0) r.fail(sub + "[1]", fmt::format("std must be >= 0, got {}", d.b));
      }
      ++kinds;
    } else if (k == "choice") {
      d.kind = DistKind::kChoice;
      if (!v.IsSequence() || v.size() == 0) {
        r.fail(sub, fmt::format("expected a non-empty list of numbers, got {}", describe_node(v)));
      }
      for (std::size_t i = 0; i < v.size(); ++i) {
        d.choices.push_back(r.number(v[i], fmt::format("{}[{}]", sub, i)));
      }
      ++kinds;
    } else {
      r.fail(sub, fmt::format("unknown distribution '{}' (allowed: uniform, normal, lognormal, "
                              "choice{})",
                              k, inner ? "" : ", scale"));
    }
  }
  if (kinds != 1) {
    r.fail(key, kinds == 0 ? "no distribution (give one of uniform, normal, lognormal, choice, "
                             "scale)"
                           : "more than one distribution");
  }
  if (auto v = n["min"]) d.min = r.number(v, key + ".min");
  if (auto v = n["max"]) d.max = r.number(v, key + ".max");
  if (d.min && d.max && *d.max < *d.min) {
    r.fail(key + ".max", fmt::format("must be >= min ({} < {})", *d.max, *d.min));
  }
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Ordered: the order of `vary` decides the columns of the records, so a reordered file is a
// changed campaign for --resume.
nlohmann::ordered_json to_json(const YAML::Node& n) {
  using json = nlohmann::ordered_json;
  if (n.IsMap()) {
    json j = json::object();
    for (const auto& kv : n) j[kv.first.Scalar()] = to_json(kv.second);
    return j;
  }
  if (n.IsSequence()) {
    json j = json::array();
    for (const auto& e : n) j.push_back(to_json(e));
    return j;
  }
  if (!n.IsDefined() || n.IsNull()) return nullptr;
  return n.Scalar();
}

}  // namespace

VaryKey resolve_key(const Reader& r, const std::string& path, const std::string& key,
                    const std::map<std::string, YAML::Node>& leaves) {
  VaryKey vk;
  vk.path = path;
  vk.base_path = path;
  if (const auto br = detail::element_bracket(path); br != std::string::npos) {
    vk.base_path = path.substr(0, br);
    const std::string idx = path.substr(br + 1);
    if (idx.empty() || idx.back() != ']' ||
        idx.find_first_not_of("0123456789]") != std::string::npos || idx.size() < 2 ||
        idx.size() > 4) {
      r.fail(key, "an element is addressed as KEY[i] with i a small non-negative integer");
    }
    vk.element = std::stoi(idx.substr(0, idx.size() - 1));
  }
  if (vk.base_path == "seed") {
    r.fail(key, "each flight's seed is drawn from campaign.seed; it cannot be varied");
  }
  // docs/campaigns.md: any scalar or vector scenario key (the schema's), its base value from
  // the resolved base scenario.
  const YAML::Node leaf = detail::numeric_leaf(r, vk.base_path, key, leaves);
  const KeyInfo* info = find_key(vk.base_path);
  double x = 0.0;
  if (info->type == KeyType::kVector) {
    vk.is_vector = true;
    std::vector<double> all;
    for (std::size_t i = 0; i < leaf.size(); ++i) {
      if (!numeric(leaf[i], x)) r.fail(key, fmt::format("'{}' is not numeric", vk.base_path));
      all.push_back(x);
    }
    if (vk.element >= 0) {
      if (vk.element >= static_cast<int>(all.size())) {
        r.fail(key, fmt::format("element {} is out of range: '{}' has {} elements", vk.element,
                                vk.base_path, all.size()));
      }
      vk.base = {all[static_cast<std::size_t>(vk.element)]};
      vk.full_base = all;
    } else {
      vk.base = all;
    }
  } else {
    if (vk.element >= 0) r.fail(key, fmt::format("'{}' is not a vector", vk.base_path));
    if (leaf.IsNull()) {
      vk.base = {std::numeric_limits<double>::quiet_NaN()};
    } else if (numeric(leaf, x)) {
      vk.base = {x};
    } else {
      r.fail(key, fmt::format("'{}' is not numeric (it is {})", vk.base_path, describe_node(leaf)));
    }
  }
  vk.size = static_cast<int>(vk.base.size());
  return vk;
}

Campaign parse_campaign(const std::string& text, const std::string& source,
                        const std::vector<std::string>& sets, bool validate_flights) {
  Campaign c;
  c.file = source;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source, "",
                     fmt::format("malformed YAML at line {}, column {}: {}", e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  const Reader r(source, {});
  r.check_keys(root, "", {"campaign"});
  const YAML::Node cn = root["campaign"];
  if (!cn) r.fail("campaign", "missing (a campaign file is `campaign: {base: …, flights: …}`)");
  r.check_keys(cn, "campaign",
               {"base", "set", "flights", "seed", "controllers", "vary", "success", "target",
                "sweep", "requirements"});
  // The base scenario.
  c.base = cn["base"] ? r.string(cn["base"], "campaign.base") : std::string("paper");
  {
    const detail::BaseFile b = detail::read_base_file(r, c.base, source, "campaign.base");
    c.base_text = detail::with_requirements(r, b.text, cn["requirements"], "campaign.requirements");
    c.base_source = b.source;
  }
  (void)detail::parse_base_with_requirements(c.base_text, c.base_source, {}, cn["requirements"],
                                             source, "campaign");
  // docs/campaigns.md#base-overrides: the file's `set` map moves the base, before --set.
  c.file_sets = override_lines(r, cn["set"], "campaign.set", false);
  check_base_sets(r, c.file_sets, "campaign.set", c.base_text, c.base_source);
  c.sets = c.file_sets;
  c.sets.insert(c.sets.end(), sets.begin(), sets.end());
  const Scenario base = parse_scenario(c.base_text, c.base_source, c.sets);
  c.base_resolved = to_yaml(base);
  c.duration = base.duration;
  for (const Requirement& q : base.requirements) c.requirements.push_back(q.name);
  // Flights, seed, controllers.
  if (!cn["flights"]) r.fail("campaign.flights", "missing (the number of flights)");
  c.flights = r.positive_int(cn["flights"], "campaign.flights");
  if (c.flights > 1'000'000'000) r.fail("campaign.flights", "more than 1e9 flights");
  if (auto v = cn["seed"]) {
    // The same rule as a scenario's seed: digits only, up to 2^64 − 1.
    const std::string s = v.IsScalar() ? v.Scalar() : std::string();
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 20) {
      r.fail("campaign.seed",
             fmt::format("must be a non-negative integer, got {}", describe_node(v)));
    }
    try {
      c.seed = std::stoull(s);
    } catch (const std::exception&) {
      r.fail("campaign.seed", fmt::format("must be at most 2^64 - 1, got {}", s));
    }
  }
  if (auto v = cn["controllers"]) {
    if (!v.IsSequence() || v.size() == 0) {
      r.fail("campaign.controllers",
             fmt::format("expected a non-empty list of controllers, got {}", describe_node(v)));
    }
    // docs/campaigns.md#contenders: a law name or {name: LABEL, set: {controller.KEY: …}}.
    std::vector<Contender> cs;
    std::vector<std::string> keys;
    for (std::size_t i = 0; i < v.size(); ++i) {
      keys.push_back(fmt::format("campaign.controllers[{}]", i));
      cs.push_back(read_contender(r, v[i], keys.back(), c.base_text, c.base_source, c.sets));
    }
    check_contenders(r, cs, keys);
    for (const Contender& ct : cs) {
      c.controllers.push_back(ct.name);
      if (ct.labelled) c.contender_sets[ct.name] = ct.sets;
    }
  } else {
    c.controllers = {std::string(to_string(base.controller.type))};
  }
  // Varied keys.
  std::map<std::string, YAML::Node> leaves;
  flatten(YAML::Load(c.base_resolved), "", leaves);
  if (auto v = cn["vary"]; v && !v.IsNull()) {
    r.require_map(v, "campaign.vary");
    std::map<std::string, std::vector<int>> used;  // base path → elements (−1 = all)
    for (const auto& kv : v) {
      const std::string path = kv.first.Scalar();
      const std::string key = "campaign.vary." + path;
      VaryKey vk = resolve_key(r, path, key, leaves);
      vk.dist = read_distribution(r, kv.second, key);
      if (vk.dist.scale && std::isnan(vk.base[0])) {
        r.fail(key, fmt::format("scale needs a base value, and '{}' is null", vk.base_path));
      }
      auto& el = used[vk.base_path];
      for (int e : el) {
        if (e == -1 || vk.element == -1 || e == vk.element) {
          r.fail(key, fmt::format("'{}' is varied twice", vk.base_path));
        }
      }
      el.push_back(vk.element);
      c.vary.push_back(vk);
    }
  }
  if (auto v = cn["success"]; v && !v.IsNull()) {
    r.require_map(v, "campaign.success");
    // docs/requirements.md#outputs: `requirement: NAME` (or a list) among the bounds.
    auto requirement_names = [&](const YAML::Node& n, const std::string& key) {
      std::vector<std::string> out;
      const auto one = [&](const YAML::Node& e, const std::string& k) {
        const std::string q = r.string(e, k);
        if (std::find(c.requirements.begin(), c.requirements.end(), q) == c.requirements.end()) {
          const std::string near = nearest(q, c.requirements);
          r.fail(k, fmt::format(
                        "no requirement '{}' in the base or this file{}{}", q,
                        c.requirements.empty()
                            ? std::string(" (there are none: add `requirements: {NAME: "
                                          "formula}`)")
                            : fmt::format(" (they are: {})", fmt::join(c.requirements, ", ")),
                        near.empty() ? std::string() : fmt::format("; did you mean '{}'?", near)));
        }
        out.push_back(q);
      };
      if (n.IsSequence()) {
        if (n.size() == 0) r.fail(key, "an empty list of requirements");
        for (std::size_t i = 0; i < n.size(); ++i) one(n[i], fmt::format("{}[{}]", key, i));
      } else {
        one(n, key);
      }
      return out;
    };
    std::vector<std::string> reqs;  // the requirements of the criterion `bounds` last read
    auto bounds = [&](const YAML::Node& m, const std::string& at) {
      std::vector<std::pair<std::string, double>> out;
      reqs.clear();
      for (const auto& kv : m) {
        const std::string name = kv.first.Scalar();
        const std::string key = at + "." + name;
        if (name == "requirement") {
          reqs = requirement_names(kv.second, key);
          continue;
        }
        if (kv.second.IsMap()) {
          r.fail(key,
                 "mixes named criteria (maps) and metric bounds: give either "
                 "{metric: bound, ...} or {NAME: {metric: bound, ...}, ...}");
        }
        if (!is_metric_name(name)) {
          const std::string near = nearest(name, metric_names());
          r.fail(key, fmt::format("unknown metric '{}'{}", name,
                                  near.empty() ? std::string()
                                               : fmt::format(" (did you mean '{}'?)", near)));
        }
        out.emplace_back(name, r.number(kv.second, key));
      }
      return out;
    };
    // docs/campaigns.md#envelopes: a map whose values are maps names several criteria.
    bool any_map = false, any_other = false;
    for (const auto& kv : v) (kv.second.IsMap() ? any_map : any_other) = true;
    if (any_map && any_other) {
      for (const auto& kv : v) {
        if (!kv.second.IsMap()) {
          r.fail("campaign.success." + kv.first.Scalar(),
                 "mixes named criteria (maps) and metric bounds: give either {metric: bound, "
                 "...} or {NAME: {metric: bound, ...}, ...}");
        }
      }
    }
    if (any_map) {
      for (const auto& kv : v) {
        const std::string name = kv.first.Scalar();
        if (name.empty() ||
            name.find_first_not_of("abcdefghijklmnopqrstuvwxyz"
                                   "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos) {
          r.fail("campaign.success." + name,
                 "a criterion name is letters, digits, '_' and '-' (it names a column)");
        }
        auto b = bounds(kv.second, "campaign.success." + name);
        c.criteria.push_back({name, std::move(b), reqs});
      }
      c.success = c.criteria.front().bounds;
      c.success_requirements = c.criteria.front().requirements;
    } else {
      c.success = bounds(v, "campaign.success");
      c.success_requirements = reqs;
    }
  }
  if (auto v = cn["target"]) {
    c.target = r.number(v, "campaign.target");
    if (!(c.target > 0.0 && c.target < 1.0)) {
      r.fail("campaign.target", fmt::format("must be in (0, 1), got {}", c.target));
    }
  }
  if (auto v = cn["sweep"]) parse_sweeps(r, v, leaves, c);
  // The manifest: what decides the results.
  nlohmann::ordered_json man;
  man["base"] = c.base;
  man["base_scenario"] = c.base_resolved;
  man["sets"] = sets;
  // Only when given: campaigns without them keep the manifest they had.
  if (!c.file_sets.empty()) man["set"] = c.file_sets;
  man["flights"] = c.flights;
  man["seed"] = std::to_string(c.seed);
  man["controllers"] = c.controllers;
  if (!c.contender_sets.empty()) {
    nlohmann::ordered_json cj = nlohmann::ordered_json::object();
    for (const std::string& name : c.controllers) {
      if (const auto it = c.contender_sets.find(name); it != c.contender_sets.end())
        cj[name] = it->second;
    }
    man["contender_sets"] = cj;
  }
  man["vary"] = cn["vary"] ? to_json(cn["vary"]) : nlohmann::ordered_json::object();
  man["success"] = cn["success"] ? to_json(cn["success"]) : nlohmann::ordered_json::object();
  // Only when given: a campaign without them keeps the manifest (and summary.json) it had.
  if (cn["target"]) man["target"] = c.target;
  if (cn["sweep"]) man["sweep"] = to_json(cn["sweep"]);
  c.manifest = man.dump();
  if (validate_flights) {
    for (const SweepPoint p : sweep_points(c)) {
      for (std::int64_t i = 0; i < c.flights; ++i)
        (void)flight_scenario(c, draw_flight(c, i, p), c.controllers[0]);
    }
  }
  return c;
}

Campaign load_campaign(const std::string& path, const std::vector<std::string>& sets) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "", "no such campaign file");
  return parse_campaign(read_text(path), path, sets);
}

}  // namespace quadtwist::campaign
