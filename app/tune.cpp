// quadtwist CLI — `tune` (docs/tuning.md): the optimization of each controller on oneTBB threads,
// progress, Ctrl-C, and the runs made after it (default against tuned, on the nominal
// scenario, the evaluation set and the held-back validation set). The files are written by
// tune_report.cpp.
#include "tune.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>

#include "quadtwist/io/run_output.hpp"
#include "quadtwist/metrics/named.hpp"
#include "quadtwist/study/controller_name.hpp"
#include "quadtwist/study/executor.hpp"
#include "quadtwist/study/stats.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_tune_signal(int) { g_stop.store(true); }

/// Progress on stderr: evaluations done/budget, best objective, evaluations per second, ETA.
class TuneProgress {
 public:
  TuneProgress(std::string what, std::int64_t budget, bool quiet)
      : what_(std::move(what)),
        budget_(budget),
        quiet_(quiet),
        tty_(::isatty(2) != 0),
        t0_(std::chrono::steady_clock::now()) {}
  void tick(std::size_t done, double best) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const auto d = static_cast<std::int64_t>(done);
    if (d < budget_ && now - last_ < std::chrono::milliseconds(tty_ ? 500 : 5000)) return;
    last_ = now;
    const double secs = std::chrono::duration<double>(now - t0_).count();
    const double rate = secs > 0 ? static_cast<double>(d) / secs : 0.0;
    const double eta = rate > 0 ? static_cast<double>(budget_ - d) / rate : 0.0;
    std::cerr << fmt::format(
        "{}tune {}: {}/{} evaluations, best {:.6g}, {:.2f} evals/s, ETA {:.0f} s{}",
        tty_ ? "\r" : "", what_, d, budget_, best, rate, eta, tty_ ? "   " : "\n");
  }
  void finish() {
    if (!quiet_ && tty_) std::cerr << "\n";
  }

 private:
  std::string what_;
  std::int64_t budget_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point t0_, last_{};
};

std::size_t metric_index(const std::string& name) {
  const auto& n = metric_names();
  return static_cast<std::size_t>(std::find(n.begin(), n.end(), name) - n.begin());
}

}  // namespace

tune::Executor study_executor(int jobs) {
  return [jobs](std::size_t n, const std::function<void(std::size_t)>& task) {
    study::parallel_for(n, jobs, task);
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
    for (const std::string& m : t.objective.part_names())
      parts.push_back(r.metrics[metric_index(m)]);
    values.push_back(tune::score(t.objective, r.ok, r.diverged_at, duration, parts).value);
  }
  return tune::aggregate(t.aggregate_by, values);
}

SetStats set_stats(const tune::Tuning& t, const std::vector<FlightRecord>& recs, double duration) {
  SetStats s = study::flight_stats(recs, "", duration);
  s.objective = records_objective(t, recs, duration);
  return s;
}

TunedController run_tuning(const tune::Tuning& t, const tune::ControllerTuning& ct, int jobs,
                           bool quiet, const std::atomic<bool>* stop) {
  TunedController tc;
  tc.ct = ct;
  tc.default_x = tune::base_values(ct);
  const tune::Executor ex = study_executor(jobs);
  TuneProgress progress(ct.controller, t.optimizer.max_evaluations, quiet);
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
        progress.tick(i + 1, best);
      });
  progress.finish();
  tc.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  tc.interrupted = tc.opt.stopped;
  tc.best_x = tc.opt.f.empty() ? tc.default_x : tc.opt.x[tc.opt.best];
  return tc;
}

