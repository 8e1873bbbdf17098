// The time series in memory and the CSV written at a stride (io/series.hpp, io/run_output.hpp):
// a thinned file is the full file with rows dropped, byte for byte; the CSV read back is the
// series in memory, value for value; a row formatted from memory is the file's line.
#include "quadtwist/io/series.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <sstream>

#include "quadtwist/io/results.hpp"
#include "quadtwist/io/run_output.hpp"
#include "test_util.hpp"

namespace quadtwist::test {
namespace {

namespace fs = std::filesystem;

/// The header and the data rows 0, every, 2·every, … of a CSV's text (what `reproduce` kept
/// by thinning the full-rate file afterwards).
std::string thinned(const std::string& text, int every) {
  std::stringstream in(text);
  std::string out, line;
  long long row = -1;  // the header is row -1
  while (std::getline(in, line)) {
    if (row < 0 || row % every == 0) out += line + '\n';
    ++row;
  }
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

/// Bitwise equal (NaN equals NaN).
bool same(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  }
  return true;
}

struct Case {
  const char* preset;
  std::vector<std::string> sets;
};

// The ideal world with the paper's law (s and λ columns), pid (blank s and λ), the realistic
// world (wind, rotor and sensor columns) and a decimated log.
const Case kCases[] = {
    {"paper-deadband", {"duration=1.5"}},
    {"paper-deadband", {"duration=1.5", "controller.type=pid"}},
    {"paper-realistic", {"duration=1.5"}},
    {"paper-deadband", {"duration=1.5", "output.decimation=3"}},
};

TEST(Series, ThinnedCsvIsTheFullFileThinned) {
  const fs::path root = fresh_dir("series_thin");
  int c = 0;
  for (const Case& k : kCases) {
    const LoadedScenario ls = load_scenario(k.preset, k.sets);
    const fs::path full = root / fmt::format("full{}", c);
    (void)run_and_write(ls, full, RunOutputOptions{true, 1, nullptr});
    const std::string text = read_text(full / "timeseries.csv");
    for (const int every : {1, 2, 7, 100, 100000}) {
      const fs::path dir = root / fmt::format("thin{}_{}", c, every);
      (void)run_and_write(ls, dir, RunOutputOptions{true, every, nullptr});
      EXPECT_EQ(read_text(dir / "timeseries.csv"), thinned(text, every))
          << k.preset << " case " << c << ", every " << every;
      // The summary sees every sample whatever the stride.
      EXPECT_EQ(read_text(dir / "summary.json"), read_text(full / "summary.json"));
    }
    ++c;
  }
}

TEST(Series, CsvReadBackIsTheSeriesInMemory) {
  const fs::path root = fresh_dir("series_read");
  int c = 0;
  for (const Case& k : kCases) {
    const LoadedScenario ls = load_scenario(k.preset, k.sets);
    const fs::path dir = root / fmt::format("run{}", c++);
    SeriesColumns mem;
    (void)run_and_write(ls, dir, RunOutputOptions{true, 1, &mem});
    const SeriesColumns file = read_series(dir / "timeseries.csv");
    ASSERT_EQ(file.names, mem.names) << k.preset;
    EXPECT_EQ(file.blank, mem.blank) << k.preset;
    ASSERT_EQ(file.values.size(), mem.values.size());
    ASSERT_GT(mem.rows(), 10u);
    for (std::size_t i = 0; i < mem.values.size(); ++i)
      EXPECT_TRUE(same(file.values[i], mem.values[i])) << k.preset << " column " << mem.names[i];
    // Formatting from memory gives back the file, line for line.
    const auto lines = lines_of(read_text(dir / "timeseries.csv"));
    ASSERT_EQ(lines.size(), mem.rows() + 1);
    EXPECT_EQ(lines[0], mem.header_line());
    for (std::size_t r = 0; r < mem.rows(); ++r) ASSERT_EQ(lines[r + 1], mem.row_line(r)) << r;
    EXPECT_EQ(mem.value_bytes(), mem.rows() * mem.columns() * 8);
  }
}

TEST(Series, KeptWithoutACsv) {
  const fs::path dir = fresh_dir("series_nocsv") / "run";
  const LoadedScenario ls = load_scenario("paper-deadband", {"duration=1"});
  SeriesColumns mem;
  (void)run_and_write(ls, dir, RunOutputOptions{false, 1, &mem});
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv"));
  // Rows k = 0 … N−1, one per logged sample.
  EXPECT_EQ(static_cast<std::int64_t>(mem.rows()), ls.scenario.samples());
  EXPECT_EQ(mem.names, timeseries_columns(layers_of(ls.scenario)));
}

TEST(Series, ReadingABadFileNamesIt) {
  const fs::path dir = fresh_dir("series_bad");
  EXPECT_THROW((void)read_series(dir / "missing.csv"), std::runtime_error);
  { std::ofstream(dir / "bad.csv") << "t,x\n0,1\n0.1,abc\n"; }
  try {
    (void)read_series(dir / "bad.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv line 3"), std::string::npos) << e.what();
  }
  { std::ofstream(dir / "short.csv") << "t,x\n0,1\n0.1\n"; }
  EXPECT_THROW((void)read_series(dir / "short.csv"), std::runtime_error);
}

}  // namespace
}  // namespace quadtwist::test
