// quadtwist Python module — runs: `run()` records the time series column by column straight
// into numpy arrays; `compare()` flies the library's comparison (study/compare.hpp) the same
// way; Run.write_report and Comparison.write_report write the CLI's files and report.html.
#pragma once

#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist::python {

namespace py = pybind11;

struct Run {
  std::string name;
  std::string controller;
  std::string status;
  py::object summary;
  py::dict timeseries;
  std::vector<std::string> columns;
  /// What was run, for write_report (the scenario is deterministic: re-running it gives the
  /// same samples, docs/python.md).
  std::shared_ptr<const LoadedScenario> loaded;
  bool has_timeseries = false;
};

/// See the docstrings in module.cpp.
std::string write_run_report(const Run& r, const std::filesystem::path& dir);
Run run_source(const py::object& source, const py::object& set,
               const std::optional<std::string>& controller, bool timeseries);
/// A quadtwist.Comparison (a dict controller name -> Run, with write_report).
py::object compare(const py::object& source, const py::object& controllers, const py::object& set,
                   bool timeseries, int jobs);

/// The dict subclasses of the results (quadtwist.Comparison, quadtwist.CampaignResult,
/// quadtwist.TuneResult): a plain dict whose `write_report(dir)` writes the CLI's folder.
/// Made once at import.
py::object make_result_class(py::module_& m, const char* name, const char* doc);
/// A warning text (possibly several lines) as one Python UserWarning.
void warn_python(const std::string& text);

void bind_runs(py::module_& m);

}  // namespace quadtwist::python
