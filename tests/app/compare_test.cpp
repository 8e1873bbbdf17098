// `quadtwist compare`: rows equal the individual runs; parallel equals sequential.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.hpp"

namespace quadtwist::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json load_json(const fs::path& p) { return json::parse(read_text(p)); }

TEST(Compare, ParallelAndSequentialAreBitIdentical) {
  const fs::path d = fresh_dir("compare_par");
  const std::string common =
      "compare paper-deadband --controllers astsmc,stsmc,smc,pid --no-plots --no-html --set "
      "duration=4";
  const auto seq = run_cli(common + " --jobs 1 --out '" + (d / "seq").string() + "'");
  const auto par = run_cli(common + " --jobs 2 --out '" + (d / "par").string() + "'");
  ASSERT_EQ(seq.exit_code, 0) << seq.err;
  ASSERT_EQ(par.exit_code, 0) << par.err;
  for (const char* c : {"astsmc", "stsmc", "smc", "pid"}) {
    for (const char* f : {"timeseries.csv", "summary.json", "scenario.yaml"}) {
      const std::string a = read_text(d / "seq" / c / f), b = read_text(d / "par" / c / f);
      ASSERT_FALSE(a.empty()) << c << "/" << f;
      EXPECT_EQ(a, b) << c << "/" << f << " differs between --jobs 1 and --jobs 2";
    }
  }
  // The comparison tables differ only in the directories they name.
  json js = load_json(d / "seq" / "comparison.json"), jp = load_json(d / "par" / "comparison.json");
  ASSERT_EQ(js["rows"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    js["rows"][i].erase("dir");
    jp["rows"][i].erase("dir");
  }
  EXPECT_EQ(js, jp);
}

TEST(Compare, RowsEqualTheIndividualRunsSummaries) {
  const fs::path d = fresh_dir("compare_rows");
  const auto cmp = run_cli(
      "compare paper-deadband --controllers smc,astsmc --no-plots --no-html --no-timeseries "
      "--set duration=4 --out '" +
      (d / "cmp").string() + "'");
  ASSERT_EQ(cmp.exit_code, 0) << cmp.err;
  const json rows = load_json(d / "cmp" / "comparison.json")["rows"];
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["controller"], "smc");
  EXPECT_EQ(rows[1]["controller"], "astsmc");
  for (const json& row : rows) {
    const std::string c = row["controller"];
    const auto single = run_cli("run paper-deadband --controller " + c +
                                " --no-plots --no-html --no-timeseries --set duration=4 --out '" +
                                (d / c).string() + "'");
    ASSERT_EQ(single.exit_code, 0) << single.err;
    const json m = load_json(d / c / "summary.json")["metrics"];
    EXPECT_EQ(row["settling_time"], m["settling_time"]);
    EXPECT_EQ(row["rise_time"], m["rise_time"]);
    for (const char* a : {"x", "y", "z", "phi", "theta", "psi"}) {
      EXPECT_EQ(row[std::string("rmse_") + a], m["axes"][a]["rmse"]) << a;
      EXPECT_EQ(row[std::string("rmse_steady_") + a], m["axes"][a]["rmse_steady"]) << a;
      EXPECT_EQ(row[std::string("iae_") + a], m["axes"][a]["iae"]) << a;
    }
    for (const char* u : {"u1", "u2", "u3", "u4"}) {
      EXPECT_EQ(row[std::string("chattering_") + u], m["chattering"][u]) << u;
      EXPECT_EQ(row[std::string("energy_") + u], m["energy"][u]) << u;
    }
  }
  // The CSV and Markdown tables carry one line per controller.
  const std::string csv = read_text(d / "cmp" / "comparison.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  const std::string md = read_text(d / "cmp" / "comparison.md");
  EXPECT_NE(md.find("| smc |"), std::string::npos);
  EXPECT_NE(md.find("| astsmc |"), std::string::npos);
}

TEST(Compare, BadControllerListIsBadInput) {
  const fs::path d = fresh_dir("compare_bad");
  for (const char* list : {"astsmc,lqr", "smc,smc", ","}) {
    const auto r = run_cli(std::string("compare paper --no-plots --no-html --controllers '") +
                           list + "' --out '" + (d / "x").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << list;
    EXPECT_NE(r.err.find("--controllers"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(d / "x" / "comparison.json"));
}

}  // namespace
}  // namespace quadtwist::test
