// quadtwist — the command-line tool: a thin layer over the library (its options and dispatch;
// each command in its own file: run.cpp, check.cpp, compare.cpp, campaign.cpp, tune.cpp, ...).
//   quadtwist run SCENARIO [--controller TYPE] [--set KEY=VALUE]... [--out DIR]
//                 [--no-timeseries] [--no-plots] [--no-html]
//   quadtwist report DIR   (report.html of an output folder, docs/report-html.md)
//   quadtwist presets | show SCENARIO | show --keys [--format md] | check SCENARIO [--delta V]
// Exit codes (docs/metrics.md#outputs-of-a-run): 0 ok; 1 a theory condition fails (check); 2 bad
// input; 3 diverged.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "campaign.hpp"
#include "commands.hpp"
#include "falsify.hpp"
#include "mpi_ranks.hpp"
#include "quadtwist/html/report.hpp"
#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/io/schema.hpp"
#include "quadtwist/plot/plot.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "quadtwist/study/controller_name.hpp"
#include "tune.hpp"

namespace fs = std::filesystem;
using namespace quadtwist;
using namespace quadtwist::app;

int main(int argc, char** argv) {
  CLI::App app{
      "quadtwist — adaptive super-twisting sliding-mode control of a quadrotor "
      "(reference implementation; documentation in docs/, start at README.md)"};
  // "quadtwist 0.1.0 (profile-guided build)": the library's build kind, docs/performance.md#pgo.
  const std::string version =
      std::string("quadtwist ") + QUADTWIST_VERSION + " (" + QUADTWIST_BUILD_KIND + " build)";
  app.set_version_flag("--version", version);
  app.require_subcommand(1);

  std::string scenario, out_dir, controller, delta;
  std::vector<std::string> sets;
  bool no_timeseries = false, no_plots = false, no_html = false;
  const char* no_html_doc = "do not write report.html (docs/report-html.md)";

  auto add_scenario = [&](CLI::App* sub, bool required = true) {
    CLI::Option* opt = sub->add_option("SCENARIO", scenario,
                                       "YAML file, '-' for standard input, or a preset name");
    if (required) opt->required();
    sub->add_option("--controller", controller, "controller type: astsmc | stsmc | smc | pid");
    sub->add_option("--set", sets, "override a key: KEY=VALUE (dotted path, YAML value)")
        ->type_name("KEY=VALUE");
  };

  CLI::App* run =
      app.add_subcommand("run", "simulate a scenario and write its outputs (docs/metrics.md)");
  add_scenario(run);
  run->add_option("--out", out_dir, "output directory (default results/<scenario name>)");
  run->add_flag("--no-timeseries", no_timeseries, "write only summary.json and scenario.yaml");
  run->add_flag("--no-plots", no_plots, "do not draw figures");
  run->add_flag("--no-html", no_html, no_html_doc);

  CLI::App* plot = app.add_subcommand("plot", "redraw a finished run's figures from its files");
  std::string plot_dir;
  plot->add_option("DIR", plot_dir, "a run directory (with timeseries.csv and scenario.yaml)")
      ->required();

  CompareArgs cmp;
  std::string cmp_controllers = "astsmc,stsmc,smc,pid";
  CLI::App* compare =
      app.add_subcommand("compare", "run several controllers on the identical scenario");
  compare
      ->add_option("SCENARIO", cmp.scenario, "YAML file, '-' for standard input, or a preset name")
      ->required();
  compare->add_option("--controllers", cmp_controllers, "comma-separated: astsmc,stsmc,smc,pid")
      ->capture_default_str();
  compare->add_option("--set", cmp.sets, "override a key: KEY=VALUE (dotted path, YAML value)")
      ->type_name("KEY=VALUE");
  compare->add_option("--out", cmp.out,
                      "output directory (default results/compare-<scenario name>)");
  compare->add_flag("--no-timeseries", cmp.no_timeseries,
                    "write only summaries and the comparison");
  compare->add_flag("--no-plots", cmp.no_plots, "do not draw figures");
  compare->add_flag("--no-html", cmp.no_html, no_html_doc);
  compare
      ->add_option("--jobs,-j", cmp.jobs,
                   "threads (default: all cores); results do not depend on it")
      ->check(CLI::Range(0, 4096));

  ReproduceArgs rep;
  CLI::App* reproduce = app.add_subcommand(
      "reproduce", "the main job: the paper's scenario, the fix, the baselines, report.md");
  reproduce->add_option("--out", rep.out, "output directory (default results/reproduce)");
  reproduce->add_option("--set", rep.sets, "override a key in every scenario: KEY=VALUE")
      ->type_name("KEY=VALUE");
  reproduce->add_flag("--no-plots", rep.no_plots, "do not draw figures");
  reproduce->add_flag("--no-html", rep.no_html, no_html_doc);
  reproduce
      ->add_option("--timeseries-every", rep.timeseries_every,
                   "write every N-th row of each run's timeseries.csv (metrics, report and "
                   "figures always use every sample)")
      ->check(CLI::PositiveNumber)
      ->default_val(100);
  reproduce
      ->add_option("--flights", rep.flights,
                   "flights per controller of the robustness campaign (claim 6)")
      ->check(CLI::Range(1, 1000000))
      ->default_val(200);
  reproduce
      ->add_option("--tune-budget", rep.tune_budget,
                   "evaluations per controller of the tuned-against-tuned section (0 skips it)")
      ->check(CLI::Range(0, 100000))
      ->default_val(20);
  reproduce
      ->add_option("--survival-flights", rep.survival_flights,
                   "flights per sweep point of section 9, which law survives (0 skips it; the "
                   "full study is `quadtwist campaign campaigns/envelope-laws.yaml`)")
      ->check(CLI::Range(0, 1000000))
      ->default_val(40);
  reproduce
      ->add_option("--crazyflie-flights", rep.crazyflie_flights,
                   "flights per sweep point of section 9.2, which law survives on a Crazyflie (0 "
                   "skips it; `quadtwist campaign campaigns/envelope-crazyflie.yaml` as written)")
      ->check(CLI::Range(0, 1000000))
      ->default_val(40);
  reproduce
      ->add_option("--falsify-budget", rep.falsify_budget,
                   "evaluations per contender of section 10, the worst world for each law inside "
                   "its own section-9 margins (0 skips it; docs/falsify.md)")
      ->check(CLI::Range(0, 100000))
      ->default_val(30);
  reproduce->add_flag("--full", rep.full,
                      "keep everything: full-rate time series, SVG figures and the figures' "
                      "data files (several hundred MB instead of about 55 MB)");
  reproduce
      ->add_option("--jobs,-j", rep.jobs,
                   "threads (default: all cores); results do not depend on it")
      ->check(CLI::Range(0, 4096));

  CampaignArgs camp;
  CLI::App* campaign = app.add_subcommand(
      "campaign",
      "Monte Carlo campaign: many flights with randomized keys, every controller on the same "
      "draws (docs/campaigns.md); also under mpirun");
  campaign->add_option("FILE", camp.file, "campaign file (YAML)")->required();
  campaign->add_option("--out", camp.out, "output directory (default results/<file stem>)");
  campaign->add_option("--set", camp.sets, "override a key of the base scenario: KEY=VALUE")
      ->type_name("KEY=VALUE");
  campaign
      ->add_option("--jobs,-j", camp.jobs,
                   "threads per process (default: all cores); results do not depend on it")
      ->check(CLI::Range(0, 4096));
  campaign->add_flag("--resume", camp.resume,
                     "continue an interrupted campaign in --out (finished flights are kept)");
  campaign->add_flag("--quiet,-q", camp.quiet, "no progress on stderr");
  campaign->add_flag("--no-plots", camp.no_plots, "do not draw figures");
  campaign->add_flag("--no-html", camp.no_html, no_html_doc);
  campaign->add_flag("--no-lanes", camp.no_lanes,
                     "fly every flight on its own instead of several at a time in SIMD lanes "
                     "(docs/performance.md#lanes); the files are the same");
  campaign->footer([] { return "\n" + mpi_status(); });

  TuneArgs tun;
  std::string tune_controllers;
  CLI::App* tune = app.add_subcommand(
      "tune",
      "tune gains with NLopt on a fixed set of flights; --controllers gives each the "
      "same budget (docs/tuning.md)");
  tune->add_option("FILE", tun.file, "tuning file (YAML)")->required();
  tune->add_option("--out", tun.out, "output directory (default results/<file stem>)");
  tune->add_option("--set", tun.sets, "override a key of the base scenario: KEY=VALUE")
      ->type_name("KEY=VALUE");
  tune->add_option("--controllers", tune_controllers,
                   "tune each of these (comma-separated: astsmc,stsmc,smc,pid) with the same "
                   "budget, then compare them");
  tune->add_option("--jobs,-j", tun.jobs,
                   "threads (default: all cores); results do not depend on it")
      ->check(CLI::Range(0, 4096));
  tune->add_option("--budget", tun.budget,
                   "evaluations per controller, replacing the file's optimizer.max_evaluations")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100'000'000}));
  tune->add_flag("--quiet,-q", tun.quiet, "no progress on stderr");
  tune->add_flag("--no-plots", tun.no_plots, "do not draw figures");
  tune->add_flag("--no-html", tun.no_html, no_html_doc);

  FalsifyArgs fal;
  CLI::App* falsify = app.add_subcommand(
      "falsify",
      "search a box of scenario values for the world that breaks a requirement: the lowest "
      "robustness, and counterexamples that `run` flies again (docs/falsify.md)");
  falsify->add_option("FILE", fal.file, "falsification file (YAML)")->required();
  falsify->add_option("--out", fal.out, "output directory (default results/<file stem>)");
  falsify->add_option("--set", fal.sets, "override a key of the base scenario: KEY=VALUE")
      ->type_name("KEY=VALUE");
  falsify
      ->add_option("--jobs,-j", fal.jobs,
                   "threads (default: all cores); results do not depend on it")
      ->check(CLI::Range(0, 4096));
  falsify
      ->add_option("--budget", fal.budget,
                   "evaluations per run, replacing the file's optimizer.max_evaluations")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{10'000'000}));
  falsify->add_option("--runs", fal.runs, "independent searches, replacing the file's runs")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100'000}));
  falsify->add_option("--algorithm", fal.algorithm,
                      "search with this algorithm, replacing the file's optimizer.algorithm "
                      "(auto, random, lhs, bobyqa, neldermead, cobyla, sbplx, crs2, isres, esch, "
                      "direct_l)");
  falsify->add_flag("--resume", fal.resume,
                    "continue an interrupted falsification in --out (finished runs are kept)");
  falsify->add_flag("--quiet,-q", fal.quiet, "no progress on stderr");
  falsify->add_flag("--no-plots", fal.no_plots, "do not draw figures");
  falsify->add_flag("--no-html", fal.no_html, no_html_doc);

  CLI::App* report = app.add_subcommand(
      "report", "(re)write report.html of an existing output folder (docs/report-html.md)");
  std::string report_dir;
  report->add_option("DIR", report_dir, "a run, compare, campaign, tune or reproduce folder")
      ->required();

  CLI::App* list = app.add_subcommand("presets", "list the built-in presets");
  CLI::App* show = app.add_subcommand(
      "show", "print the fully resolved scenario as YAML, or with --keys every scenario key");
  add_scenario(show, false);
  bool show_keys = false;
  std::string keys_format = "text";
  CLI::Option* keys_flag = show->add_flag(
      "--keys", show_keys,
      "print every scenario key (path, type, unit, default, range, doc) instead of a scenario");
  show->add_option("--format", keys_format,
                   "with --keys: text, or md (the Markdown of docs/scenario-reference.md)")
      ->check(CLI::IsMember({"text", "md"}))
      ->needs(keys_flag);
  CLI::App* check = app.add_subcommand(
      "check", "check a scenario against the paper's conditions (docs/controller.md)");
  add_scenario(check);
  check->add_option("--delta", delta,
                    "bound on |d'| per axis: one value or 6 comma-separated (default: implied by "
                    "the scenario's disturbances)");

  CLI::App* exp = app.add_subcommand(
      "export", "write a scenario's law into flight code (docs/embedded.md#crazyflie)");
  exp->require_subcommand(1);
  CLI::App* exp_cf = exp->add_subcommand(
      "crazyflie",
      "the Crazyflie out-of-tree controller app with the scenario's law (e.g. a tuned.yaml "
      "of `quadtwist tune`); build it against a crazyflie-firmware checkout (its README.md)");
  add_scenario(exp_cf);
  std::string export_dir;
  exp_cf->add_option("--out", export_dir, "the app's folder (created)")->required();

  for (CLI::App* sub : app.get_subcommands({})) sub->set_version_flag("--version", version);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << " (see quadtwist --help)\n";
    return kExitBadInput;
  }

  try {
    if (*run) return cmd_run(scenario, sets, controller, out_dir, no_timeseries, no_plots, no_html);
    if (*plot) {
      const auto files = quadtwist::plot_run(plot_dir);
      fmt::print("wrote {} figures into {}/figures/\n", files.size(), plot_dir);
      return kExitOk;
    }
    if (*compare) {
      std::string item;
      std::stringstream ss(cmp_controllers);
      while (std::getline(ss, item, ',')) {
        if (!item.empty()) cmp.controllers.push_back(item);
      }
      return cmd_compare(cmp);
    }
    if (*reproduce) return cmd_reproduce(rep);
    if (*campaign) return cmd_campaign(camp);
    if (*tune) {
      std::stringstream ss(tune_controllers);
      for (std::string item; std::getline(ss, item, ',');) {
        if (!item.empty()) tun.controllers.push_back(item);
      }
      return cmd_tune(tun);
    }
    if (*falsify) return cmd_falsify(fal);
    if (*report) {
      const auto r = quadtwist::html::write_report(report_dir, &std::cerr);
      fmt::print("wrote {} ({} folder, {:.1f} MB{})\n", r.html.string(), r.kind, r.bytes / 1e6,
                 r.plotting ? "" : ", no plots");
      return kExitOk;
    }
    if (*list) {
      for (const Preset& p : presets()) fmt::print("{:<16} {}\n", p.name, p.description);
      return kExitOk;
    }
    if (*show) {
      if (show_keys) {
        if (!scenario.empty() || !sets.empty() || !controller.empty()) {
          throw InputError("show --keys", "",
                           "takes no SCENARIO, --set or --controller (every scenario "
                           "has the same keys)");
        }
        const std::string table = keys_table(keys_format);
        fmt::print("{}{}", table, table.ends_with('\n') ? "" : "\n");
        return kExitOk;
      }
      if (scenario.empty()) {
        throw InputError("show", "",
                         "give a SCENARIO (a file, '-' or a preset), or --keys for the "
                         "table of every scenario key");
      }
      fmt::print("{}", to_yaml(load_with_controller(scenario, sets, controller).scenario));
      return kExitOk;
    }
    if (*check) return cmd_check(scenario, sets, controller, delta);
    if (*exp_cf) return cmd_export_crazyflie(scenario, sets, controller, export_dir);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PlotError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 4;
  }
  return kExitOk;
}
