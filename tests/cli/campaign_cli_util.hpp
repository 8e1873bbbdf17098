// Helpers of the `quadtwist campaign` CLI tests (campaign_cli_test.cpp,
// campaign_resume_cli_test.cpp): a small campaign file, the output tree, spawned children that can
// be killed mid-write.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli/output_files.hpp"
#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/metrics/named.hpp"
#include "test_util.hpp"

extern char** environ;

namespace quadtwist::campaign_cli {

namespace fs = std::filesystem;
using nlohmann::json;
using test::contains;
using test::q;

// Short flights: 2 s with the steady window from 1 s, on the ideal-world dead-band preset.
inline const std::string kSets = "--set duration=2 --set metrics.steady_after=1";
inline const std::vector<std::string> kSetsV = {"duration=2", "metrics.steady_after=1"};

/// Two controllers, a scalar, a scaled vector, a vector, two single elements; pid diverges
/// on the flights that draw kp[0] = 3000.
inline std::string campaign_yaml(int flights, const std::string& mass = "[1.0, 0.1]") {
  return "# a test campaign\ncampaign:\n  base: paper-deadband\n  flights: " +
         std::to_string(flights) +
         "\n  seed: 5\n  controllers: [astsmc, pid]\n  vary:\n"
         "    vehicle.mass: {normal: " +
         mass +
         ", min: 0.7, max: 1.3}\n"
         "    vehicle.inertia: {scale: {uniform: [0.8, 1.2]}}\n"
         "    initial_state.position: {uniform: [-0.3, 0.3]}\n"
         "    controller.beta1[0]: {choice: [0.5, 1, 2]}\n"
         "    controller.kp[0]: {choice: [6, 6, 6, 6, 3000]}\n"
         "  success: {steady_rmse_p: 0.5, max_tilt_deg: 25}\n";
}

inline test::CommandResult campaign(const std::string& args) {
  return test::run_cli("campaign " + args);
}

/// Every file under `dir` (relative path → bytes), figures/ left out unless `figures`.
inline std::map<std::string, std::string> tree(const fs::path& dir, bool figures = false) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).generic_string();
    if (!figures && rel.starts_with("figures/")) continue;
    out[rel] = test::read_text(e.path());
  }
  return out;
}

inline void expect_same_outputs(const fs::path& a, const fs::path& b) {
  const auto ta = tree(a), tb = tree(b);
  std::set<std::string> na, nb;
  for (const auto& [k, v] : ta) na.insert(k);
  for (const auto& [k, v] : tb) nb.insert(k);
  EXPECT_EQ(na, nb) << a << " vs " << b;
  for (const char* must : {"flights.csv", "summary.json", "report.md"}) {
    EXPECT_TRUE(ta.count(must)) << a / must;
  }
  for (const auto& [k, v] : ta) {
    const auto it = tb.find(k);
    if (it == tb.end()) continue;
    EXPECT_TRUE(v == it->second) << k << " differs between " << a << " and " << b;
  }
}

inline std::size_t line_count(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec)) return 0;
  return test::count_char(test::read_text(p), '\n');
}

/// Whole records in a partial file: distinct (flight, controller) of the lines that parse.
inline std::size_t whole_records(const fs::path& p) {
  std::set<std::pair<std::int64_t, std::string>> seen;
  for (const std::string& line : test::lines_of(test::read_text(p))) {
    const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("success")) {
      seen.insert({j.at("flight").get<std::int64_t>(), j.at("controller").get<std::string>()});
    }
  }
  return seen.size();
}

/// The CLI started in the background (stdout and stderr to files).
struct Child {
  pid_t pid = -1;
  fs::path out, err;
};

inline Child spawn(const std::vector<std::string>& args, const fs::path& log_dir) {
  Child c;
  c.out = log_dir / "child.out";
  c.err = log_dir / "child.err";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, c.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, c.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all = {QUADTWIST_BIN};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&c.pid, QUADTWIST_BIN, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  EXPECT_EQ(rc, 0);
  return c;
}

/// Waits until `file` holds at least `lines` lines; false if the child ended first.
inline bool wait_for_lines(const Child& c, const fs::path& file, std::size_t lines) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (line_count(file) >= lines) return true;
    int status = 0;
    if (waitpid(c.pid, &status, WNOHANG) == c.pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

inline int wait_exit(const Child& c) {
  int status = 0;
  waitpid(c.pid, &status, 0);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

inline std::vector<std::string> campaign_args(const fs::path& file, const fs::path& out) {
  return {"campaign",   file.string(), "--out", out.string(), "--jobs", "1",      "--quiet",
          "--no-plots", "--no-html",   "--set", kSetsV[0],    "--set",  kSetsV[1]};
}

inline std::string row_key(const test::Csv& csv, std::size_t r) {
  return csv.rows[r][csv.col("flight")] + "/" + csv.rows[r][csv.col("controller")];
}

inline double cell(const test::Csv& csv, std::size_t r, const std::string& col) {
  const std::size_t c = csv.col(col);
  EXPECT_LT(c, csv.header.size()) << col;
  double v = NAN;
  if (c < csv.header.size() && !csv.rows[r][c].empty()) {
    EXPECT_TRUE(test::parse_double(csv.rows[r][c], v));
  }
  return v;
}

// --- Threads -----------------------------------------------------------------------------

}  // namespace quadtwist::campaign_cli
