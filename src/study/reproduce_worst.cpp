// quadtwist — `reproduce` section 10, the worst world for each law (study/reproduce_worst.hpp).
#include "quadtwist/study/reproduce_worst.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace quadtwist::study {

namespace {

/// The index of the base value in sweep s (every sweep of the study includes it), or −1.
int base_index(const campaign::Sweep& sw) {
  for (std::size_t k = 0; k < sw.values.size(); ++k) {
    bool all = !sw.scale;
    for (std::size_t j = 0; j < sw.keys.size() && all; ++j) {
      const double v = sw.values[k].size() == 1 ? sw.values[k][0] : sw.values[k][j];
      for (double b : sw.keys[j].base) all = all && b == v;
    }
    if (all) return static_cast<int>(k);
  }
  return -1;
}

/// One searched value of the box: the keys and the range.
struct Axis {
  std::string name;
  std::vector<std::string> keys;
  double lo = 0.0, hi = 0.0, base = 0.0, margin_end = 0.0;
};

}  // namespace

bool WorstContender::holds_alone() const {
  if (!(rho_base >= 0.0)) return false;
  return std::all_of(rho_alone.begin(), rho_alone.end(), [](double r) { return r >= 0.0; });
}

bool WorstContender::falsified() const {
  return searched && run.first_falsification(problem.requirement_index).has_value();
}

WorstContender worst_problem(const ReproduceOptions& o, const SurvivalRuns& r,
                             const SurvivalSectionData& d, std::size_t k) {
  const campaign::Campaign& c = r.plan.campaign;
  WorstContender w;
  w.contender = c.controllers[k];
  // The box: per sweep key, [base, margin]; sweeps of one key (the two mass sweeps) merge.
  std::vector<Axis> axes;
  for (std::size_t s = 0; s < c.sweeps.size(); ++s) {
    const campaign::Sweep& sw = c.sweeps[s];
    const int b = base_index(sw);
    const int m = d.table.at(d.tracks, s, k).m.margin;
    if (b < 0 || m <= b || sw.scale) continue;  // no margin beyond the base: stays at the base
    const double bv = sw.values[static_cast<std::size_t>(b)][0];
    const double mv = sw.values[static_cast<std::size_t>(m)][0];
    std::vector<std::string> keys;
    for (const campaign::VaryKey& vk : sw.keys) keys.push_back(vk.path);
    auto it = std::find_if(axes.begin(), axes.end(), [&](const Axis& a) { return a.keys == keys; });
    if (it == axes.end()) {
      const bool delays = std::all_of(keys.begin(), keys.end(),
                                      [](const std::string& k) { return k.ends_with(".delay"); });
      const std::string name = keys.size() == 1 ? keys[0] : delays ? "sensor_delay" : sw.label;
      axes.push_back({name, keys, std::min(bv, mv), std::max(bv, mv), bv, mv});
    } else {
      it->lo = std::min(it->lo, mv);
      it->hi = std::max(it->hi, mv);
    }
  }
  if (axes.empty()) return w;
  w.searched = true;
  const double t_end = r.plan.campaign.duration;
  const std::string formula = fmt::format(
      "always[{}, {}] (e_p <= 0.05) and always (tilt_deg <= 60)", r.plan.steady_after, t_end);
  YAML::Node root;
  YAML::Node f = root["falsify"];
  f["base"] = c.base;
  if (const auto it = c.contender_sets.find(w.contender); it != c.contender_sets.end()) {
    YAML::Node e;
    e["name"] = w.contender;
    for (const std::string& line : it->second) {
      const auto eq = line.find('=');
      e["set"][line.substr(0, eq)] = YAML::Load(line.substr(eq + 1));
    }
    f["controllers"].push_back(e);
  } else {
    f["controllers"].push_back(w.contender);
  }
  f["requirements"]["tracks"] = formula;
  f["requirement"] = "tracks";
  for (const Axis& a : axes) {
    if (a.keys.size() == 1) {
      f["search"][a.keys[0]].push_back(a.lo);
      f["search"][a.keys[0]].push_back(a.hi);
    } else {
      YAML::Node e;
      for (const std::string& key : a.keys) e["keys"].push_back(key);
      e["range"].push_back(a.lo);
      e["range"].push_back(a.hi);
      f["search"][a.name] = e;
    }
  }
  f["optimizer"]["algorithm"] = "auto";
  f["optimizer"]["max_evaluations"] = o.falsify_budget;
  f["optimizer"]["seed"] = 1;
  f["runs"] = 1;
  f["stop"] = "first";
  YAML::Emitter em;
  em << root;
  // The study's base point (its `set` and the small form's), the start at the origin, seed 1
  // (the campaign's draws of inertia and start are not applied: nominal inertia).
  std::vector<std::string> sets = c.sets;
  sets.emplace_back("initial_state.position=[0, 0, 0]");
  sets.emplace_back("seed=1");
  w.problem = falsify::parse_problem(em.c_str(), "reproduce section 10", sets);
  return w;
}

WorstRuns run_worst(const ReproduceOptions& o, const SurvivalRuns& r, const LogFn& log) {
  WorstRuns out;
  if (r.skipped || o.falsify_budget <= 0) return out;
  out.skipped = false;
  out.budget = o.falsify_budget;
  const SurvivalSectionData d = survival_section_data(r);
  for (std::size_t k = 0; k < r.plan.campaign.controllers.size(); ++k) {
    WorstContender w = worst_problem(o, r, d, k);
    if (w.searched) {
      const falsify::Problem& p = w.problem;
      out.formula = p.formula;
      // The base point and each axis alone at its margin end, the others at the base.
      std::vector<double> base;
      for (const falsify::SearchValue& s : p.search) {
        const double b = s.targets.front().base;
        base.push_back(std::clamp(b, s.lower, s.upper));
      }
      w.rho_base = falsify::evaluate(p, 0, base).rho[p.requirement_index];
      for (std::size_t i = 0; i < p.search.size(); ++i) {
        std::vector<double> x = base;
        const falsify::SearchValue& s = p.search[i];
        // The end away from the base (both ends when the base is inside: the mass).
        for (double end : {s.lower, s.upper}) {
          if (end == base[i]) continue;
          x[i] = end;
          w.rho_alone.push_back(falsify::evaluate(p, 0, x).rho[p.requirement_index]);
        }
      }
      std::vector<falsify::RunRecord> runs = falsify::run_all(p, o.jobs);
      w.run = std::move(runs.front());
      log(fmt::format(
          "reproduce: section 10, {}: {} searched values, {}", w.contender, p.search.size(),
          w.falsified()
              ? fmt::format("falsified at evaluation {}",
                            *w.run.first_falsification(p.requirement_index))
              : fmt::format("not falsified in {} evaluations", w.run.evaluations.size())));
    }
    out.contenders.push_back(std::move(w));
  }
  return out;
}

}  // namespace quadtwist::study
