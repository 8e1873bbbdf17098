// quadtwist — the one gnuplot driver. Every figure of the tool (a run's, a comparison's, a
// campaign's, a tuning's) is drawn through it: gnuplot is started with posix_spawn (no
// shell, so no file name is ever parsed as shell text), the script goes to its standard
// input and the data it plots are files the script names.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace quadtwist::plot {

/// The gnuplot executable: $QUADTWIST_GNUPLOT when set (nullopt if not executable), else the
/// first `gnuplot` on PATH; nullopt when there is none.
[[nodiscard]] std::optional<std::string> find_gnuplot();

struct GnuplotRun {
  bool started = false;  ///< gnuplot was found and started
  int exit_code = -1;    ///< its exit status (-1: did not exit normally or did not start)
  [[nodiscard]] bool ok() const { return started && exit_code == 0; }
};

/// Runs `gnuplot` on `script` (written to its standard input). Its standard output and
/// error go to `log` (created or truncated), or are discarded when `log` is empty.
GnuplotRun run_gnuplot(const std::string& gnuplot, std::string_view script,
                       const std::filesystem::path& log = {});

/// A string as a gnuplot single-quoted literal: a quote inside is written twice; control
/// characters (a newline would end the command) are left out.
[[nodiscard]] std::string quote(std::string_view s);

}  // namespace quadtwist::plot
