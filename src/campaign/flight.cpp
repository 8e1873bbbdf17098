#include "quadtwist/campaign/flight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "quadtwist/batch/lanes.hpp"
#include "quadtwist/metrics/named.hpp"
#include "quadtwist/requirements/robustness_json.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist::campaign {

namespace {
using nlohmann::json;

json num_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double from_json(const json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}
}  // namespace

std::string record_json(const FlightRecord& r) {
  json j;
  j["flight"] = r.flight;
  if (r.sweep >= 0) j["sweep"] = {r.sweep, r.sweep_index};  // only with sweeps
  j["controller"] = r.controller;
  j["seed"] = std::to_string(r.seed);
  j["values"] = r.values;
  j["status"] = r.ok ? "ok" : "diverged";
  j["diverged_at"] = r.ok ? json(nullptr) : json(r.diverged_at);
  j["reason"] = r.reason;
  json m = json::array();
  for (double v : r.metrics) m.push_back(num_or_null(v));
  j["metrics"] = m;
  j["lambda1_final"] = r.lambda1_final ? json(*r.lambda1_final) : json(nullptr);
  j["lambda1_max"] = r.lambda1_max ? json(*r.lambda1_max) : json(nullptr);
  if (!r.rho.empty()) {  // only with requirements: other campaigns keep their records
    json q = json::array();
    for (double v : r.rho) q.push_back(requirements::robustness_json<json>(v));  // exact either way
    j["rho"] = q;
  }
  j["success"] = r.success;
  if (!r.criteria.empty()) j["criteria"] = r.criteria;  // only with named criteria
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

bool parse_record(const std::string& line, FlightRecord& r) {
  try {
    const json j = json::parse(line);
    r.flight = j.at("flight").get<std::int64_t>();
    r.sweep = r.sweep_index = -1;
    if (j.contains("sweep")) {
      r.sweep = j["sweep"].at(0).get<int>();
      r.sweep_index = j["sweep"].at(1).get<int>();
    }
    r.controller = j.at("controller").get<std::string>();
    r.seed = std::stoull(j.at("seed").get<std::string>());
    r.values = j.at("values").get<std::vector<double>>();
    r.ok = j.at("status") == "ok";
    r.diverged_at = r.ok ? 0.0 : j.at("diverged_at").get<double>();
    r.reason = j.at("reason").get<std::string>();
    r.metrics.clear();
    for (const json& v : j.at("metrics")) r.metrics.push_back(from_json(v));
    if (!j.at("lambda1_final").is_null()) {
      r.lambda1_final = j["lambda1_final"].get<std::vector<double>>();
      r.lambda1_max = j["lambda1_max"].get<std::vector<double>>();
    } else {
      r.lambda1_final.reset();
      r.lambda1_max.reset();
    }
    r.rho.clear();
    if (j.contains("rho")) {
      for (const json& v : j["rho"]) r.rho.push_back(requirements::robustness_from_json(v));
    }
    r.success = j.at("success").get<bool>();
    r.criteria.clear();
    if (j.contains("criteria")) r.criteria = j["criteria"].get<std::vector<bool>>();
    return r.metrics.size() == metric_names().size();
  } catch (const std::exception&) {
    return false;
  }
}

namespace {

/// The record of draw d flown with `controller` as the scenario sc, with result r.
FlightRecord record_of(const Campaign& c, const FlightDraw& d, const std::string& controller,
                       const Scenario& sc, const RunResult& r) {
  FlightRecord rec;
  rec.flight = d.flight;
  rec.sweep = d.sweep;
  rec.sweep_index = d.sweep_index;
  rec.controller = controller;
  rec.seed = d.seed;
  rec.values = d.values;
  rec.ok = r.status == RunStatus::kOk;
  rec.diverged_at = r.diverged_at;
  rec.reason = r.reason;
  for (const std::string& m : metric_names())
    rec.metrics.push_back(metric_value(r, m, sc.duration));
  if (r.has_gains) {
    rec.lambda1_final =
        std::vector<double>(r.metrics.lambda1_final.data(), r.metrics.lambda1_final.data() + 6);
    rec.lambda1_max =
        std::vector<double>(r.metrics.lambda1_max.data(), r.metrics.lambda1_max.data() + 6);
  }
  for (const std::string& name : c.requirements) {
    double rho = std::numeric_limits<double>::quiet_NaN();
    for (const RequirementResult& q : r.requirements) {
      if (q.name == name) rho = q.robustness;
    }
    rec.rho.push_back(rho);
  }
  // A requirement holds when ρ ≥ 0 and the flight did not diverge (docs/requirements.md).
  auto holds = [&](const std::string& name) {
    const auto it = std::find(c.requirements.begin(), c.requirements.end(), name);
    return rec.ok && it != c.requirements.end() &&
           rec.rho[static_cast<std::size_t>(it - c.requirements.begin())] >= 0.0;
  };
  auto passes = [&](const std::vector<std::pair<std::string, double>>& bounds,
                    const std::vector<std::string>& requirements) {
    bool ok = rec.ok;
    for (const auto& [m, bound] : bounds) {
      if (!(metric_value(r, m, sc.duration) <= bound)) ok = false;
    }
    for (const std::string& q : requirements) ok = ok && holds(q);
    return ok;
  };
  rec.success = passes(c.success, c.success_requirements);
  for (const Criterion& k : c.criteria) rec.criteria.push_back(passes(k.bounds, k.requirements));
  // docs/campaigns.md: what the files hold is what the outputs use — round-trip through the text.
  FlightRecord back;
  (void)parse_record(record_json(rec), back);
  return back;
}

}  // namespace

FlightRecord fly(const Campaign& c, const FlightDraw& d, const std::string& controller,
                 TimeInputsCache* inputs) {
  const Scenario sc = flight_scenario(c, d, controller);
  const std::shared_ptr<const TimeInputs> table = inputs ? inputs->get(sc) : nullptr;
  return record_of(c, d, controller, sc, simulate(sc, nullptr, nullptr, nullptr, table.get()));
}

std::vector<FlightRecord> fly_lanes(const Campaign& c, std::span<const FlightDraw> draws,
                                    const std::string& controller, TimeInputsCache* inputs) {
  std::vector<Scenario> scs;
  scs.reserve(draws.size());
  for (const FlightDraw& d : draws) scs.push_back(flight_scenario(c, d, controller));
  std::vector<FlightRecord> out;
  out.reserve(draws.size());
  const auto width = static_cast<std::size_t>(batch::lane_width());
  std::size_t i = 0;
  while (i < scs.size()) {
    const std::shared_ptr<const TimeInputs> table = inputs ? inputs->get(scs[i]) : nullptr;
    // The longest run of flights from i that can share a lane group.
    std::vector<const Scenario*> group = {&scs[i]};
    // The lanes record no requirement signals: a flight with requirements flies alone
    // (docs/decisions.md#requirements-requirements-docsrequirementsmd).
    while (scs[i].requirements.empty() && group.size() < width && i + group.size() < scs.size() &&
           batch::compatible(scs[i], scs[i + group.size()])) {
      group.push_back(&scs[i + group.size()]);
    }
    if (group.size() == 1) {
      out.push_back(record_of(c, draws[i], controller, scs[i],
                              simulate(scs[i], nullptr, nullptr, nullptr, table.get())));
    } else {
      // The other flights of the group ask for their table too: the cache counts requests.
      for (std::size_t g = 1; g < group.size(); ++g) {
        if (inputs) (void)inputs->get(*group[g]);
      }
      const std::vector<RunResult> rs = batch::simulate_lanes(group, table.get());
      for (std::size_t g = 0; g < group.size(); ++g) {
        out.push_back(record_of(c, draws[i + g], controller, scs[i + g], rs[g]));
      }
    }
    i += group.size();
  }
  return out;
}

}  // namespace quadtwist::campaign
