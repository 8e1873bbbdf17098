// study::run_all's RunOptions (study/compare.hpp): each run's series kept in memory only when
// asked, its CSV thinned at the stride asked, the results those of a plain run.
#include <gtest/gtest.h>

#include <sstream>

#include "quadtwist/io/series.hpp"
#include "quadtwist/study/compare.hpp"
#include "test_util.hpp"

namespace quadtwist::test {
namespace {

namespace fs = std::filesystem;

std::size_t lines(const fs::path& p) {
  std::stringstream ss(read_text(p));
  std::size_t n = 0;
  for (std::string l; std::getline(ss, l);) ++n;
  return n;
}

TEST(RunOptions, SeriesKeptOnlyWhenAskedAndCsvThinned) {
  const fs::path root = fresh_dir("run_options");
  const LoadedScenario base = load_scenario("paper-deadband", {"duration=1"});
  std::vector<study::RunRecord> plain = study::comparison_runs(base, {"astsmc", "pid"}, root / "a");
  study::run_all(plain, true, 2);
  for (const study::RunRecord& r : plain) EXPECT_EQ(r.series, nullptr) << r.label;

  std::vector<study::RunRecord> kept = study::comparison_runs(base, {"astsmc", "pid"}, root / "b");
  study::RunOptions o;
  o.every = 10;
  o.keep_series = true;
  study::run_all(kept, o, 2);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const study::RunRecord& r = kept[i];
    ASSERT_NE(r.series, nullptr) << r.label;
    EXPECT_EQ(static_cast<std::int64_t>(r.series->rows()), base.scenario.samples());
    // The full series in memory is the plain run's file; the file keeps every 10th row.
    const SeriesColumns full = read_series(plain[i].dir / "timeseries.csv");
    EXPECT_EQ(full.rows(), r.series->rows());
    EXPECT_EQ(full.row_line(full.rows() - 1), r.series->row_line(r.series->rows() - 1));
    EXPECT_EQ(lines(r.dir / "timeseries.csv"), 1 + (r.series->rows() + 9) / 10);
    EXPECT_EQ(read_text(r.dir / "summary.json"), read_text(plain[i].dir / "summary.json"));
    EXPECT_EQ(r.result.metrics.axes[0].rmse, plain[i].result.metrics.axes[0].rmse);
  }
}

}  // namespace
}  // namespace quadtwist::test
