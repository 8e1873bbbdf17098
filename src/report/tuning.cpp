// quadtwist — the files of one controller's tuning (report/tuning.hpp): tuned.yaml,
// history.csv, the convergence figure, summary.json, report.md, and the before/after
// comparisons written as `compare` and `campaign` write theirs.
#include "quadtwist/report/tuning.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "quadtwist/io/results.hpp"
#include "quadtwist/plot/plot.hpp"
#include "quadtwist/report/campaign.hpp"
#include "quadtwist/report/comparison.hpp"
#include "quadtwist/report/figures.hpp"
#include "quadtwist/report/number.hpp"
#include "tuning_internal.hpp"

namespace quadtwist::report {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using study::FlightStats;
using study::RunRecord;
using study::SetComparison;
using study::TunedController;

namespace detail {

std::string objective_text(const tune::Tuning& t) {
  if (!t.objective.requirement().empty()) {
    return fmt::format("clamp(−ρ, −P, P) of requirement `{}` (maximize `{}`)",
                       t.objective.requirement(), t.objective.metric);
  }
  std::string s = fmt::format("`{}`", t.objective.metric);
  for (const auto& [m, w] : t.objective.plus) s += fmt::format(" + {}·`{}`", w, m);
  return s;
}

tjson stats_json(const FlightStats& s) {
  return {{"objective", nn(s.objective)},
          {"flights", s.flights},
          {"successes", s.successes},
          {"wilson_95", {s.wilson.low, s.wilson.high}},
          {"diverged", s.divergences},
          {"steady_rmse_p_median", nn(s.rmse_median_all)},
          {"steady_rmse_p_p95", nn(s.rmse_p95_all)},
          {"settling_time_median", nn(s.settling_median)},
          {"chattering_median",
           {nn(s.chattering_median[0]), nn(s.chattering_median[1]), nn(s.chattering_median[2]),
            nn(s.chattering_median[3])}}};
}

std::string stats_row(const std::string& a, const std::string& b, const FlightStats& s) {
  return fmt::format(
      "| {} | {} | {} | {}/{} | {:.1f}–{:.1f} % | {} | {} | {} | {} | {} |\n", a, b,
      table_number(s.objective, kInfinite), s.successes, s.flights, 100.0 * s.wilson.low,
      100.0 * s.wilson.high, s.divergences, table_number(s.rmse_median_all, kInfinite),
      table_number(s.rmse_p95_all, kInfinite), table_number(s.settling_median, kInfinite),
      table_number(s.chattering_median[0], kInfinite));
}

const char* const kStatsHeader =
    "| flights | gains | objective | success | 95 % Wilson | diverged | steady RMSE median [m] | "
    "p95 | settling median [s] | chattering u1 median [N/s] |\n"
    "|---|---|---|---|---|---|---|---|---|---|\n";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace detail

using detail::nn;
using detail::objective_text;
using detail::stats_json;
using detail::stats_row;

namespace {

std::string gq(const std::string& s) { return plot::quote(s); }

/// figures/convergence.{png,svg}: the objective of each evaluation and the best so far.
bool plot_convergence(const fs::path& dir, const TunedController& tc, std::ostream* log) {
  const auto gp = find_gnuplot();
  if (!gp) {
    if (log != nullptr)
      *log << "warning: gnuplot not found (install gnuplot-nox): convergence figure skipped\n";
    return false;
  }
  const fs::path fig = dir / "figures";
  std::error_code ec;
  fs::create_directories(fig, ec);
  std::string dat = "# evaluation objective best_so_far\n";
  double best = std::numeric_limits<double>::infinity();
  bool positive = true;
  for (std::size_t i = 0; i < tc.opt.f.size(); ++i) {
    best = std::min(best, tc.opt.f[i]);
    positive = positive && tc.opt.f[i] > 0.0;
    dat += fmt::format("{} {} {}\n", i, tc.opt.f[i], best);
  }
  write_file_atomic(fig / "convergence.dat", dat);
  std::string body = fmt::format(
      "set title {} noenhanced\nset xlabel 'evaluation'\nset ylabel 'objective'\nset grid\n{}"
      "set key top right\nplot {} using 1:2 with points pt 7 ps 0.6 lc rgb '#999999' title "
      "'each evaluation', '' using 1:3 with steps lw 2 lc rgb '#1f77b4' title 'best so far'\n",
      gq(fmt::format("Tuning {} ({}): objective per evaluation", tc.ct.controller,
                     tc.opt.nlopt_status)),
      positive ? "set logscale y\n" : "", gq((fig / "convergence.dat").string()));
  std::string s;
  for (bool png : {true, false}) {
    s += png ? fmt::format("set terminal pngcairo size 900,500 font ',11'\nset output {}\n",
                           gq((fig / "convergence.png").string()))
             : fmt::format("set terminal svg size 900,500 dynamic\nset output {}\n",
                           gq((fig / "convergence.svg").string()));
    s += body + "unset output\n";
  }
  write_file_atomic(fig / "convergence.gp", s);
  if (!plot::run_gnuplot(*gp, s).ok()) {
    if (log != nullptr) *log << "warning: gnuplot failed: convergence figure skipped\n";
    return false;
  }
  return true;
}

}  // namespace

std::string tuning_history_csv(const tune::Tuning& t, const TunedController& tc) {
  const tune::ControllerTuning& ct = tc.ct;
  // history.csv: every evaluation, in the order NLopt asked for it.
  const std::vector<std::string> parts = t.objective.part_names();
  std::string csv = "evaluation";
  for (const tune::Parameter& p : ct.parameters) csv.append(",").append(p.path);
  csv += ",objective";
  for (const std::string& m : parts) csv.append(",").append(m);
  csv += ",aggregate,diverged,failed,best_so_far\n";
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < tc.history.size(); ++i) {
    const tune::Evaluation& e = tc.history[i];
    best = std::min(best, e.objective);
    csv += fmt::format("{}", i);
    for (double x : tc.opt.x[i]) csv.append(",").append(csv_number(x));
    csv.append(",").append(csv_number(e.objective));
    for (double v : e.parts) csv.append(",").append(csv_number(v));
    csv += fmt::format(",{},{},{},{}\n", tune::to_string(t.aggregate_by), e.diverged, e.failed,
                       csv_number(best));
  }
  return csv;
}

std::string tuning_summary_json(const tune::Tuning& t, const TunedController& tc) {
  const tune::ControllerTuning& ct = tc.ct;
  const std::vector<std::string> parts = t.objective.part_names();
  const SetComparison* comps[2] = {&tc.evaluation, &tc.validation};
  // summary.json
  json j;
  j["file"] = t.file;
  j["base"] = t.base;
  j["sets"] = t.sets;
  j["controller"] = ct.controller;
  j["parameters_from"] = ct.parameters_from;
  json pj = json::array();
  for (std::size_t k = 0; k < ct.parameters.size(); ++k) {
    const tune::Parameter& p = ct.parameters[k];
    pj.push_back({{"path", p.path},
                  {"bounds", {p.lower, p.upper}},
                  {"log", p.log},
                  {"default", nn(p.base)},
                  {"start", tc.default_x[k]},
                  {"tuned", tc.best_x[k]}});
  }
  j["parameters"] = pj;
  json oj = {{"metric", t.objective.metric}, {"plus", json::object()}};
  for (const auto& [m, w] : t.objective.plus) oj["plus"][m] = w;
  if (!t.objective.requirement().empty()) oj["maximize"] = t.objective.metric;
  j["objective"] = oj;
  j["aggregate"] = tune::to_string(t.aggregate_by);
  j["evaluate_on"] = t.evaluation.nominal
                         ? json("nominal")
                         : json({{"flights", t.evaluation.campaign.flights},
                                 {"seed", std::to_string(t.evaluation.campaign.seed)}});
  j["validate_on"] = {{"flights", t.validation.campaign.flights},
                      {"seed", std::to_string(t.validation.campaign.seed)}};
  j["optimizer"] = {{"algorithm", t.optimizer.algorithm},
                    {"max_evaluations", t.optimizer.max_evaluations},
                    {"seed", std::to_string(t.optimizer.seed)}};
  j["evaluations"] = tc.opt.f.size();
  j["status"] = tc.opt.nlopt_status;
  j["interrupted"] = tc.interrupted;
  j["seconds"] = tc.seconds;
  if (!tc.opt.f.empty()) {
    const tune::Evaluation& e = tc.history[tc.opt.best];
    json parts_j = json::object();
    for (std::size_t p = 0; p < parts.size(); ++p) parts_j[parts[p]] = nn(e.parts[p]);
    j["best"] = {{"evaluation", tc.opt.best},
                 {"objective", e.objective},
                 {"parts", parts_j},
                 {"diverged", e.diverged},
                 {"failed", e.failed}};
  }
  if (tc.measured) {
    j["nominal"] = {
        {"default",
         {{"objective", tc.nominal_default_objective},
          {"status", tc.nominal_default.result.status == RunStatus::kOk ? "ok" : "diverged"}}},
        {"tuned",
         {{"objective", tc.nominal_tuned_objective},
          {"status", tc.nominal_tuned.result.status == RunStatus::kOk ? "ok" : "diverged"}}}};
    const char* names[2] = {"evaluation", "validation"};
    for (int s = 0; s < 2; ++s) {
      if (comps[s]->present)
        j[names[s]] = {
            {"default",
             stats_json(study::set_stats(t, comps[s]->def_runs, comps[s]->def.duration))},
            {"tuned",
             stats_json(study::set_stats(t, comps[s]->tuned_runs, comps[s]->tuned.duration))}};
    }
  }
  return j.dump(2) + "\n";
}

void write_tune_outputs(const fs::path& dir, const tune::Tuning& t, const TunedController& tc,
                        bool plots, int jobs, std::ostream* log) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const tune::ControllerTuning& ct = tc.ct;
  const Scenario tuned = tune::tuned_scenario(t, ct, tc.best_x);
  write_file_atomic(dir / "tuned.yaml", to_yaml(tuned));
  write_file_atomic(dir / "history.csv", tuning_history_csv(t, tc));
  const bool have_fig = plots && !tc.opt.f.empty() && plot_convergence(dir, tc, log);