void measure(const tune::Tuning& t, TunedController& tc, const fs::path& dir, bool timeseries,
             int jobs) {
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
    r.dir = dir / "nominal" / (k == 0 ? "default" : "tuned");
  }
  study::parallel_for(2, jobs, [&](std::size_t k) {
    RunRecord& r = *recs[k];
    r.result = run_and_write(r.loaded, r.dir, timeseries, &r.windows);
  });
  tc.nominal_default_objective =
      tune::score(t.objective, tc.nominal_default.result, scs[0].duration).value;
  tc.nominal_tuned_objective =
      tune::score(t.objective, tc.nominal_tuned.result, scs[1].duration).value;
  // The flight sets: the same draws with the default and with the tuned values.
  const std::vector<std::string> tuned_sets = tune::parameter_sets(t, tc.ct, tc.best_x);
  auto fly_set = [&](const tune::FlightSet& fs_, SetComparison& sc) {
    if (fs_.nominal) return;
    sc.present = true;
    sc.def = campaign_variant(fs_.campaign, {{ctl, {}}});
    sc.tuned = campaign_variant(fs_.campaign, {{ctl, tuned_sets}});
    sc.def_runs = run_campaign_in_memory(sc.def, jobs, true);
    sc.tuned_runs = run_campaign_in_memory(sc.tuned, jobs, true);
    sc.def_objective = records_objective(t, sc.def_runs, fs_.campaign.duration);
    sc.tuned_objective = records_objective(t, sc.tuned_runs, fs_.campaign.duration);
  };
  fly_set(t.evaluation, tc.evaluation);
  fly_set(t.validation, tc.validation);
  tc.measured = true;
}

int cmd_tune(const TuneArgs& a) {
  tune::Tuning t = tune::load_tuning(a.file, a.sets, a.controllers);
  if (a.budget > 0) t.optimizer.max_evaluations = a.budget;  // --budget
  const fs::path out =
      a.out.empty() ? fs::path("results") / fs::path(a.file).stem() : fs::path(a.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    throw InputError("--out " + out.string(), "", "cannot create the directory");
  }
  g_stop.store(false);
  std::signal(SIGINT, on_tune_signal);
  std::signal(SIGTERM, on_tune_signal);
  // Several: --controllers, or the file's `tune.controllers` list.
  const bool several = !a.controllers.empty() || !t.file_controllers.empty();
  std::vector<TunedController> done;
  for (const tune::ControllerTuning& ct : t.tunings) {
    const fs::path dir =
        several ? out / study::ControllerName::controller_file_name(ct.controller) : out;
    if (!a.quiet) {
      std::cerr << fmt::format(
          "tune {}: {} parameters ({}), {} of at most {} evaluations × {} flight(s) of {} s, "
          "into {}\n",
          ct.controller, ct.parameters.size(), ct.parameters_from, t.optimizer.algorithm,
          t.optimizer.max_evaluations, t.evaluation.size(),
          t.evaluation.nominal ? parse_scenario(t.base_text, t.base_source, t.sets).duration
                               : t.evaluation.campaign.duration,
          dir.string());
    }
    TunedController tc = run_tuning(t, ct, a.jobs, a.quiet, &g_stop);
    if (!tc.interrupted) measure(t, tc, dir, !a.no_plots, a.jobs);
    write_tune_outputs(dir, t, tc, !a.no_plots && !tc.interrupted, a.jobs);
    if (tc.interrupted) {
      std::cerr << fmt::format(
          "tune {}: interrupted after {} evaluations; {} holds the best so far (tuned.yaml, "
          "history.csv, report.md; no comparisons)\n",
          ct.controller, tc.opt.f.size(), dir.string());
      return 130;
    }
    fmt::print(
        "{}: objective {:.6g} (default) -> {:.6g} (tuned) on the evaluation set; {} "
        "evaluations, {}; {}\n",
        ct.controller,
        tc.evaluation.present ? tc.evaluation.def_objective : tc.nominal_default_objective,
        tc.opt.f.empty() ? 0.0 : tc.opt.f[tc.opt.best], tc.opt.f.size(), tc.opt.nlopt_status,
        (dir / "tuned.yaml").string());
    if (tc.validation.present) {
      fmt::print("  validation ({} flights): {:.6g} (default) -> {:.6g} (tuned)\n",
                 tc.validation.tuned.flights, tc.validation.def_objective,
                 tc.validation.tuned_objective);
    }
    done.push_back(std::move(tc));
  }
  if (several) write_tuned_comparison(out, t, done, !a.no_plots, a.jobs);
  fmt::print("tune: report {}\n", (out / "report.md").string());
  print_html_line(write_html_safe(out, a.no_html));
  return kExitOk;
}

}  // namespace quadtwist::app
