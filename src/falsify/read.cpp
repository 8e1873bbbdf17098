// quadtwist — the falsification file (docs/falsify.md#the-file): the base and its overrides, the
// contenders, the requirements, the box of searched values and the search settings, every
// value checked before any flight starts.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../campaign/contenders.hpp"
#include "../detail/base_file.hpp"
#include "../detail/base_leaves.hpp"
#include "../detail/yaml_reader.hpp"
#include "../tune/internal.hpp"
#include "quadtwist/falsify/falsify.hpp"
#include "quadtwist/io/schema.hpp"

namespace quadtwist::falsify {

namespace fs = std::filesystem;
using detail::describe_node;
using detail::Reader;

namespace {

/// Keys a --set line of `lines` sets (the text before '=').
bool sets_key(const std::vector<std::string>& lines, const std::string& key) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) {
    const auto eq = l.find('=');
    return eq != std::string::npos && l.substr(0, eq) == key;
  });
}

void read_range(const Reader& r, const YAML::Node& v, const std::string& key, SearchValue& s) {
  if (!v.IsSequence() || v.size() != 2) {
    r.fail(key, fmt::format("expected the range [low, high], got {}", describe_node(v)));
  }
  s.lower = r.number(v[0], key + "[0]");
  s.upper = r.number(v[1], key + "[1]");
  if (!(s.lower < s.upper)) {
    r.fail(key, fmt::format("low must be less than high, got [{}, {}]", s.lower, s.upper));
  }
}

}  // namespace

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> k = {"auto",       "random", "lhs",     "bobyqa",
                                             "neldermead", "cobyla", "sbplx",   "crs2",
                                             "isres",      "esch",   "direct_l"};
  return k;
}