  // Comparisons (when measured): nominal runs as `compare` writes them, flight sets as
  // `campaign` writes them.
  std::vector<std::string> nominal_figs;
  FlightStats sets[2][2];  // [evaluation, validation][default, tuned]
  const SetComparison* comps[2] = {&tc.evaluation, &tc.validation};
  if (tc.measured) {
    const std::vector<RunRecord> runs = {tc.nominal_default, tc.nominal_tuned};
    const std::string title = fmt::format("{}: {} with default and tuned gains",
                                          tc.nominal_default.scenario, ct.controller);
    write_comparison(dir / "nominal", title, runs);
    if (plots) {
      run_figures_parallel({&runs[0], &runs[1]}, jobs, log);
      nominal_figs = comparison_figures(dir / "nominal", "compare", title, runs, log);
    }
    const char* names[2] = {"evaluation", "validation"};
    for (int s = 0; s < 2; ++s) {
      const SetComparison& c = *comps[s];
      if (!c.present) continue;
      write_campaign_outputs(dir / names[s] / "default", c.def, c.def_runs, plots, log);
      write_campaign_outputs(dir / names[s] / "tuned", c.tuned, c.tuned_runs, plots, log);
      sets[s][0] = study::set_stats(t, c.def_runs, c.def.duration);
      sets[s][1] = study::set_stats(t, c.tuned_runs, c.tuned.duration);
    }
  }

