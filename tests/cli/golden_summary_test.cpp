// Golden regression of the `paper-deadband` summary (tests/data/golden/README.md): every
// number of "metrics", "events", "final_state" and the "status" must match the stored
// summary to 1e-9 relative or 1e-12 absolute.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <string>

#include "cli/output_files.hpp"
#include "test_util.hpp"

namespace quadtwist {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Lists the fields of `actual` that `golden` does not have (not a failure: a new metric
/// needs the golden file regenerated before it is covered).
void note_new_fields(const json& golden, const json& actual, const std::string& where) {
  if (!golden.is_object() || !actual.is_object()) return;
  for (const auto& [k, v] : actual.items()) {
    if (!golden.contains(k)) {
      std::cout << "note: " << where << "." << k
                << " is not in the golden file (regenerate it to cover it)\n";
    } else {
      note_new_fields(golden.at(k), v, where + "." + k);
    }
  }
}

/// Like test::expect_json_near, but fields only in `actual` are noted, not failed.
void expect_matches_golden(const json& golden, const json& actual, const std::string& where) {
  if (golden.is_object()) {
    ASSERT_TRUE(actual.is_object()) << where << ": " << actual.dump();
    for (const auto& [k, v] : golden.items()) {
      ASSERT_TRUE(actual.contains(k)) << where << "." << k << " disappeared";
      expect_matches_golden(v, actual.at(k), where + "." + k);
    }
    return;
  }
  test::expect_json_near(golden, actual, where);
}

TEST(GoldenSummary, PaperDeadbandMatchesTheStoredSummary) {
  const fs::path golden_path =
      fs::path(QUADTWIST_TEST_DATA) / "golden" / "paper-deadband.summary.json";
  ASSERT_TRUE(fs::exists(golden_path)) << golden_path;
  const json golden = test::read_json(golden_path);
  const test::TempDir dir("golden_paper_deadband");
  const test::CommandResult r = test::run_cli(
      "run paper-deadband --no-timeseries --no-plots --no-html --out " + test::q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json actual = test::read_json(dir / "out" / "summary.json");
  EXPECT_EQ(actual.at("status"), golden.at("status"));
  for (const char* key : {"metrics", "events", "final_state"}) {
    ASSERT_TRUE(golden.contains(key)) << key;
    expect_matches_golden(golden.at(key), actual.at(key), key);
    note_new_fields(golden.at(key), actual.at(key), key);
  }
}

// The comparison itself must be able to fail.
TEST(GoldenSummary, ComparisonDetectsAChange) {
  const json a = json::parse(R"({"m": {"x": 1.0, "y": null, "n": 3}})");
  const json b = json::parse(R"({"m": {"x": 1.000000002, "y": null, "n": 3}})");
  const json c = json::parse(R"({"m": {"x": 1.0000000001, "y": null, "n": 3}})");
  ::testing::TestPartResultArray failures;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
    expect_matches_golden(a, b, "b");
  }
  EXPECT_EQ(failures.size(), 1);
  ::testing::TestPartResultArray none;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &none);
    expect_matches_golden(a, c, "c");
  }
  EXPECT_EQ(none.size(), 0);
}

}  // namespace
}  // namespace quadtwist
