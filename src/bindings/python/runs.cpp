// quadtwist Python module — runs and comparisons (runs.hpp).
#include "runs.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sstream>
#include <utility>

#include "convert.hpp"
#include "quadtwist/control/controller.hpp"
#include "quadtwist/html/report.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/run_output.hpp"
#include "quadtwist/report/comparison.hpp"
#include "quadtwist/report/figures.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "quadtwist/study/compare.hpp"
#include "quadtwist/study/controller_name.hpp"
#include "quadtwist/study/executor.hpp"

namespace quadtwist::python {

namespace fs = std::filesystem;

void warn_python(const std::string& text) {
  if (!text.empty() && PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 1) != 0) {
    throw py::error_already_set();
  }
}

py::object make_result_class(py::module_& m, const char* name, const char* doc) {
  const py::module_ builtins = py::module_::import("builtins");
  py::dict ns;
  ns["__module__"] = "quadtwist";
  ns["__doc__"] = doc;
  py::object cls = builtins.attr("type")(name, py::make_tuple(builtins.attr("dict")), ns);
  m.attr(name) = cls;
  return cls;
}

namespace {

/// Every logged row, column by column, in vectors this module owns (they move into numpy).
class ArrayRecorder final : public RowSink {
 public:
  ArrayRecorder(const LayerRow& layers, bool has_surface, bool has_gains, std::size_t rows)
      : layers_(layers),
        has_surface_(has_surface),
        has_gains_(has_gains),
        names_(timeseries_columns(layers)),
        columns_(names_.size()),
        row_(names_.size()) {
    for (auto& c : columns_) c.reserve(rows);
  }
  void on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) override {
    on_sample(k, t, x, c, layers_);
  }
  void on_sample(std::int64_t /*k*/, double t, const Vec12& x, const ControlOutput& c,
                 const LayerRow& layers) override {
    LayerRow l = layers;  // the groups are those the columns were made for
    l.wind_on = layers_.wind_on;
    l.rotors_on = layers_.rotors_on;
    l.sensors_on = layers_.sensors_on;
    row_values(t, x, c, l, has_surface_, has_gains_, row_.data());
    for (std::size_t i = 0; i < row_.size(); ++i) columns_[i].push_back(row_[i]);
  }
  [[nodiscard]] const std::vector<std::string>& names() const noexcept { return names_; }
  std::vector<std::vector<double>>& columns() noexcept { return columns_; }

 private:
  LayerRow layers_;
  bool has_surface_, has_gains_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::vector<double> row_;
};

struct Prepared {
  LoadedScenario ls;
  std::unique_ptr<ArrayRecorder> recorder;  // null: no time series
  RunResult result;
};

Prepared prepare(LoadedScenario ls, bool timeseries) {
  Prepared p;
  p.ls = std::move(ls);
  if (timeseries) {
    const Scenario& sc = p.ls.scenario;
    const auto probe = make_controller(sc.controller);
    const auto rows = static_cast<std::size_t>((sc.samples() + sc.decimation - 1) / sc.decimation);
    p.recorder = std::make_unique<ArrayRecorder>(layers_of(sc), probe->has_surface(),
                                                 probe->has_gains(), rows);
  }
  return p;
}

/// Simulates (no Python object is touched: callable without the GIL).
void simulate_prepared(Prepared& p) { p.result = simulate(p.ls.scenario, p.recorder.get()); }

Run finish(Prepared& p) {
  Run run;
  run.name = p.ls.name;
  run.controller = std::string(to_string(p.ls.scenario.controller.type));
  run.status = p.result.status == RunStatus::kOk ? "ok" : "diverged";
  run.loaded = std::make_shared<const LoadedScenario>(p.ls);
  run.has_timeseries = p.recorder != nullptr;
  run.summary = json_loads(
      summary_json(p.ls.scenario, p.result, {p.ls.name, p.ls.source, QUADTWIST_VERSION}));
  if (p.recorder) {
    run.columns = p.recorder->names();
    auto& cols = p.recorder->columns();
    for (std::size_t i = 0; i < cols.size(); ++i) {
      run.timeseries[py::str(run.columns[i])] = to_numpy(std::move(cols[i]));
    }
    p.recorder.reset();
  }
  return run;
}

/// What a comparison flew, for Comparison.write_report.
struct ComparisonData {
  LoadedScenario base;
  std::vector<std::string> names;
  bool timeseries = true;
  int jobs = 0;
};

py::handle g_comparison;  // quadtwist.Comparison (alive as long as the module)

