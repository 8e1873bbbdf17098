// quadtwist — the command-line tool: a thin layer over the library.
//   quadtwist run SCENARIO [--controller TYPE] [--set KEY=VALUE]... [--out DIR]
//                 [--no-timeseries] [--no-plots] [--no-html]
//   quadtwist report DIR   (report.html of an output folder, docs/report-html.md)
//   quadtwist presets | show SCENARIO | show --keys [--format md] | check SCENARIO [--delta V]
// Exit codes (docs/metrics.md#outputs-of-a-run): 0 ok; 1 a theory condition fails (check); 2 bad
// input; 3 diverged.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "campaign.hpp"
#include "commands.hpp"
#include "mpi_ranks.hpp"
#include "quadtwist/control/theory.hpp"
#include "quadtwist/html/report.hpp"
#include "quadtwist/io/plot.hpp"
#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/run_output.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/io/schema.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "quadtwist/study/controller_name.hpp"
#include "tune.hpp"

namespace fs = std::filesystem;
using namespace quadtwist;
using namespace quadtwist::app;

namespace {

std::string fmt_opt(const std::optional<double>& v, const char* unit) {
  return v ? fmt::format("{:.3f} {}", *v, unit) : std::string("never");
}

/// A scenario name as one directory name: no separators, no leading dot.
std::string safe_dir_name(const std::string& name) {
  std::string s;
  for (char c : name)
    s += (c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20) ? '_' : c;
  if (s.empty() || s[0] == '.') s = "_" + s;
  return s;
}

LoadedScenario load(const std::string& spec, std::vector<std::string> sets,
                    const std::string& controller) {
  if (!controller.empty()) {
    const study::ControllerName n =
        study::parse_controller_name(controller, "--controller " + controller, "controller.type");
    for (std::string& s : n.overrides()) sets.push_back(std::move(s));
  }
  return load_scenario(spec, sets);
}

void print_summary(const LoadedScenario& ls, const RunResult& r, const fs::path& dir,
                   bool timeseries) {
  const Scenario& sc = ls.scenario;
  const RunMetrics& m = r.metrics;
  fmt::print("{} — {} on {}, coupling {}, {:g} s at Ts = {:g} s\n", ls.name,
             to_string(sc.controller.type), ls.source,
             sc.coupling == Coupling::kAttitude ? "attitude" : "none", sc.duration, sc.sample_time);
  if (r.status == RunStatus::kOk) {
    fmt::print("  status          ok\n");
  } else {
    fmt::print("  status          DIVERGED at t = {:.3f} s: {}\n", r.diverged_at, r.reason);
  }
  fmt::print("  settling time   {} (‖e_p‖ ≤ {:g} m to the {})\n", fmt_opt(m.settling_time, "s"),
             sc.metrics.settle_band,
             r.status == RunStatus::kOk ? "end" : "last sample before the divergence");
  auto g = [](double v, bool have) { return have ? fmt::format("{:.4g}", v) : std::string("—"); };
  const bool any = m.samples > 0, steady = m.steady_samples > 0;
  fmt::print("  RMSE [m]        x {}  y {}  z {}   (t ≥ {:g} s: x {}  y {}  z {})\n",
             g(m.axes[0].rmse, any), g(m.axes[1].rmse, any), g(m.axes[2].rmse, any),
             sc.metrics.steady_after, g(m.axes[0].rmse_steady, steady),
             g(m.axes[1].rmse_steady, steady), g(m.axes[2].rmse_steady, steady));
  fmt::print("  chattering [/s] u1 {:.4g} N  u2 {:.4g} N·m  u3 {:.4g} N·m  u4 {:.4g} N·m\n",
             m.chattering[0], m.chattering[1], m.chattering[2], m.chattering[3]);
  if (r.has_gains) {
    fmt::print("  final λ1        x {:.4g}  y {:.4g}  z {:.4g}  φ {:.4g}  θ {:.4g}  ψ {:.4g}\n",
               m.lambda1_final[0], m.lambda1_final[1], m.lambda1_final[2], m.lambda1_final[3],
               m.lambda1_final[4], m.lambda1_final[5]);
  }
  fmt::print("  events          thrust floor {}, asin clamp {}, max tilt {}\n",
             r.events.thrust_floor, r.events.asin_clamp,
             r.events.max_tilt_phi + r.events.max_tilt_theta);
  fmt::print("  wrote           {}/{{{}summary.json, scenario.yaml}}\n", dir.string(),
             timeseries ? "timeseries.csv, " : "");
}

int cmd_run(const std::string& spec, const std::vector<std::string>& sets,
            const std::string& controller, std::string out_dir, bool no_timeseries, bool no_plots,
            bool no_html) {
  const LoadedScenario ls = load(spec, sets, controller);
  if (out_dir.empty()) out_dir = (fs::path("results") / safe_dir_name(ls.name)).string();
  const fs::path dir(out_dir);
  // Long runs show progress on stderr (about every 2^16 samples; a line per 10 % off a TTY).
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  int last_decile = 0;
  const ProgressFn progress = [&](double f, double t) {
    if (tty) {
      std::cerr << fmt::format("\r  running {:5.1f} %  t = {:.1f} s", 100.0 * f, t) << std::flush;
    } else if (static_cast<int>(f * 10.0) > last_decile) {
      last_decile = static_cast<int>(f * 10.0);
      std::cerr << fmt::format("  running {} %  t = {:.1f} s\n", 10 * last_decile, t);
    }
  };
  // About 19 bytes per value, one value per column (the layers add columns).
  const double row_bytes =
      19.0 * static_cast<double>(timeseries_columns(layers_of(ls.scenario)).size());
  const double csv_bytes = row_bytes * static_cast<double>(ls.scenario.samples()) /
                           static_cast<double>(ls.scenario.decimation);
  if (!no_timeseries && csv_bytes > 2e8) {
    const double every = std::ceil(csv_bytes / 1e8) * static_cast<double>(ls.scenario.decimation);
    std::cerr << fmt::format(
        "note: the time series will be about {:.1f} GB. To log every {:g}th sample (about "
        "100 MB; the metrics still use every sample) add --set output.decimation={:g}, "
        "or --no-timeseries for none\n",
        csv_bytes / 1e9, every, every);
  }
  const bool long_run =
      static_cast<double>(ls.scenario.samples()) * static_cast<double>(ls.scenario.substeps) > 4e6;
  // The figures are drawn from the rows kept in memory (docs/figures.md#from-memory).
  const bool figures = !no_plots && !no_timeseries;
  SeriesColumns series;
  RunOutputOptions options;
  options.timeseries = !no_timeseries;
  options.series = figures ? &series : nullptr;
  const RunResult r = run_and_write(ls, dir, options, nullptr, long_run ? &progress : nullptr);
  if (long_run && tty) std::cerr << "\r" << std::string(40, ' ') << "\r";
  print_summary(ls, r, dir, !no_timeseries);
  if (!no_plots) {
    if (no_timeseries) {
      fmt::print("  figures         none (--no-timeseries: figures need the time series)\n");
    } else if (plot_run_safe(dir, ls.scenario, series)) {
      fmt::print("  figures         {}/figures/ (PNG and SVG)\n", dir.string());
    }
  }
  series = SeriesColumns{};  // drawn: free the rows
  // Also after a divergence (exit 3): the page shows the samples up to it.
  print_html_line(write_html_safe(dir, no_html));
  return r.status == RunStatus::kOk ? kExitOk : kExitDiverged;
}

std::optional<Vec6> parse_delta(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::string s = text;
  for (char& ch : s) {
    if (ch == '[' || ch == ']') ch = ' ';
  }
  std::vector<double> vals;
  std::size_t pos = 0;
  while (pos <= s.size()) {
    const std::size_t comma = s.find(',', pos);
    const std::string part =
        s.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    bool only_space = end != part.c_str();
    for (const char* p = end; only_space && *p; ++p)
      only_space = std::isspace(static_cast<unsigned char>(*p));
    if (!only_space || !std::isfinite(v) || v < 0.0) {
      throw InputError("--delta " + text, "",
                       fmt::format("expected a non-negative number or 6 of them "
                                   "(x, y, z, phi, theta, psi), got '{}'",
                                   part));
    }
    vals.push_back(v);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  if (vals.size() == 1) return Vec6::Constant(vals[0]);
  if (vals.size() != 6) {
    throw InputError("--delta " + text, "",
                     fmt::format("expected 1 or 6 values, got {}", vals.size()));
  }
  Vec6 d;
  for (int i = 0; i < 6; ++i) d[i] = vals[static_cast<std::size_t>(i)];
  return d;
}

int cmd_check(const std::string& spec, const std::vector<std::string>& sets,
              const std::string& controller, const std::string& delta_text) {
  const std::optional<Vec6> delta = parse_delta(delta_text);
  const LoadedScenario ls = load(spec, sets, controller);
  const Scenario& sc = ls.scenario;
  const TheoryReport rep = check_theory(sc, delta);
  fmt::print("{} — theory checks for {} (docs/controller.md#theory-checks-check)\n", ls.name,
             to_string(sc.controller.type));
  for (const Condition& c : rep.conditions) {
    fmt::print("  [{}] {}: {}\n", c.holds ? " ok " : "FAIL", c.name, c.value);
  }
  const char* sym[6] = {"x", "y", "z", "phi", "theta", "psi"};
  fmt::print("  disturbance-derivative bound delta ({}):\n   ",
             rep.delta_from_scenario ? "from the scenario's disturbances: sum |a*w| over sines"
                                     : "from --delta");
  for (int i = 0; i < 6; ++i) {
    fmt::print(" {} {}", sym[i],
               std::isfinite(rep.delta[i]) ? fmt::format("{:.4g}", rep.delta[i]) : "unbounded");
  }
  fmt::print("\n");
  if (!rep.delta.allFinite()) {
    fmt::print(
        "  note: a step disturbance has no bounded derivative, so eq. (24) gives no finite "
        "bound on those axes; pass --delta V to assume one\n");
  }
  if (rep.has_bound) {
    fmt::print(
        "  eq. (24) lower bound on lambda1, and when the adaptive lambda1 first exceeds it:\n");
    for (int i = 0; i < 6; ++i) {
      std::string bound, met;
      if (std::isnan(rep.bound[i])) {
        bound = "none (epsilon <= 4)";
      } else if (!std::isfinite(rep.bound[i])) {
        bound = "unbounded";
      } else {
        bound = fmt::format("{:.3f}", rep.bound[i]);
      }
      const auto& m = rep.met_at[static_cast<std::size_t>(i)];
      if (m) {
        met = fmt::format("met at t = {:.2f} s", *m);
      } else if (rep.diverged) {
        met = fmt::format("not met before the run diverged at t = {:.3f} s (max lambda1 {:.3f})",
                          rep.diverged_at, rep.lambda1_max[i]);
      } else {
        met = fmt::format("not met within {:g} s (max lambda1 {:.3f})", sc.duration,
                          rep.lambda1_max[i]);
      }
      fmt::print("    {:<6} lambda1 > {:<10} {}\n", sym[i], bound, met);
    }
  } else if (!rep.bound_note.empty()) {
    fmt::print("  {}\n", rep.bound_note);
  } else {
    fmt::print("  eq. (24) applies to astsmc only (its lambda2 follows eq. 22)\n");
  }
  const bool ok = rep.all_hold();
  fmt::print("  verdict: {}\n",
             ok ? "every condition holds" : "a condition fails: the proof does not apply");
  return ok ? kExitOk : kExitCheckFailed;
}

}  // namespace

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
  reproduce->add_flag("--full", rep.full,
                      "keep everything: full-rate time series, SVG figures and the figures' "
                      "data files (about 450 MB instead of about 17 MB)");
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
      fmt::print("{}", to_yaml(load(scenario, sets, controller).scenario));
      return kExitOk;
    }
    if (*check) return cmd_check(scenario, sets, controller, delta);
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
