// quadtwist — the Python module (docs/python.md): a thin layer over the library, not over the
// CLI's text. Scenarios load exactly as on the command line (presets, files, --set,
// --controller), runs record the time series column by column straight into numpy arrays
// (runs.cpp), campaigns and tunings run the library's experiment layer (studies.cpp), and the
// control law can be stepped from a Python plant (controller.cpp). See docs/python.md.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "controller.hpp"
#include "convert.hpp"
#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/plant/plant.hpp"
#include "runs.hpp"
#include "studies.hpp"

namespace py = pybind11;
using namespace quadtwist;
using namespace quadtwist::python;

namespace {

constexpr const char* kModuleDoc =
    R"doc(quadtwist — adaptive super-twisting sliding-mode control of a quadrotor.

A thin layer over the C++ library (the same code as the `quadtwist` command):

  presets()                                   the built-in presets, as (name, description)
  scenario(source, set=None, controller=None) the resolved scenario as a dict
  run(source, set=None, controller=None)      simulate; a Run with status, summary, timeseries
  Run.write_report(dir)                       its files and report.html, as `quadtwist run`
  compare(source, controllers=None, set=None) several controllers on one scenario
  campaign(source, set=None, jobs=0)         a Monte Carlo campaign: every flight's record
  tune(source, budget=None, controllers=None, jobs=0)
                                              tune controllers' gains (NLopt), as `quadtwist tune`
  RESULT.write_report(dir)                    compare(), campaign() and tune() results: the
                                              CLI's folder and its report.html
  Controller(source, set=None, controller=None)
                                              the control law, stepped from your own plant

`source` is a preset name, a scenario file path or a dict (the YAML as Python objects);
`set` is a list of "KEY=VALUE" strings as the CLI's --set takes them; `controller` is what
the CLI's --controller takes (astsmc, stsmc, smc, pid). Bad input raises ValueError
(quadtwist.InputError) with the message the CLI prints after "error: ". The GIL is released
while simulating.

State order (x, y, z, phi, theta, psi, vx, vy, vz, dphi, dtheta, dpsi); SI units, radians.
)doc";

}  // namespace

