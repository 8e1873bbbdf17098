// quadtwist — which law survives: margins per contender and the verdicts (study/survival.hpp).
#include "quadtwist/study/survival.hpp"

#include <algorithm>
#include <utility>

namespace quadtwist::study {

SurvivalCurve survival_curve(const std::vector<std::int64_t>& flights,
                             const std::vector<std::int64_t>& successes, double target) {
  SurvivalCurve c;
  c.flights = flights;
  c.successes = successes;
  for (std::size_t k = 0; k < flights.size(); ++k) {
    const campaign::Interval w = campaign::wilson_interval(successes[k], flights[k]);
    c.rate.push_back(
        flights[k] > 0 ? static_cast<double>(successes[k]) / static_cast<double>(flights[k]) : 0.0);
    c.low.push_back(w.low);
    c.high.push_back(w.high);
  }
  c.m = campaign::margins(c.low, c.rate, target);
  return c;
}

std::size_t SurvivalTable::criterion(const std::string& name) const {
  return static_cast<std::size_t>(std::find(criteria.begin(), criteria.end(), name) -
                                  criteria.begin());
}

std::size_t SurvivalTable::contender(const std::string& name) const {
  return static_cast<std::size_t>(std::find(contenders.begin(), contenders.end(), name) -
                                  contenders.begin());
}

SurvivalTable survival_table(const campaign::Campaign& c,
                             const std::vector<campaign::FlightRecord>& records,
                             const std::vector<bool>& adaptive) {
  SurvivalTable t;
  t.contenders = c.controllers;
  t.adaptive = adaptive;
  t.adaptive.resize(c.controllers.size(), false);
  t.target = c.target;
  for (const campaign::Criterion& k : c.criteria) t.criteria.push_back(k.name);
  if (t.criteria.empty()) t.criteria.emplace_back("success");
  for (const campaign::Sweep& s : c.sweeps) {
    t.sweeps.push_back(s.label);
    std::vector<std::string> v;
    for (std::size_t k = 0; k < s.values.size(); ++k)
      v.push_back(campaign::sweep_value_text(s, static_cast<int>(k)));
    t.values.push_back(std::move(v));
  }
  const std::size_t nk = t.criteria.size(), ns = t.sweeps.size(), nc = t.contenders.size();
  // n[sweep][contender][value], k[criterion][sweep][contender][value]
  std::vector<std::vector<std::vector<std::int64_t>>> n(ns);
  std::vector<std::vector<std::vector<std::vector<std::int64_t>>>> k(
      nk, std::vector<std::vector<std::vector<std::int64_t>>>(ns));
  for (std::size_t s = 0; s < ns; ++s) {
    n[s].assign(nc, std::vector<std::int64_t>(t.values[s].size(), 0));
    for (std::size_t j = 0; j < nk; ++j) k[j][s] = n[s];
  }
  for (const campaign::FlightRecord& r : records) {
    if (r.sweep < 0 || static_cast<std::size_t>(r.sweep) >= ns) continue;
    const std::size_t ci = t.contender(r.controller);
    if (ci >= nc) continue;
    const auto s = static_cast<std::size_t>(r.sweep);
    const auto v = static_cast<std::size_t>(r.sweep_index);
    if (v >= t.values[s].size()) continue;
    ++n[s][ci][v];
    for (std::size_t j = 0; j < nk; ++j) {
      const bool ok = r.criteria.empty() ? r.success : (j < r.criteria.size() && r.criteria[j]);
      k[j][s][ci][v] += ok ? 1 : 0;
    }
  }
  t.curves.assign(nk, std::vector<std::vector<SurvivalCurve>>(ns));
  for (std::size_t j = 0; j < nk; ++j) {
    for (std::size_t s = 0; s < ns; ++s) {
      for (std::size_t ci = 0; ci < nc; ++ci)
        t.curves[j][s].push_back(survival_curve(n[s][ci], k[j][s][ci], t.target));
    }
  }
  return t;
}

namespace {
std::pair<int, int> reach(const SurvivalCurve& c) { return {c.m.margin, c.m.point_margin}; }
}  // namespace

bool beats(const SurvivalCurve& a, const SurvivalCurve& b) noexcept { return reach(a) > reach(b); }

std::vector<std::size_t> widest(const SurvivalTable& t, std::size_t criterion, std::size_t sweep) {
  std::vector<std::size_t> out;
  const auto& row = t.curves[criterion][sweep];
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (out.empty() || reach(row[i]) > reach(row[out[0]])) {
      out = {i};
    } else if (reach(row[i]) == reach(row[out[0]])) {
      out.push_back(i);
    }
  }
  return out;
}

std::vector<std::size_t> adaptive_winners(const SurvivalTable& t, std::size_t criterion) {
  std::vector<std::size_t> out;
  bool any_fixed = false;
  for (std::size_t f = 0; f < t.contenders.size(); ++f) any_fixed = any_fixed || !t.adaptive[f];
  if (!any_fixed || t.sweeps.empty()) return out;
  for (std::size_t a = 0; a < t.contenders.size(); ++a) {
    if (!t.adaptive[a]) continue;
    bool all = true;
    for (std::size_t s = 0; s < t.sweeps.size() && all; ++s) {
      for (std::size_t f = 0; f < t.contenders.size() && all; ++f) {
        if (!t.adaptive[f]) all = beats(t.at(criterion, s, a), t.at(criterion, s, f));
      }
    }
    if (all) out.push_back(a);
  }
  return out;
}

bool more_robust_than(const SurvivalCurve& law, const SurvivalCurve& smc) noexcept {
  if (law.m.margin < smc.m.margin) return false;
  // Compared at smc's margin, or at the first value when smc has none.
  const auto at = static_cast<std::size_t>(std::max(smc.m.margin, 0));
  if (at >= law.high.size() || at >= smc.low.size()) return false;
  return !(law.high[at] < smc.low[at]);
}

std::string absolute_verdict(std::int64_t successes, std::int64_t flights, double required) {
  const campaign::Interval w = campaign::wilson_interval(successes, flights);
  if (w.low >= required) return "holds";
  if (w.high < required) return "does not hold";
  return "inconclusive";
}

std::string margin_text(const SurvivalTable& t, std::size_t sweep, int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= t.values[sweep].size()) return "none";
  return t.values[sweep][static_cast<std::size_t>(index)];
}

}  // namespace quadtwist::study
