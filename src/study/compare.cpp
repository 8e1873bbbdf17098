// quadtwist — runs side by side (study/compare.hpp).
#include "quadtwist/study/compare.hpp"

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include "quadtwist/io/run_output.hpp"
#include "quadtwist/study/executor.hpp"

namespace quadtwist::study {

void run_all(std::vector<RunRecord>& runs, bool timeseries, int jobs, const RunDone& done) {
  RunOptions o;
  o.timeseries = timeseries;
  run_all(runs, o, jobs, done);
}

void run_all(std::vector<RunRecord>& runs, const RunOptions& options, int jobs,
             const RunDone& done) {
  std::atomic<std::size_t> finished{0};
  std::mutex m;
  parallel_for(runs.size(), jobs, [&](std::size_t i) {
    RunRecord& r = runs[i];
    std::shared_ptr<SeriesColumns> kept;
    if (options.keep_series) kept = std::make_shared<SeriesColumns>();
    r.result =
        run_and_write(r.loaded, r.dir,
                      RunOutputOptions{options.timeseries, options.every, kept.get()}, &r.windows);
    r.series = std::move(kept);
    const std::size_t n = ++finished;
    if (done) {
      std::lock_guard lock(m);
      done(r, n);
    }
  });
}

double steady_rmse_norm(const RunRecord& r) {
  const RunMetrics& m = r.result.metrics;
  if (r.result.status != RunStatus::kOk || m.steady_samples == 0) {
    return std::numeric_limits<double>::infinity();
  }
  return std::sqrt(m.axes[0].rmse_steady * m.axes[0].rmse_steady +
                   m.axes[1].rmse_steady * m.axes[1].rmse_steady +
                   m.axes[2].rmse_steady * m.axes[2].rmse_steady);
}

std::vector<RunRecord> comparison_runs(const LoadedScenario& base,
                                       const std::vector<std::string>& controllers,
                                       const std::filesystem::path& out) {
  std::vector<RunRecord> runs;
  for (const ControllerName& c : parse_controller_names(controllers, "--controllers", "")) {
    RunRecord r;
    r.label = c.name;
    r.scenario = base.name;
    r.loaded = with_controller(base, c);
    r.dir = out / c.file_name();
    runs.push_back(std::move(r));
  }
  if (runs.empty()) throw InputError("--controllers", "", "give at least one controller");
  return runs;
}

}  // namespace quadtwist::study
