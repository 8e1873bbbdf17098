// The comparison writers (include/quadtwist/report/comparison.hpp) on hand-made records:
// the column order, a diverged run's empty CSV cells / JSON nulls / "—" table cells,
// RFC 4180 quoting of a label with a comma, and the steady RMSE norm.
#include "quadtwist/report/comparison.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace quadtwist::report {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

study::RunRecord record(const std::string& label, bool ok) {
  study::RunRecord r;
  r.label = label;
  r.scenario = "paper";
  r.dir = "/tmp/x/" + label;
  r.result.status = ok ? RunStatus::kOk : RunStatus::kDiverged;
  r.result.diverged_at = ok ? 0.0 : 1.25;
  r.result.metrics.steady_samples = ok ? 10 : 0;
  r.result.metrics.axes[0].rmse_steady = 3.0;
  r.result.metrics.axes[1].rmse_steady = 4.0;
  r.result.metrics.axes[2].rmse_steady = 12.0;
  if (ok) r.result.metrics.settling_time = 2.5;
  r.result.has_gains = false;
  return r;
}

TEST(ComparisonReport, SteadyRmseNormIsTheNormOfThePositionAxes) {
  EXPECT_DOUBLE_EQ(study::steady_rmse_norm(record("a", true)), 13.0);  // 3-4-12 → 13
  EXPECT_TRUE(std::isinf(study::steady_rmse_norm(record("a", false))));
}

TEST(ComparisonReport, WritesCsvJsonAndMarkdown) {
  const fs::path dir =
      fs::temp_directory_path() / "quadtwist_test" / ("report_cmp_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_comparison(dir, "T", {record("astsmc", true), record("a,b", false)});

  const std::string csv = slurp(dir / "comparison.csv");
  std::istringstream lines(csv);
  std::string header, ok_row, bad_row;
  std::getline(lines, header);
  std::getline(lines, ok_row);
  std::getline(lines, bad_row);
  EXPECT_EQ(header.rfind("label,scenario,controller,status,diverged_at,settling_time,rise_time,"
                         "rmse_steady_norm,rmse_x,rmse_steady_x,iae_x,",
                         0),
            0u)
      << header;
  EXPECT_TRUE(header.ends_with(",lambda1_final_max,events_thrust_floor,events_asin_clamp,dir"));
  EXPECT_EQ(ok_row.rfind("astsmc,paper,astsmc,ok,,2.5,,13,0,3,0,", 0), 0u) << ok_row;
  EXPECT_EQ(bad_row.rfind("\"a,b\",paper,astsmc,diverged,1.25,,,,0,,0,", 0), 0u) << bad_row;

  const auto j = nlohmann::json::parse(slurp(dir / "comparison.json"));
  EXPECT_EQ(j["title"], "T");
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_TRUE(j["rows"][1]["rmse_steady_norm"].is_null());
  EXPECT_TRUE(j["rows"][1]["settling_time"].is_null());
  EXPECT_EQ(j["rows"][1]["diverged_at"], 1.25);
  EXPECT_DOUBLE_EQ(j["rows"][0]["rmse_steady_norm"].get<double>(), 13.0);

  const std::string md = slurp(dir / "comparison.md");
  EXPECT_EQ(md.rfind("# T\n\n| run | status |", 0), 0u) << md;
  EXPECT_NE(md.find("| astsmc | ok | 2.500 | — | 13 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| a,b | diverged at 1.250 s | — | — | — |"), std::string::npos) << md;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadtwist::report
