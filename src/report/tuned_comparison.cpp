// quadtwist — several controllers tuned with one budget, compared (report/tuning.hpp): the
// nominal scenario as `compare` shows it, the held-back validation flights as one campaign,
// report.md and summary.json.
#include <fmt/format.h>

#include "quadtwist/io/results.hpp"
#include "quadtwist/report/campaign.hpp"
#include "quadtwist/report/comparison.hpp"
#include "quadtwist/report/figures.hpp"
#include "quadtwist/report/tuning.hpp"
#include "quadtwist/study/controller_name.hpp"
#include "tuning_internal.hpp"

namespace quadtwist::report {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using campaign::FlightRecord;
using detail::stats_json;
using detail::stats_row;
using study::FlightStats;
using study::RunRecord;
using study::TunedController;

namespace {

/// The validation campaign of the tuned controllers, each with its own tuned values.
campaign::Campaign validation_campaign(const tune::Tuning& t,
                                       const std::vector<TunedController>& tcs) {
  std::vector<std::pair<std::string, std::vector<std::string>>> ctl_sets;
  for (const TunedController& tc : tcs)
    ctl_sets.emplace_back(tc.ct.controller, tune::parameter_sets(t, tc.ct, tc.best_x));
  return study::campaign_variant(t.validation.campaign, ctl_sets);
}

}  // namespace

std::string tuned_comparison_summary_json(const tune::Tuning& t,
                                          const std::vector<TunedController>& tcs) {
  const double duration = t.validation.campaign.duration;
  json j;
  j["file"] = t.file;
  j["budget"] = t.optimizer.max_evaluations;
  json cj = json::object();
  for (const TunedController& tc : tcs) {
    const FlightStats d = study::set_stats(t, tc.validation.def_runs, duration);
    const FlightStats s = study::set_stats(t, tc.validation.tuned_runs, duration);
    json pj = json::object();
    for (std::size_t k = 0; k < tc.ct.parameters.size(); ++k)
      pj[tc.ct.parameters[k].path] = tc.best_x[k];
    cj[tc.ct.controller] = {
        {"parameters", pj},
        {"evaluations", tc.opt.f.size()},
        {"tuned_file",
         (fs::path(study::ControllerName::controller_file_name(tc.ct.controller)) / "tuned.yaml")
             .string()},
        {"validation_default", stats_json(d)},
        {"validation_tuned", stats_json(s)}};
  }
  j["controllers"] = cj;
  return j.dump(2) + "\n";
}

void write_tuned_comparison(const fs::path& dir, const tune::Tuning& t,
                            const std::vector<TunedController>& tcs, bool plots,
                            std::ostream* log) {
  // The nominal scenario, as `compare` shows it: every controller with its tuned values.
  std::vector<RunRecord> runs;
  for (const TunedController& tc : tcs) runs.push_back(tc.nominal_tuned);
  const std::string title =
      fmt::format("{}: tuned controllers (equal budgets)", runs.front().scenario);
  write_comparison(dir, title, runs);
  std::vector<std::string> figs;
  std::error_code fec;
  if (plots && fs::exists(runs.front().dir / "timeseries.csv", fec))
    figs = comparison_figures(dir, "compare", title, runs, log);
  // The validation set: one campaign, each controller with its own tuned values.
  const campaign::Campaign val = validation_campaign(t, tcs);
  std::vector<FlightRecord> recs;
  for (std::int64_t i = 0; i < val.flights; ++i) {
    for (const TunedController& tc : tcs)
      recs.push_back(tc.validation.tuned_runs[static_cast<std::size_t>(i)]);
  }
  write_campaign_outputs(dir / "validation", val, recs, plots, log);
  std::string md = fmt::format("# Tuned against tuned: `{}`\n\n", t.file);
  md += fmt::format(
      "Each controller tuned with the same budget ({} evaluations of NLopt `{}`, seed {}) on the "
      "same evaluation set, objective {} ({}). Compared on {} held-back validation flights "
      "(campaign seed {}) that tuning never saw.\n\n",
      t.optimizer.max_evaluations, t.optimizer.algorithm, t.optimizer.seed,
      detail::objective_text(t), tune::to_string(t.aggregate_by), val.flights, val.seed);
  md +=
      "| controller | gains | objective | success | 95 % Wilson | diverged | steady RMSE median "
      "[m] | "
      "p95 | settling median [s] | chattering u1 median [N/s] |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const TunedController& tc : tcs) {
    md += stats_row(tc.ct.controller, "default",
                    study::set_stats(t, tc.validation.def_runs, val.duration));
    md += stats_row(tc.ct.controller, "tuned",
                    study::set_stats(t, tc.validation.tuned_runs, val.duration));
  }
  write_file_atomic(dir / "summary.json", tuned_comparison_summary_json(t, tcs));
  md +=
      "\nEvery validation flight of the tuned controllers: `validation/flights.csv` and "
      "`validation/report.md` (figures, worst flights as re-runnable files). Each controller's "
      "own tuning: `<controller>/report.md`.\n\n## Nominal scenario\n\n";
  md += detail::read_text(dir / "comparison.md") + "\n";
  for (const std::string& f : figs) md += fmt::format("![{}](figures/{}.png)\n", f, f);
  write_file_atomic(dir / "report.md", md);
}

}  // namespace quadtwist::report
