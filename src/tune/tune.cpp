// quadtwist — the tuning file (docs/tuning.md): the base, contenders, objective, optimizer and
// flight sets, and the scenario a tuned controller flies. Its parameters are read in
// read_parameters.cpp, their values put into scenario keys in parameters.cpp.
#include "quadtwist/tune/tune.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../campaign/contenders.hpp"
#include "../detail/base_file.hpp"
#include "../detail/base_leaves.hpp"
#include "../detail/yaml_reader.hpp"
#include "internal.hpp"
#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/schema.hpp"
#include "quadtwist/metrics/named.hpp"
#include "quadtwist/study/controller_name.hpp"

namespace quadtwist::tune {

namespace fs = std::filesystem;
using detail::describe_node;
using detail::flatten;
using detail::Reader;

namespace {

/// The scenario overrides a law name stands for (names are validated on reading).
std::vector<std::string> controller_sets(const std::string& name) {
  std::string reason;
  const auto n = study::parse_controller_name(name, reason);
  return n ? n->overrides() : std::vector<std::string>{"controller.type=" + name};
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& names) {
  const std::string near = campaign::nearest(word, names);
  return near.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", near);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A campaign over the base: flights, seed, vary, success (docs/campaigns.md draws).
FlightSet make_campaign(const Tuning& t, std::int64_t flights, std::uint64_t seed,
                        const YAML::Node& vary, const YAML::Node& success,
                        const std::string& prefix) {
  YAML::Node root;
  YAML::Node c = root["campaign"];
  c["base"] = t.base;
  c["flights"] = flights;
  c["seed"] = std::to_string(seed);
  // The set's controllers are unused (each tuning flies its own): the base's type.
  c["controllers"].push_back(controller_law(t, t.controller).first);
  if (vary && vary.IsDefined() && !vary.IsNull()) c["vary"] = YAML::Clone(vary);
  if (success && success.IsDefined() && !success.IsNull()) c["success"] = YAML::Clone(success);
  // The tuning file's requirements fly with every flight of the set.
  for (const Requirement& q : parse_scenario(t.base_text, t.base_source, {}).requirements) {
    c["requirements"][q.name] = q.formula;
  }
  YAML::Emitter em;
  em << root;
  FlightSet fs;
  fs.nominal = false;
  try {
    fs.campaign = campaign::parse_campaign(em.c_str(), t.file, t.sets);
    fs.campaign.contender_sets = t.contender_sets;  // labels fly their own lines
  } catch (const InputError& e) {
    std::string key = e.key();
    if (key.starts_with("campaign.")) key = key.substr(9);
    throw InputError(e.file(), prefix + "." + key, e.reason());
  }
  return fs;
}

}  // namespace

/// Controller type and adaptation of a contender over the base (`astsmc:barrier` →
/// astsmc, barrier; a label: what its lines resolve to).
std::pair<std::string, std::string> controller_law(const Tuning& t, const std::string& name) {
  std::vector<std::string> sets = t.sets;
  for (const std::string& s : contender_overrides(t, name)) sets.push_back(s);
  const Scenario sc = parse_scenario(t.base_text, t.base_source, sets);
  return {std::string(to_string(sc.controller.type)),
          std::string(to_string(sc.controller.adaptation))};
}

std::vector<std::string> contender_overrides(const Tuning& t, const std::string& name) {
  if (const auto it = t.contender_sets.find(name); it != t.contender_sets.end()) return it->second;
  return controller_sets(name);
}

Scenario tuned_scenario(const Tuning& t, const ControllerTuning& ct, const std::vector<double>& x) {
  std::vector<std::string> sets = t.sets;
  const bool labelled = t.contender_sets.count(ct.controller) > 0;
  // A label's lines come before the tuned values (they may set a tuned key's start).
  if (labelled) {
    for (const std::string& s : contender_overrides(t, ct.controller)) sets.push_back(s);
  }
  for (const std::string& s : parameter_sets(t, ct, x)) sets.push_back(s);
  if (!labelled) {
    for (const std::string& s : controller_sets(ct.controller)) sets.push_back(s);
  }
  return parse_scenario(t.base_text, t.base_source, sets);
}

Tuning parse_tuning(const std::string& text, const std::string& source,
                    const std::vector<std::string>& sets,
                    const std::vector<std::string>& controllers) {
  Tuning t;
  t.file = source;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source, "",
                     fmt::format("malformed YAML at line {}, column {}: {}", e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  const Reader r(source, {});
  r.check_keys(root, "", {"tune"});
  const YAML::Node tn = root["tune"];
  if (!tn) r.fail("tune", "missing (a tuning file is `tune: {base: …, parameters: …}`)");
  r.check_keys(
      tn, "tune",
      {"base", "set", "controller", "controllers", "parameters", "parameters_for", "objective",
       "evaluate_on", "validate_on", "aggregate", "optimizer", "requirements"});
  // The base scenario (a preset, or a file; a relative path is also looked up beside this file).
  t.base = tn["base"] ? r.string(tn["base"], "tune.base") : std::string("paper");
  {
    const detail::BaseFile b = detail::read_base_file(r, t.base, source, "tune.base");
    t.base_text = detail::with_requirements(r, b.text, tn["requirements"], "tune.requirements");
    t.base_source = b.source;
    t.base = b.base;
  }
  (void)detail::parse_base_with_requirements(t.base_text, t.base_source, {}, tn["requirements"],
                                             source, "tune");
  // docs/campaigns.md#base-overrides: the file's `set` map moves the base, before --set.
  t.file_sets = campaign::override_lines(r, tn["set"], "tune.set", false);
  campaign::check_base_sets(r, t.file_sets, "tune.set", t.base_text, t.base_source);
  t.sets = t.file_sets;
  t.sets.insert(t.sets.end(), sets.begin(), sets.end());
  const Scenario base = parse_scenario(t.base_text, t.base_source, t.sets);
  t.controller = std::string(to_string(base.controller.type));
  for (const Requirement& q : base.requirements) t.requirements.push_back(q.name);
  // docs/tuning.md#contenders: law names or {name: LABEL, set: {controller.KEY: …}}.
  {
    std::vector<campaign::Contender> cs;
    std::vector<std::string> keys;
    if (auto v = tn["controller"]) {
      keys.emplace_back("tune.controller");
      cs.push_back(campaign::read_contender(r, v, keys.back(), t.base_text, t.base_source, t.sets));
      t.controller = cs.back().name;
    }
    if (auto v = tn["controllers"]) {
      if (!v.IsSequence() || v.size() == 0) {
        r.fail("tune.controllers",
               fmt::format("expected a non-empty list of controllers, got {}", describe_node(v)));
      }
      const std::size_t first = cs.size();
      for (std::size_t i = 0; i < v.size(); ++i) {
        keys.push_back(fmt::format("tune.controllers[{}]", i));
        cs.push_back(
            campaign::read_contender(r, v[i], keys.back(), t.base_text, t.base_source, t.sets));
        t.file_controllers.push_back(cs.back().name);
      }
      if (!tn["controller"]) t.controller = t.file_controllers.front();
      // tune.controller may also be listed in tune.controllers (the same entry twice is fine).
      std::vector<campaign::Contender> listed(cs.begin() + static_cast<long>(first), cs.end());
      std::vector<std::string> lkeys(keys.begin() + static_cast<long>(first), keys.end());
      campaign::check_contenders(r, listed, lkeys);
    }
    for (const campaign::Contender& c : cs) {
      if (!c.labelled) continue;
      const auto it = t.contender_sets.find(c.name);
      if (it != t.contender_sets.end() && it->second != c.sets) {
        r.fail("tune.controllers",
               fmt::format("'{}' is given twice with different settings", c.name));
      }
      t.contender_sets[c.name] = c.sets;
    }
  }
  // Objective.
  const std::vector<std::string>& names = metric_names();
  auto metric = [&](const YAML::Node& v, const std::string& key) {
    const std::string m = r.string(v, key);
    if (!is_metric_name(m))
      r.fail(key, fmt::format("unknown metric '{}'{}", m, did_you_mean(m, names)));
    return m;
  };
  if (!tn["objective"]) r.fail("tune.objective", "missing (e.g. {metric: itae_p})");
  if (const YAML::Node o = tn["objective"]; o.IsScalar()) {
    t.objective.metric = metric(o, "tune.objective");
  } else if (o.IsMap() && o["maximize"]) {
    // docs/requirements.md#outputs: {maximize: rho_NAME}.
    r.check_keys(o, "tune.objective", {"maximize"});
    const std::string m = r.string(o["maximize"], "tune.objective.maximize");
    const std::string name = m.starts_with("rho_") ? m.substr(4) : std::string();
    if (std::find(t.requirements.begin(), t.requirements.end(), name) == t.requirements.end()) {
      std::vector<std::string> names;
      for (const std::string& q : t.requirements) names.push_back("rho_" + q);
      r.fail("tune.objective.maximize",
             fmt::format("'{}' is not the robustness of a requirement of the base or this file "
                         "(maximize takes rho_NAME{}){}",
                         m,
                         names.empty() ? std::string("; there are no requirements")
                                       : fmt::format(": {}", fmt::join(names, ", ")),
                         did_you_mean(m, names)));
    }
    t.objective.metric = m;
  } else {
    r.check_keys(o, "tune.objective", {"metric", "plus"});
    if (!o["metric"]) r.fail("tune.objective.metric", "missing (a metric name, e.g. itae_p)");
    t.objective.metric = metric(o["metric"], "tune.objective.metric");
    if (auto pl = o["plus"]; pl && !pl.IsNull()) {
      r.require_map(pl, "tune.objective.plus");
      for (const auto& kv : pl) {
        const std::string key = "tune.objective.plus." + kv.first.Scalar();
        const std::string m = metric(kv.first, key);
        const double w = r.number(kv.second, key);
        if (w < 0.0) r.fail(key, fmt::format("a weight must be >= 0, got {}", w));
        t.objective.plus.emplace_back(m, w);
      }
    }
  }
  if (auto v = tn["aggregate"]) {
    const std::string a = r.string(v, "tune.aggregate");
    if (a == "mean") {
      t.aggregate_by = Aggregate::kMean;
    } else if (a == "p95") {
      t.aggregate_by = Aggregate::kP95;
    } else if (a == "max") {
      t.aggregate_by = Aggregate::kMax;
    } else {
      r.fail("tune.aggregate", fmt::format("unknown aggregate '{}' (allowed: mean, p95, max){}", a,
                                           did_you_mean(a, {"mean", "p95", "max"})));
    }
  }
  // Optimizer.
  if (auto o = tn["optimizer"]) {
    r.check_keys(o, "tune.optimizer", {"algorithm", "max_evaluations", "seed"});
    if (auto v = o["algorithm"]) {
      t.optimizer.algorithm = r.string(v, "tune.optimizer.algorithm");
      const auto& algs = algorithm_names();
      if (std::find(algs.begin(), algs.end(), t.optimizer.algorithm) == algs.end()) {
        r.fail("tune.optimizer.algorithm",
               fmt::format("unknown algorithm '{}' (allowed: {}){}", t.optimizer.algorithm,
                           fmt::join(algs, ", "), did_you_mean(t.optimizer.algorithm, algs)));
      }
    }
    if (auto v = o["max_evaluations"]) {
      t.optimizer.max_evaluations = r.positive_int(v, "tune.optimizer.max_evaluations");
      if (t.optimizer.max_evaluations > 100'000'000) {
        r.fail("tune.optimizer.max_evaluations", "more than 1e8 evaluations");
      }
    }
    if (auto v = o["seed"]) t.optimizer.seed = detail::read_seed(r, v, "tune.optimizer.seed");
  }
  // Evaluation and validation sets.
  YAML::Node eval_vary, eval_success;
  std::int64_t eval_flights = 8;
  std::uint64_t eval_seed = 1;
  if (auto e = tn["evaluate_on"]; e && !(e.IsScalar() && e.Scalar() == "nominal")) {
    if (e.IsScalar()) {
      r.fail("tune.evaluate_on", fmt::format("expected nominal or {{campaign: {{flights, seed, "
                                             "vary}}}}, got {}",
                                             describe_node(e)));
    }
    r.check_keys(e, "tune.evaluate_on", {"campaign"});
    const YAML::Node c = e["campaign"];
    r.check_keys(c, "tune.evaluate_on.campaign", {"flights", "seed", "vary", "success"});
    if (!c["flights"])
      r.fail("tune.evaluate_on.campaign.flights", "missing (the number of flights)");
    eval_flights = r.positive_int(c["flights"], "tune.evaluate_on.campaign.flights");
    if (c["seed"]) eval_seed = detail::read_seed(r, c["seed"], "tune.evaluate_on.campaign.seed");
    if (c["vary"]) eval_vary.reset(c["vary"]);
    if (c["success"]) eval_success.reset(c["success"]);
    t.evaluation = make_campaign(t, eval_flights, eval_seed, eval_vary, eval_success,
                                 "tune.evaluate_on.campaign");
  }
  {
    // Default validation set: as many flights as the evaluation set (8 for nominal), the same
    // vary, and the next campaign seed: other flights than the evaluation's.
    std::int64_t flights = eval_flights;
    std::uint64_t seed = eval_seed + 1;
    YAML::Node vary, success;
    vary.reset(eval_vary);
    success.reset(eval_success);
    if (auto v = tn["validate_on"]) {
      r.check_keys(v, "tune.validate_on", {"flights", "seed", "vary", "success"});
      if (v["flights"]) flights = r.positive_int(v["flights"], "tune.validate_on.flights");
      if (v["seed"]) seed = detail::read_seed(r, v["seed"], "tune.validate_on.seed");
      if (v["vary"]) vary.reset(v["vary"]);
      if (v["success"]) success.reset(v["success"]);
    }
    t.validation = make_campaign(t, flights, seed, vary, success, "tune.validate_on");
  }
  // Parameters, per controller.
  std::map<std::string, YAML::Node> per;
  if (auto pf = tn["parameters_for"]; pf && !pf.IsNull()) {
    r.require_map(pf, "tune.parameters_for");
    for (const auto& kv : pf) {
      const std::string c = kv.first.Scalar();
      std::string reason;
      if (t.contender_sets.count(c) == 0 && !study::parse_controller_name(c, reason))
        r.fail("tune.parameters_for." + c, reason);
      per[c] = kv.second;
    }
  }
  // --controllers, else the file's list, else the file's controller; a label of the file
  // names its contender.
  std::vector<std::string> wanted = !controllers.empty()          ? controllers
                                    : !t.file_controllers.empty() ? t.file_controllers
                                                                  : std::vector{t.controller};
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    const std::string& c = wanted[i];
    if (t.contender_sets.count(c) == 0) (void)study::parse_controller_name(c, "--controllers", c);
    if (std::find(wanted.begin(), wanted.begin() + static_cast<long>(i), c) !=
        wanted.begin() + static_cast<long>(i)) {
      throw InputError("--controllers", c, fmt::format("'{}' is given twice", c));
    }
    ControllerTuning ct;
    ct.controller = c;
    // Parameters resolve against the base flown by this contender (its base values, and the
    // section of its adaptation).
    Context cx_c{r, t, {}};
    {
      std::vector<std::string> csets = t.sets;
      for (const std::string& s : contender_overrides(t, c)) csets.push_back(s);
      flatten(YAML::Load(to_yaml(parse_scenario(t.base_text, t.base_source, csets))), "",
              cx_c.leaves);
    }
    const Context& cx = cx_c;
    if (c == t.controller && tn["parameters"]) {
      ct.parameters = read_parameters(cx, tn["parameters"], "tune.parameters", c);
      ct.parameters_from = "tune.parameters";
    } else if (per.count(c) > 0) {
      const std::string prefix = "tune.parameters_for." + c;
      ct.parameters = read_parameters(cx, per[c], prefix, c);
      ct.parameters_from = prefix;
    } else {
      ct.parameters = builtin_parameters(cx, c);
      ct.parameters_from = "built-in";
    }
    check_overlaps(r, ct.parameters, ct.parameters_from, {&t.evaluation, &t.validation});
    t.tunings.push_back(std::move(ct));
  }
  return t;
}

Tuning load_tuning(const std::string& path, const std::vector<std::string>& sets,
                   const std::vector<std::string>& controllers) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "", "no such tuning file");
  return parse_tuning(read_text(path), path, sets, controllers);
}

}  // namespace quadtwist::tune
