// The gnuplot driver (include/quadtwist/plot/gnuplot.hpp): no shell between us and gnuplot
// (file names with quotes and spaces are plain bytes), the script on standard input, the
// exit status and the log passed back, quoting of gnuplot string literals.
#include "quadtwist/plot/gnuplot.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace quadtwist::plot {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / "quadtwist_test" / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Gnuplot, QuoteDoublesQuotesAndDropsControlCharacters) {
  EXPECT_EQ(quote("plain"), "'plain'");
  EXPECT_EQ(quote("it's"), "'it''s'");
  EXPECT_EQ(quote("''"), "''''''");
  EXPECT_EQ(quote("a\nb\tc"), "'abc'");
  EXPECT_EQ(quote("λ1 ‖e‖"), "'λ1 ‖e‖'");  // UTF-8 passes unchanged
  EXPECT_EQ(quote(""), "''");
}

TEST(Gnuplot, FindHonoursTheEnvironmentVariable) {
  ASSERT_EQ(::setenv("QUADTWIST_GNUPLOT", "/nonexistent/gnuplot", 1), 0);
  EXPECT_FALSE(find_gnuplot().has_value());
  ASSERT_EQ(::setenv("QUADTWIST_GNUPLOT", "/bin/sh", 1), 0);
  EXPECT_EQ(find_gnuplot(), std::optional<std::string>("/bin/sh"));
  ::unsetenv("QUADTWIST_GNUPLOT");
}

TEST(Gnuplot, ScriptGoesToStandardInputWithoutAShell) {
  // /bin/sh stands in for gnuplot: it reads its script from standard input too. The quote
  // and the `$(...)` in the folder name must reach it as bytes, never as shell text.
  const fs::path dir = fresh("gnuplot_stdin") / "it's a $(dir)";
  fs::create_directories(dir);
  const fs::path log = dir / "log.txt";
  const GnuplotRun ok = run_gnuplot("/bin/sh", "echo drawn; echo oops >&2\n", log);
  EXPECT_TRUE(ok.started);
  EXPECT_EQ(ok.exit_code, 0);
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(slurp(log), "drawn\noops\n");
  const GnuplotRun bad = run_gnuplot("/bin/sh", "exit 3\n");
  EXPECT_TRUE(bad.started);
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_FALSE(bad.ok());
  const GnuplotRun none = run_gnuplot("/nonexistent/gnuplot", "");
  EXPECT_FALSE(none.ok());
  fs::remove_all(dir.parent_path());
}

TEST(Gnuplot, DrawsIntoAFolderWhoseNameHasAQuote) {
  const auto gp = find_gnuplot();
  if (!gp) GTEST_SKIP() << "no gnuplot";
  const fs::path dir = fresh("gnuplot_quote") / "it's a dir";
  fs::create_directories(dir);
  {
    std::ofstream data(dir / "xy.dat");
    data << "0 0\n1 1\n2 4\n";
  }
  const std::string script = "set terminal svg size 200,100\nset output " +
                             quote((dir / "fig.svg").string()) + "\nplot " +
                             quote((dir / "xy.dat").string()) + " using 1:2 with lines\n";
  const GnuplotRun run = run_gnuplot(*gp, script, dir / "gnuplot.log");
  EXPECT_TRUE(run.ok()) << slurp(dir / "gnuplot.log");
  EXPECT_NE(slurp(dir / "fig.svg").find("<svg"), std::string::npos);
  // A script error is an exit status, not silence.
  EXPECT_FALSE(run_gnuplot(*gp, "plot 'no such file.dat'\n", dir / "err.log").ok());
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace quadtwist::plot
