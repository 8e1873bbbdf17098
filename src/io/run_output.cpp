#include "quadtwist/io/run_output.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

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
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError("--out " + dir.string(), "",
                     fmt::format("the directory is not writable: {}", std::strerror(errno)));
  }
  // Figures of an earlier run in this directory would no longer match its files.
  fs::remove_all(dir / "figures", ec);
  RunResult r;
  if (!timeseries) {
    fs::remove(dir / "timeseries.csv", ec);  // never leave a stale series beside a new summary
    r = simulate(ls.scenario, nullptr, progress, extra);
  } else {
    // Columns of quantities a controller does not have stay empty
    // (docs/metrics.md#outputs-of-a-run).
    const auto probe = make_controller(ls.scenario.controller);
    CsvSink csv(dir / "timeseries.csv", probe->has_surface(), probe->has_gains(),
                layers_of(ls.scenario));
    r = simulate(ls.scenario, &csv, progress, extra);
    csv.finish();
  }
  write_file_atomic(dir / "scenario.yaml", to_yaml(ls.scenario));
  write_file_atomic(dir / "summary.json",
                    summary_json(ls.scenario, r, {ls.name, ls.source, QUADTWIST_VERSION}));
  return r;
}

}  // namespace quadtwist
