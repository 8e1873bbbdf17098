#include "quadtwist/io/run_output.hpp"

#include <fmt/format.h>

#include "quadtwist/io/results.hpp"

namespace quadtwist {

namespace fs = std::filesystem;

RunResult run_and_write(const LoadedScenario& ls, const fs::path& dir, bool timeseries,
                        RowSink* extra, const ProgressFn* progress) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("--out " + dir.string(), "",
                     fmt::format("cannot create the directory: {}",
                                 ec ? ec.message() : "a file of that name exists"));
  }
  RunResult r;
  if (!timeseries) {
    fs::remove(dir / "timeseries.csv", ec);  // never leave a stale series beside a new summary
    r = simulate(ls.scenario, extra, progress);
  } else {
    // Columns of quantities a controller does not have stay empty (SPEC §7).
    const auto probe = make_controller(ls.scenario.controller);
    CsvSink csv(dir / "timeseries.csv", probe->has_surface(), probe->has_gains());
    TeeSink tee({&csv, extra});
    r = simulate(ls.scenario, &tee, progress);
    csv.finish();
  }
  write_file_atomic(dir / "scenario.yaml", to_yaml(ls.scenario));
  write_file_atomic(dir / "summary.json",
                    summary_json(ls.scenario, r, {ls.name, ls.source, QUADTWIST_VERSION}));
  return r;
}

}  // namespace quadtwist
