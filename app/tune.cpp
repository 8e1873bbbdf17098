// quadtwist CLI — `tune` (docs/tuning.md): progress on stderr, Ctrl-C and the console lines
// around the library's tuning driver (study/tuning.hpp) and its writers (report/tuning.hpp).
#include "tune.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <iostream>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/report/tuning.hpp"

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

}  // namespace

tune::Executor study_executor(int jobs) { return study::tuning_executor(jobs); }

TunedController run_tuning(const tune::Tuning& t, const tune::ControllerTuning& ct, int jobs,
                           bool quiet, const std::atomic<bool>* stop) {
  TuneProgress progress(ct.controller, t.optimizer.max_evaluations, quiet);
  TunedController tc = study::run_tuning(
      t, ct, jobs, [&](std::size_t done, double best) { progress.tick(done, best); }, stop);
  progress.finish();
  return tc;
}

void write_tune_outputs(const fs::path& dir, const tune::Tuning& t, const TunedController& tc,
                        bool plots, int jobs) {
  report::write_tune_outputs(dir, t, tc, plots, jobs, &std::cerr);
}

void write_tuned_comparison(const fs::path& dir, const tune::Tuning& t,
                            const std::vector<TunedController>& tcs, bool plots, int jobs) {
  (void)jobs;
  report::write_tuned_comparison(dir, t, tcs, plots, &std::cerr);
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
