// quadtwist — the tuning driver (study/tuning.hpp): the optimization of one controller on the
// executor's threads, and the runs made after it (default against tuned, on the nominal
// scenario, the evaluation set and the held-back validation set).
#include "quadtwist/study/tuning.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <nlohmann/json.hpp>

#include "quadtwist/io/run_output.hpp"
#include "quadtwist/metrics/named.hpp"
#include "quadtwist/study/campaign_run.hpp"
#include "quadtwist/study/executor.hpp"

namespace quadtwist::study {

namespace fs = std::filesystem;
using campaign::FlightRecord;

namespace {

std::size_t metric_index(const std::string& name) {
  const auto& n = metric_names();
  return static_cast<std::size_t>(std::find(n.begin(), n.end(), name) - n.begin());
}

}  // namespace

tune::Executor tuning_executor(int jobs) {
  return [jobs](std::size_t n, const std::function<void(std::size_t)>& task) {
    parallel_for(n, jobs, task);
  };
}

campaign::Campaign campaign_variant(
    const campaign::Campaign& c,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& controllers) {
  campaign::Campaign v = c;
  v.controllers.clear();
  v.controller_sets.clear();
  nlohmann::ordered_json sets = nlohmann::ordered_json::object();
  for (const auto& [ctl, s] : controllers) {
    v.controllers.push_back(ctl);
    if (!s.empty()) v.controller_sets[ctl] = s;
    sets[ctl] = s;
  }
  auto man = nlohmann::ordered_json::parse(c.manifest);
  man["controllers"] = v.controllers;
  man["controller_sets"] = sets;
  v.manifest = man.dump();
  return v;
}

double records_objective(const tune::Tuning& t, const std::vector<FlightRecord>& recs,
                         double duration) {
  std::vector<double> values;
  for (const FlightRecord& r : recs) {
    std::vector<double> parts;
    if (!t.objective.requirement().empty()) {
      // The flight's ρ, in the order of the base's requirements (flight.hpp).
      const auto it =
          std::find(t.requirements.begin(), t.requirements.end(), t.objective.requirement());
      const auto q = static_cast<std::size_t>(it - t.requirements.begin());
      parts.push_back(q < r.rho.size() ? r.rho[q] : std::numeric_limits<double>::quiet_NaN());
    } else {
      for (const std::string& m : t.objective.part_names())
        parts.push_back(r.metrics[metric_index(m)]);
    }
    values.push_back(tune::score(t.objective, r.ok, r.diverged_at, duration, parts).value);
  }
  return tune::aggregate(t.aggregate_by, values);
}

FlightStats set_stats(const tune::Tuning& t, const std::vector<FlightRecord>& recs,
                      double duration) {
  FlightStats s = flight_stats(recs, "", duration);
  s.objective = records_objective(t, recs, duration);
  return s;
}

TunedController run_tuning(const tune::Tuning& t, const tune::ControllerTuning& ct, int jobs,
                           const TuneProgress& progress, const std::atomic<bool>* stop) {
  TunedController tc;
  tc.ct = ct;
  tc.default_x = tune::base_values(ct);
  const tune::Executor ex = tuning_executor(jobs);
  const auto t0 = std::chrono::steady_clock::now();
  double best = std::numeric_limits<double>::infinity();
  tc.opt = tune::minimize(
      ct.parameters, tc.default_x, t.optimizer,
      [&](const std::vector<double>& x) {
        tc.history.push_back(tune::evaluate(t, t.evaluation, ct, x, ex));
        return tc.history.back().objective;
      },
      [&] { return stop != nullptr && stop->load(); },
      [&](std::size_t i) {
        best = std::min(best, tc.history.back().objective);
        if (progress) progress(i + 1, best);
      });
  tc.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  tc.interrupted = tc.opt.stopped;
  tc.best_x = tc.opt.f.empty() ? tc.default_x : tc.opt.x[tc.opt.best];
  return tc;
}

void measure_nominal(const tune::Tuning& t, TunedController& tc, const fs::path& dir,
                     bool timeseries, int jobs) {
  const std::string& ctl = tc.ct.controller;
  // Nominal: the base scenario with its own gains, and with the tuned values.
  std::vector<std::string> def_sets = t.sets;
  for (const std::string& s : tune::contender_overrides(t, ctl)) def_sets.push_back(s);
  RunRecord* recs[2] = {&tc.nominal_default, &tc.nominal_tuned};
  const Scenario scs[2] = {parse_scenario(t.base_text, t.base_source, def_sets),
                           tune::tuned_scenario(t, tc.ct, tc.best_x)};
  for (int k = 0; k < 2; ++k) {
    RunRecord& r = *recs[k];
    r.label = fmt::format("{} {}", ctl, k == 0 ? "default" : "tuned");
    r.colour_key = k == 0 ? std::string("default") : ctl;
    r.scenario = fs::path(t.base).stem().string();
    r.loaded = LoadedScenario{scs[k], t.base_source, r.scenario};
    if (!dir.empty()) r.dir = dir / "nominal" / (k == 0 ? "default" : "tuned");
  }
  parallel_for(2, jobs, [&](std::size_t k) {
    RunRecord& r = *recs[k];
    r.result = dir.empty() ? simulate(r.loaded.scenario)
                           : run_and_write(r.loaded, r.dir, timeseries, &r.windows);
  });
  tc.nominal_default_objective =
      tune::score(t.objective, tc.nominal_default.result, scs[0].duration).value;
  tc.nominal_tuned_objective =
      tune::score(t.objective, tc.nominal_tuned.result, scs[1].duration).value;
}

void measure(const tune::Tuning& t, TunedController& tc, const fs::path& dir, bool timeseries,
             int jobs) {
  const std::string& ctl = tc.ct.controller;
  measure_nominal(t, tc, dir, timeseries, jobs);
  // The flight sets: the same draws with the default and with the tuned values.
  const std::vector<std::string> tuned_sets = tune::parameter_sets(t, tc.ct, tc.best_x);
  auto fly_set = [&](const tune::FlightSet& fs_, SetComparison& sc) {
    if (fs_.nominal) return;
    sc.present = true;
    sc.def = campaign_variant(fs_.campaign, {{ctl, {}}});
    sc.tuned = campaign_variant(fs_.campaign, {{ctl, tuned_sets}});
    sc.def_runs = run_campaign_in_memory(sc.def, jobs);
    sc.tuned_runs = run_campaign_in_memory(sc.tuned, jobs);
    sc.def_objective = records_objective(t, sc.def_runs, fs_.campaign.duration);
    sc.tuned_objective = records_objective(t, sc.tuned_runs, fs_.campaign.duration);
  };
  fly_set(t.evaluation, tc.evaluation);
  fly_set(t.validation, tc.validation);
  tc.measured = true;
}

}  // namespace quadtwist::study