Problem parse_problem(const std::string& text, const std::string& source,
                      const std::vector<std::string>& sets) {
  Problem p;
  p.file = source;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source, "",
                     fmt::format("malformed YAML at line {}, column {}: {}", e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  const Reader r(source, {});
  r.check_keys(root, "", {"falsify"});
  const YAML::Node fn = root["falsify"];
  if (!fn) r.fail("falsify", "missing (a falsification file is `falsify: {base: …, search: …}`)");
  r.check_keys(fn, "falsify",
               {"base", "set", "controllers", "requirements", "requirement", "search", "optimizer",
                "runs", "stop"});
  tune::Tuning& t = p.base;
  t.file = source;
  t.base = fn["base"] ? r.string(fn["base"], "falsify.base") : std::string("paper");
  {
    const detail::BaseFile b = detail::read_base_file(r, t.base, source, "falsify.base");
    t.base_text = detail::with_requirements(r, b.text, fn["requirements"], "falsify.requirements");
    t.base_source = b.source;
    t.base = b.base;
  }
  const auto parse_base = [&](const std::vector<std::string>& lines) {
    return detail::parse_base_with_requirements(t.base_text, t.base_source, lines,
                                                fn["requirements"], source, "falsify");
  };
  (void)parse_base({});
  t.file_sets = campaign::override_lines(r, fn["set"], "falsify.set", false);
  campaign::check_base_sets(r, t.file_sets, "falsify.set", t.base_text, t.base_source);
  t.sets = t.file_sets;
  t.sets.insert(t.sets.end(), sets.begin(), sets.end());
  const Scenario base = parse_base(t.sets);
  p.sample_time = base.sample_time;
  // Contenders: law names or {name: LABEL, set: {...}}; default the base's controller.
  if (auto v = fn["controllers"]) {
    if (!v.IsSequence() || v.size() == 0) {
      r.fail("falsify.controllers",
             fmt::format("expected a non-empty list of controllers, got {}", describe_node(v)));
    }
    std::vector<campaign::Contender> cs;
    std::vector<std::string> keys;
    for (std::size_t i = 0; i < v.size(); ++i) {
      keys.push_back(fmt::format("falsify.controllers[{}]", i));
      cs.push_back(
          campaign::read_contender(r, v[i], keys.back(), t.base_text, t.base_source, t.sets));
      p.controllers.push_back(cs.back().name);
      if (cs.back().labelled) t.contender_sets[cs.back().name] = cs.back().sets;
    }
    campaign::check_contenders(r, cs, keys);
  } else {
    p.controllers.emplace_back(to_string(base.controller.type));
  }
  t.controller = p.controllers.front();
  // The requirements and the one minimized.
  for (const Requirement& q : base.requirements) p.requirement_names.push_back(q.name);
  if (auto v = fn["requirement"]) {
    p.requirement = r.string(v, "falsify.requirement");
  } else if (p.requirement_names.size() == 1) {
    p.requirement = p.requirement_names.front();
  } else {
    r.fail("falsify.requirement",
           p.requirement_names.empty()
               ? std::string("missing, and the base has no requirements (give "
                             "`requirements: {NAME: formula}` and `requirement: NAME`)")
               : fmt::format("missing: which requirement to falsify ({})",
                             fmt::join(p.requirement_names, ", ")));
  }
  const auto it = std::find(p.requirement_names.begin(), p.requirement_names.end(), p.requirement);
  if (it == p.requirement_names.end()) {
    const std::string near = campaign::nearest(p.requirement, p.requirement_names);
    r.fail("falsify.requirement",
           fmt::format("no requirement '{}' in this file or the base{}{}", p.requirement,
                       p.requirement_names.empty()
                           ? std::string(" (it has none)")
                           : fmt::format(" (they are: {})", fmt::join(p.requirement_names, ", ")),
                       near.empty() ? std::string() : fmt::format("; did you mean '{}'?", near)));
  }
  p.requirement_index = static_cast<std::size_t>(it - p.requirement_names.begin());
  p.formula = base.requirements[p.requirement_index].formula;
  // Settings.
  if (auto o = fn["optimizer"]) {
    r.check_keys(o, "falsify.optimizer", {"algorithm", "max_evaluations", "seed"});
    if (auto v = o["algorithm"]) {
      p.algorithm = r.string(v, "falsify.optimizer.algorithm");
      const auto& algs = algorithm_names();
      if (std::find(algs.begin(), algs.end(), p.algorithm) == algs.end()) {
        const std::string near = campaign::nearest(p.algorithm, algs);
        r.fail("falsify.optimizer.algorithm",
               fmt::format(
                   "unknown algorithm '{}' (allowed: {}){}", p.algorithm, fmt::join(algs, ", "),
                   near.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", near)));
      }
    }
    if (auto v = o["max_evaluations"]) {
      p.max_evaluations = r.positive_int(v, "falsify.optimizer.max_evaluations");
      if (p.max_evaluations > 10'000'000) {
        r.fail("falsify.optimizer.max_evaluations", "more than 1e7 evaluations");
      }
    }
    if (auto v = o["seed"]) p.seed = detail::read_seed(r, v, "falsify.optimizer.seed");
  }
  if (auto v = fn["runs"]) {
    p.runs = r.positive_int(v, "falsify.runs");
    if (p.runs > 100'000) r.fail("falsify.runs", "more than 100000 runs");
  }
  if (auto v = fn["stop"]) {
    const std::string s = r.string(v, "falsify.stop");
    if (s != "first" && s != "worst") {
      r.fail("falsify.stop", fmt::format("expected first or worst, got '{}'", s));
    }
    p.stop_first = s == "first";
  }
  // The box, resolved against the base as the first contender flies it.
  const YAML::Node sn = fn["search"];
  if (!sn) r.fail("falsify.search", "missing (the box: `KEY: [low, high]` per searched value)");
  r.require_map(sn, "falsify.search");
  if (sn.size() == 0) r.fail("falsify.search", "empty (give at least one `KEY: [low, high]`)");
  std::map<std::string, YAML::Node> leaves;
  {
    std::vector<std::string> csets = t.sets;
    for (const std::string& s : tune::contender_overrides(t, p.controllers.front())) {
      csets.push_back(s);
    }
    detail::flatten(YAML::Load(to_yaml(parse_scenario(t.base_text, t.base_source, csets))), "",
                    leaves);
  }
  std::vector<tune::Parameter> all;
  for (const auto& kv : sn) {
    SearchValue s;
    s.name = kv.first.Scalar();
    const std::string key = "falsify.search." + s.name;
    if (s.name == "wind.profile") {
      // An input signal: 3 values per knot, each in [low_j, high_j] of its component.
      r.require_map(kv.second, key);
      r.check_keys(kv.second, key, {"times", "low", "high"});
      if (sets_key(t.file_sets, "wind.profile")) {
        r.fail(key, "'wind.profile' is both searched and set in falsify.set");
      }
      const YAML::Node ts = kv.second["times"];
      if (!ts || !ts.IsSequence() || ts.size() == 0) {
        r.fail(key + ".times", "expected a non-empty list of times [s]");
      }
      for (std::size_t i = 0; i < ts.size(); ++i) {
        const double v = r.number(ts[i], fmt::format("{}.times[{}]", key, i));
        if (i > 0 && !(v > p.profile_times.back())) {
          r.fail(fmt::format("{}.times[{}]", key, i),
                 fmt::format("the times must increase strictly, got {} after {}", v,
                             p.profile_times.back()));
        }
        p.profile_times.push_back(v);
      }
      double lo[3], hi[3];
      for (const auto& [which, arr] : {std::pair{"low", lo}, std::pair{"high", hi}}) {
        const YAML::Node b = kv.second[which];
        const std::string bkey = fmt::format("{}.{}", key, which);
        if (!b || !b.IsSequence() || b.size() != 3) {
          r.fail(bkey, "expected [wx, wy, wz] in m/s, one bound per component");
        }
        for (std::size_t j = 0; j < 3; ++j) arr[j] = r.number(b[j], fmt::format("{}[{}]", bkey, j));
      }
      for (std::size_t j = 0; j < 3; ++j) {
        if (!(lo[j] < hi[j])) {
          r.fail(key, fmt::format("low must be less than high in every component, got [{}, {}] "
                                  "for component {}",
                                  lo[j], hi[j], j));
        }
      }
      for (std::size_t i = 0; i < p.profile_times.size(); ++i) {
        for (int j = 0; j < 3; ++j) {
          SearchValue e;
          e.name = fmt::format("wind.profile.values[{}][{}]", i, j);
          e.lower = lo[j];
          e.upper = hi[j];
          e.knot = static_cast<int>(i);
          e.component = j;
          p.search.push_back(std::move(e));
        }
      }
      continue;
    }
    std::vector<std::string> paths;
    if (kv.second.IsMap()) {
      r.check_keys(kv.second, key, {"keys", "range"});
      const YAML::Node ks = kv.second["keys"];
      if (!ks || !ks.IsSequence() || ks.size() == 0) {
        r.fail(key + ".keys", "expected a non-empty list of scenario keys that take the value");
      }
      for (std::size_t i = 0; i < ks.size(); ++i) {
        paths.push_back(r.string(ks[i], fmt::format("{}.keys[{}]", key, i)));
      }
      if (!kv.second["range"]) r.fail(key + ".range", "missing (the range [low, high])");
      read_range(r, kv.second["range"], key + ".range", s);
    } else {
      paths.push_back(s.name);
      read_range(r, kv.second, key, s);
    }
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const std::string pkey =
          paths.size() == 1 && !kv.second.IsMap() ? key : fmt::format("{}.keys[{}]", key, i);
      tune::Parameter par = tune::resolve_parameter(r, paths[i], pkey, leaves);
      const KeyInfo* info = find_key(par.key);
      if (info != nullptr && (info->type == KeyType::kInteger || info->type == KeyType::kSeed)) {
        r.fail(pkey, fmt::format("'{}' is an integer key: it cannot be searched", par.key));
      }
      if (sets_key(t.file_sets, par.key)) {
        r.fail(pkey, fmt::format("'{}' is both searched and set in falsify.set", par.key));
      }
      if (info != nullptr && info->rule.find("multiple of Ts") != std::string_view::npos) {
        s.whole_samples = true;
      }
      par.lower = s.lower;
      par.upper = s.upper;
      s.targets.push_back(par);
      all.push_back(par);
    }
    p.search.push_back(std::move(s));
  }
  tune::check_overlaps(r, all, "falsify.search", {});
  // Each bound, with every other value at the base, passes the scenario's validation for
  // every contender.
  for (std::size_t c = 0; c < p.controllers.size(); ++c) {
    for (std::size_t i = 0; i < p.search.size(); ++i) {
      const SearchValue& s = p.search[i];
      for (const auto& [which, y] : {std::pair{"low", 0.0}, std::pair{"high", 1.0}}) {
        std::vector<double> yy(p.search.size(), 0.5);
        yy[i] = y;
        std::vector<double> x = flown_values(p, yy);
        // The others at their base value (the base's element, clamped into the box).
        for (std::size_t k = 0; k < p.search.size(); ++k) {
          if (k == i) continue;
          const double b = p.search[k].targets.empty() ? 0.0 : p.search[k].targets.front().base;
          if (std::isfinite(b)) x[k] = std::clamp(b, p.search[k].lower, p.search[k].upper);
        }
        try {
          (void)point_scenario(p, c, x);
        } catch (const InputError& e) {
          r.fail("falsify.search." + s.name,
                 fmt::format("the {} bound {} is outside the valid range{}: {}: {}", which, x[i],
                             p.controllers.size() > 1
                                 ? fmt::format(" (controller {})", p.controllers[c])
                                 : std::string(),
                             e.key(), e.reason()));
        }
      }
    }
  }
  // The manifest: what decides the results.
  nlohmann::json m;
  m["file"] = text;
  m["sets"] = sets;
  m["base"] = to_yaml(base);
  m["algorithm"] = p.algorithm;
  m["max_evaluations"] = p.max_evaluations;
  m["seed"] = std::to_string(p.seed);
  m["runs"] = p.runs;
  m["stop"] = p.stop_first ? "first" : "worst";
  p.manifest = m.dump();
  return p;
}

Problem load_problem(const std::string& path, const std::vector<std::string>& sets) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "", "no such falsification file");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_problem(ss.str(), path, sets);
}

std::vector<double> flown_values(const Problem& p, const std::vector<double>& y) {
  std::vector<double> x(p.search.size());
  for (std::size_t i = 0; i < p.search.size(); ++i) {
    const SearchValue& s = p.search[i];
    const double u = std::clamp(y[i], 0.0, 1.0);
    double v = u >= 1.0 ? s.upper : s.lower + u * (s.upper - s.lower);
    if (s.whole_samples && p.sample_time > 0.0) {
      // n samples: n/(1/Ts) when 1/Ts is a whole number (0.013, not 13·0.001 =
      // 0.013000000000000001).
      const double n = std::round(v / p.sample_time), rate = 1.0 / p.sample_time;
      v = std::abs(rate - std::round(rate)) < 1e-9 * rate ? n / std::round(rate)
                                                          : n * p.sample_time;
    }
    x[i] = v;
  }
  return x;
}

Scenario point_scenario(const Problem& p, std::size_t c, const std::vector<double>& x) {
  tune::ControllerTuning ct;
  ct.controller = p.controllers[c];
  std::vector<double> xe;
  std::vector<Vec3> profile(p.profile_times.size(), Vec3::Zero());
  for (std::size_t i = 0; i < p.search.size(); ++i) {
    const SearchValue& s = p.search[i];
    if (s.knot >= 0) profile[static_cast<std::size_t>(s.knot)][s.component] = x[i];
    for (const tune::Parameter& t : s.targets) {
      ct.parameters.push_back(t);
      xe.push_back(x[i]);
    }
  }
  if (p.profile_times.empty()) return tune::tuned_scenario(p.base, ct, xe);
  // The searched profile, after the base's sets (docs/falsify.md#an-input-signal).
  std::string line = "wind.profile={times: [";
  for (std::size_t i = 0; i < p.profile_times.size(); ++i) {
    line += fmt::format("{}{}", i ? ", " : "", p.profile_times[i]);
  }
  line += "], values: [";
  for (std::size_t i = 0; i < profile.size(); ++i) {
    line +=
        fmt::format("{}[{}, {}, {}]", i ? ", " : "", profile[i][0], profile[i][1], profile[i][2]);
  }
  line += "]}";
  tune::Tuning t = p.base;
  t.sets.push_back(line);
  return tune::tuned_scenario(t, ct, xe);
}

}  // namespace quadtwist::falsify