PYBIND11_MODULE(quadtwist, m) {
  m.doc() = kModuleDoc;
  m.attr("__version__") = QUADTWIST_VERSION;
  // docs/model.md#mujoco: whether plant.model: mujoco can be flown by this build.
  m.attr("has_mujoco") = quadtwist::mujoco_available();
  // ValueError with the CLI's one-line message (what the CLI prints after "error: ").
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  bind_runs(m);
  bind_studies(m);

  m.def(
      "presets",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const Preset& p : presets()) out.emplace_back(p.name, p.description);
        return out;
      },
      "The built-in presets as a list of (name, description).");

  m.def(
      "scenario",
      [](const py::object& source, const py::object& set,
         const std::optional<std::string>& controller) {
        return scenario_dict(load_source(source, set, controller).scenario);
      },
      py::arg("source"), py::arg("set") = py::none(), py::arg("controller") = py::none(),
      R"doc(The fully resolved scenario as a dict (what `quadtwist show` prints, as Python
objects). `source`: a preset name, a scenario file path or a dict; `set`: a list of
"KEY=VALUE" strings; `controller`: astsmc | stsmc | smc | pid. The dict is itself a
valid `source`.)doc");

  py::class_<Run>(m, "Run", "One simulated run.")
      .def_readonly("name", &Run::name, "scenario name")
      .def_readonly("controller", &Run::controller, "controller type")
      .def_readonly("status", &Run::status, "'ok' or 'diverged'")
      .def_readonly("summary", &Run::summary, "the dict of summary.json")
      .def_readonly("timeseries", &Run::timeseries,
                    "dict column name -> 1-D float64 numpy array, one value per logged row "
                    "(NaN where the CSV has an empty cell)")
      .def_readonly("columns", &Run::columns, "the column names in the CSV's order")
      .def("write_report", &write_run_report, py::arg("dir"),
           R"doc(Writes what `quadtwist run --out DIR` writes: DIR/timeseries.csv (when the run
recorded one), summary.json, scenario.yaml and report.html with the plotting library in
DIR/assets/ (docs/report-html.md). The scenario is flown again with the CLI's writer (runs
are deterministic: the files hold exactly this Run's numbers). Returns the path of
report.html. Without the plotting library the page keeps its tables, and a UserWarning says
so. Bad `dir` raises ValueError.)doc")
      .def("__repr__", [](const Run& r) {
        const std::size_t rows =
            r.columns.empty() ? 0 : py::len(r.timeseries[py::str(r.columns[0])]);
        return "<quadtwist.Run " + r.name + " " + r.controller + " " + r.status + ", " +
               std::to_string(rows) + " rows>";
      });

  m.def("run", &run_source, py::arg("source"), py::arg("set") = py::none(),
        py::arg("controller") = py::none(), py::kw_only(), py::arg("timeseries") = true,
        R"doc(Simulates a scenario (as `quadtwist run`) and returns a Run: status, summary
(summary.json as a dict) and timeseries (dict of numpy arrays by the CSV's column names,
every `output.decimation`-th sample). timeseries=False records none. The GIL is released
while simulating.)doc");

  m.def("compare", &compare, py::arg("source"), py::arg("controllers") = py::none(),
        py::arg("set") = py::none(), py::kw_only(), py::arg("timeseries") = true,
        py::arg("jobs") = 0,
        R"doc(Runs several controllers (default astsmc, stsmc, smc, pid) on the identical
scenario, on up to `jobs` threads (0 = all cores), and returns a Comparison: a dict
controller -> Run (each Run equals run(source, set, controller=c)) whose write_report(dir)
writes the folder of `quadtwist compare`.)doc");

  m.def("campaign", &campaign_run, py::arg("source"), py::arg("set") = py::none(), py::kw_only(),
        py::arg("jobs") = 0,
        R"doc(Flies a Monte Carlo campaign (as `quadtwist campaign`, without files): `source` is
a campaign file path or a dict of its YAML, `set` applies to the base scenario. Every flight
is flown by each controller with identical draws, on up to `jobs` threads (0 = all cores),
the GIL released. Returns a dict: flights, seed, controllers, drawn (the drawn columns),
metrics (the metric names), records (controller -> dict of numpy arrays by flight: flight,
seed (a list of ints), each drawn column, ok, diverged_at (NaN when ok), success, each
metric; +inf where a diverged flight has no value) and success (controller -> successes,
flights, rate, wilson95 = (low, high)); with sweeps, `envelope` (per sweep and controller the
margins and per-value successes, rates and Wilson ends). The numbers equal flights.csv of the
CLI's run. The dict is a CampaignResult: write_report(dir) writes the CLI's folder.)doc");

  m.def("tune", &tune_run, py::arg("source"), py::arg("budget") = py::none(),
        py::arg("controllers") = py::none(), py::arg("jobs") = 0, py::kw_only(),
        py::arg("set") = py::none(),
        R"doc(Tunes controller gains (as `quadtwist tune`, without files): `source` is a
tuning file path or a dict of its YAML (with its `tune:` key or the inner map); `budget`
replaces optimizer.max_evaluations (the CLI's --budget); `controllers` (a list of names) tunes
each with the same budget, as --controllers; `set` applies to the base scenario. Flights run
on up to `jobs` threads (0 = all cores), the GIL released. Returns a TuneResult, a dict:
file, controllers, summary (controller -> the dict of the CLI's summary.json), history
(controller -> dict of numpy arrays by history.csv's columns: evaluation, each parameter,
objective, each part, diverged, failed, best_so_far) and, with `controllers`, comparison (the
summary.json of the tuned controllers compared). write_report(dir) writes the CLI's
folder.)doc");

  m.def("falsify", &falsify_run, py::arg("source"), py::arg("jobs") = py::none(),
        R"doc(Searches a box of scenario values for the world that breaks a requirement (as
`quadtwist falsify`, without files; docs/falsify.md): `source` is a falsification file path or
a dict of its YAML (with its `falsify:` key or the inner map); the searches run on up to
`jobs` threads (None or 0 = all cores), the GIL released, and the result does not depend on
it. Returns a dict: summary (the dict of the CLI's summary.json) and history (history.csv by
column: controller and status as lists; run, evaluation, each searched value and each
rho_NAME as numpy float arrays, ±inf and nan as floats).)doc");

  bind_controller(m);
}