/// The folder `quadtwist compare --out DIR` writes, then report.html; the runs flown again
/// (deterministic) with the CLI's code.
std::string write_comparison_report(const py::object& self, const fs::path& dir, bool plots) {
  const auto data = self.attr("_data").cast<std::shared_ptr<ComparisonData>>();
  std::ostringstream warn;
  html::ReportResult page;
  {
    py::gil_scoped_release nogil;
    std::vector<study::RunRecord> runs = study::comparison_runs(data->base, data->names, dir);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) {
      throw InputError("write_report " + dir.string(), "", "cannot create the directory");
    }
    study::RunOptions options;
    options.timeseries = data->timeseries;
    options.keep_series = plots && data->timeseries;  // figures from memory
    study::run_all(runs, options, data->jobs);
    const std::string title = data->base.name + ": controller comparison";
    report::write_comparison(dir, title, runs);
    if (plots && data->timeseries) {
      std::vector<const study::RunRecord*> p;
      for (const study::RunRecord& r : runs) p.push_back(&r);
      (void)report::run_figures_parallel(p, data->jobs, &warn);
      (void)report::comparison_figures(dir, "compare", title, runs, &warn);
    }
    page = html::write_report(dir, &warn);
  }
  warn_python(warn.str());
  return page.html.string();
}

}  // namespace

/// The files `quadtwist run` writes, then report.html (docs/report-html.md). The scenario is
/// flown again, deterministically, with the CLI's writer, so the files are byte for byte the
/// CLI's. A missing plotting library is one Python warning. Returns the page's path.
std::string write_run_report(const Run& r, const std::filesystem::path& dir) {
  std::ostringstream warn;
  html::ReportResult page;
  {
    py::gil_scoped_release nogil;
    (void)run_and_write(*r.loaded, dir, r.has_timeseries);
    page = html::write_report(dir, &warn);
  }
  warn_python(warn.str());
  return page.html.string();
}

Run run_source(const py::object& source, const py::object& set,
               const std::optional<std::string>& controller, bool timeseries) {
  Prepared p = prepare(load_source(source, set, controller), timeseries);
  {
    py::gil_scoped_release nogil;
    simulate_prepared(p);
  }
  return finish(p);
}

py::object compare(const py::object& source, const py::object& controllers, const py::object& set,
                   bool timeseries, int jobs) {
  auto data = std::make_shared<ComparisonData>();
  if (controllers.is_none()) {
    data->names = study::controller_type_list();
  } else {
    data->names = to_strings(controllers, "controllers: expected a list of controller types");
  }
  data->base = load_source(source, set, std::nullopt);
  data->timeseries = timeseries;
  data->jobs = jobs;
  // The library's runs of `quadtwist compare` (names checked with its messages), flown here
  // into numpy arrays instead of folders.
  const std::vector<study::RunRecord> recs = study::comparison_runs(data->base, data->names, {});
  std::vector<Prepared> runs;
  runs.reserve(recs.size());
  for (const study::RunRecord& r : recs) runs.push_back(prepare(r.loaded, timeseries));
  {
    py::gil_scoped_release nogil;
    study::parallel_for(runs.size(), jobs, [&](std::size_t i) { simulate_prepared(runs[i]); });
  }
  py::object out = g_comparison();
  for (std::size_t i = 0; i < runs.size(); ++i)
    out[py::str(data->names[i])] = py::cast(finish(runs[i]));
  out.attr("_data") = py::cast(data);
  return out;
}

void bind_runs(py::module_& m) {
  py::class_<ComparisonData, std::shared_ptr<ComparisonData>>(m, "_ComparisonData");
  g_comparison =
      make_result_class(m, "Comparison",
                        "The result of compare(): a dict controller name -> Run, in the order "
                        "asked, with write_report(dir).")
          .release();
  g_comparison.attr("write_report") = py::cpp_function(
      &write_comparison_report, py::name("write_report"), py::is_method(g_comparison),
      py::arg("dir"), py::kw_only(), py::arg("plots") = true,
      R"doc(Writes what `quadtwist compare --out DIR` writes: one run folder per controller,
comparison.csv/.json/.md, the figures (plots=True, when the runs recorded time series and
gnuplot is installed) and report.html (docs/report-html.md). The runs are flown again with the
CLI's code (deterministic: the files hold this comparison's numbers). Returns the path of
report.html; a missing gnuplot or plotting library is a UserWarning.)doc");
}

}  // namespace quadtwist::python
