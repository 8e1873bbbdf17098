// quadtwist_profile — a minimal driver for profilers (callgrind, perf, heaptrack): no
// benchmark calibration loop, just `repeat` runs of paper-deadband.
//
//   quadtwist_profile [CONTROLLER [DURATION_S [REPEAT [CSV_DIR]]]]
//
// With CSV_DIR, each run writes CSV_DIR/timeseries.csv through CsvSink (as `quadtwist run`
// does); without it, simulate(sc, nullptr).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench_common.hpp"
#include "quadtwist/io/results.hpp"

namespace qt = quadtwist;

int main(int argc, char** argv) {
  const std::string type_name = argc > 1 ? argv[1] : "astsmc";
  const double duration = argc > 2 ? std::strtod(argv[2], nullptr) : 20.0;
  const int repeat = argc > 3 ? std::atoi(argv[3]) : 1;
  const std::string csv_dir = argc > 4 ? argv[4] : "";

  qt::ControllerType type = qt::ControllerType::kAstsmc;
  for (auto t : {qt::ControllerType::kAstsmc, qt::ControllerType::kStsmc, qt::ControllerType::kSmc,
                 qt::ControllerType::kPid}) {
    if (qt::to_string(t) == type_name) type = t;
  }
  const qt::Scenario sc = quadtwist::bench::scenario(type, duration);
  std::int64_t samples = 0;
  for (int i = 0; i < repeat; ++i) {
    qt::RunResult r;
    if (csv_dir.empty()) {
      r = qt::simulate(sc, nullptr);
    } else {
      const auto probe = qt::make_controller(sc.controller);
      qt::CsvSink sink(std::filesystem::path(csv_dir) / "timeseries.csv", probe->has_surface(),
                       probe->has_gains());
      r = qt::simulate(sc, &sink);
      sink.finish();
    }
    if (r.status != qt::RunStatus::kOk) {
      std::fprintf(stderr, "diverged: %s\n", r.reason.c_str());
      return 3;
    }
    samples += r.samples_run;
  }
  std::printf("%s %g s x %d: %lld samples\n", type_name.c_str(), duration, repeat,
              static_cast<long long>(samples));
  return 0;
}