  write_file_atomic(dir / "summary.json", tuning_summary_json(t, tc));

  // report.md
  std::string md = fmt::format("# Tuning `{}`: {}\n\n", t.file, ct.controller);
  if (tc.interrupted) {
    md += fmt::format(
        "**Interrupted** after {} of {} evaluations: `tuned.yaml` holds the best values so far; "
        "the comparisons were not made.\n\n",
        tc.opt.f.size(), t.optimizer.max_evaluations);
  }
  md += fmt::format(
      "Base scenario `{}`{}, controller {} (parameters: {}). Objective {} per flight, "
      "aggregated by its {} over the evaluation set ({}). NLopt `{}`, optimizer seed {}: {} "
      "evaluations of a budget of {} ({}), {:.1f} s. The file format and the penalties: "
      "docs/tuning.md; the metrics: docs/metrics.md.\n\n",
      t.base, t.sets.empty() ? "" : " with --set", ct.controller, ct.parameters_from,
      objective_text(t), tune::to_string(t.aggregate_by),
      t.evaluation.nominal ? std::string("the nominal scenario")
                           : fmt::format("{} campaign flights, seed {}",
                                         t.evaluation.campaign.flights, t.evaluation.campaign.seed),
      t.optimizer.algorithm, t.optimizer.seed, tc.opt.f.size(), t.optimizer.max_evaluations,
      tc.opt.nlopt_status, tc.seconds);
  md +=
      "## Parameters\n\n| parameter | bounds | scale | default | tuned |\n|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < ct.parameters.size(); ++k) {
    const tune::Parameter& p = ct.parameters[k];
    md += fmt::format("| `{}` | [{}, {}] | {} | {} | {:.6g} |\n", p.path, p.lower, p.upper,
                      p.log ? "log" : "linear", std::isnan(p.base) ? "null" : csv_number(p.base),
                      tc.best_x[k]);
  }
  if (!tc.opt.f.empty()) {
    md += fmt::format(
        "\nBest: evaluation {} (row {} of `history.csv`), objective {:.6g}; `tuned.yaml` is "
        "the base scenario with these values (`quadtwist run tuned.yaml`).\n\n",
        tc.opt.best, tc.opt.best + 1, tc.opt.f[tc.opt.best]);
  }
  if (have_fig) md += "![convergence](figures/convergence.png)\n\n";
  if (tc.measured) {
    md += "## Before and after\n\n";
    md += fmt::format(
        "Nominal scenario: objective {:.6g} with the default gains ({}), {:.6g} tuned ({}).\n\n",
        tc.nominal_default_objective,
        tc.nominal_default.result.status == RunStatus::kOk ? "ok" : "diverged",
        tc.nominal_tuned_objective,
        tc.nominal_tuned.result.status == RunStatus::kOk ? "ok" : "diverged");
    if (tc.evaluation.present || tc.validation.present) {
      md += detail::kStatsHeader;
      const char* names[2] = {"evaluation", "validation (held back)"};
      for (int s = 0; s < 2; ++s) {
        if (!comps[s]->present) continue;
        md += stats_row(names[s], "default", sets[s][0]);
        md += stats_row(names[s], "tuned", sets[s][1]);
      }
      md +=
          "\nObjective as tuned (penalties included); medians and p95 over every flight (a "
          "diverged flight counts as ∞ RMSE and as never settled). Each set's flights, "
          "statistics and figures: `evaluation/{default,tuned}/report.md`, "
          "`validation/{default,tuned}/report.md`.\n\n";
    }
    md += detail::read_text(dir / "nominal" / "comparison.md").substr(0) + "\n";
    for (const std::string& f : nominal_figs)
      md += fmt::format("![{}](nominal/figures/{}.png)\n", f, f);
    md += "\n";
  }
  write_file_atomic(dir / "report.md", md);
}

}  // namespace quadtwist::report
