// quadtwist — the Python module (docs/python.md): a thin layer over the library, not over the
// CLI's text. Scenarios load exactly as on the command line (presets, files, --set,
// --controller), runs record the time series column by column straight into numpy arrays,
// and the control law can be stepped from a Python plant. See docs/python.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"
#include "quadtwist/control/controller.hpp"
#include "quadtwist/html/report.hpp"
#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/run_output.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/metrics/named.hpp"
#include "quadtwist/reference/reference.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "quadtwist/study/controller_name.hpp"
#include "quadtwist/study/executor.hpp"

namespace py = pybind11;
using namespace quadtwist;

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
  Controller(source, set=None, controller=None)
                                              the control law, stepped from your own plant

`source` is a preset name, a scenario file path or a dict (the YAML as Python objects);
`set` is a list of "KEY=VALUE" strings as the CLI's --set takes them; `controller` is what
the CLI's --controller takes (astsmc, stsmc, smc, pid). Bad input raises ValueError
(quadtwist.InputError) with the message the CLI prints after "error: ". The GIL is released
while simulating.

State order (x, y, z, phi, theta, psi, vx, vy, vz, dphi, dtheta, dpsi); SI units, radians.
)doc";

/// `set`: None, one "KEY=VALUE" string, or a sequence of them.
std::vector<std::string> to_strings(const py::object& set,
                                    const char* what =
                                        "set: expected a list of 'KEY=VALUE' "
                                        "strings") {
  std::vector<std::string> out;
  if (set.is_none()) return out;
  if (py::isinstance<py::str>(set)) {
    out.push_back(set.cast<std::string>());
    return out;
  }
  if (!py::isinstance<py::sequence>(set)) throw py::type_error(what);
  for (const py::handle item : set) {
    if (!py::isinstance<py::str>(item)) throw py::type_error(what);
    out.push_back(item.cast<std::string>());
  }
  return out;
}

/// A dict as scenario text: JSON is YAML, and json.dumps prints floats in the shortest form
/// that round-trips. numpy arrays and scalars become lists and numbers; text stays UTF-8
/// (no \u escapes, which YAML would turn into surrogate halves beyond the BMP).
std::string dict_to_yaml(const py::dict& d) {
  const py::cpp_function to_plain([](py::handle o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    throw py::type_error("scenario dict: cannot represent a value of type " +
                         py::str(py::type::handle_of(o).attr("__name__")).cast<std::string>());
  });
  return py::module_::import("json")
      .attr("dumps")(d, py::arg("default") = to_plain, py::arg("ensure_ascii") = false)
      .cast<std::string>();
}

/// A scenario from a preset name, a file path or a dict, with the CLI's --set and
/// --controller (same validation, same messages).
LoadedScenario load_source(const py::object& source, const py::object& set,
                           const std::optional<std::string>& controller) {
  std::vector<std::string> sets = to_strings(set);
  if (controller) {
    const study::ControllerName n =
        study::parse_controller_name(*controller, "--controller " + *controller, "controller.type");
    for (const std::string& s : n.overrides()) sets.push_back(s);
  }
  if (py::isinstance<py::dict>(source)) {
    LoadedScenario ls;
    ls.source = "<dict>";
    ls.scenario = parse_scenario(dict_to_yaml(source.cast<py::dict>()), ls.source, sets);
    ls.name = ls.scenario.name.empty() ? std::string("dict") : ls.scenario.name;
    ls.scenario.name = ls.name;
    return ls;
  }
  std::string spec;
  if (py::isinstance<py::str>(source)) {
    spec = source.cast<std::string>();
  } else if (py::hasattr(source, "__fspath__")) {
    spec = py::module_::import("os").attr("fspath")(source).cast<std::string>();
  } else {
    throw py::type_error("source: expected a preset name, a scenario file path or a dict");
  }
  return load_scenario(spec, sets);
}

py::object json_loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

/// YAML as Python objects, keys in the YAML's order, scalars typed as scenario_json types
/// them (io/results.hpp): a plain scalar that reads whole as an integer or a double is one.
py::object yaml_to_python(const YAML::Node& n) {
  if (n.IsMap()) {
    py::dict d;
    for (const auto& kv : n) d[py::str(kv.first.Scalar())] = yaml_to_python(kv.second);
    return d;
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& v : n) l.append(yaml_to_python(v));
    return l;
  }
  if (n.IsNull() || !n.IsDefined()) return py::none();
  const std::string& s = n.Scalar();
  if (n.Tag() != "!") {
    try {
      std::size_t pos = 0;
      const long long i = std::stoll(s, &pos);
      if (pos == s.size()) return py::int_(i);
    } catch (...) {
    }
    try {
      std::size_t pos = 0;
      const double v = std::stod(s, &pos);
      if (pos == s.size()) return py::float_(v);
    } catch (...) {
    }
  }
  return py::str(s);
}

/// The resolved scenario as a dict, in the order `quadtwist show` prints it.
py::object scenario_dict(const Scenario& sc) { return yaml_to_python(YAML::Load(to_yaml(sc))); }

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

/// A 1-D float64 array that owns `v` (no copy of the data).
py::array_t<double> to_numpy(std::vector<double>&& v) {
  if (v.empty()) return py::array_t<double>(0);
  auto owned = std::make_unique<std::vector<double>>(std::move(v));
  const auto n = static_cast<py::ssize_t>(owned->size());
  double* data = owned->data();
  py::capsule owner(owned.get(), [](void* p) { delete static_cast<std::vector<double>*>(p); });
  owned.release();  // the capsule owns it now
  return py::array_t<double>(n, data, owner);
}

template <class V>
py::array_t<double> small_array(const V& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  auto m = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < m.shape(0); ++i) m(i) = v[static_cast<Eigen::Index>(i)];
  return a;
}

py::array_t<double> nan_array(py::ssize_t n) {
  py::array_t<double> a(n);
  auto m = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) m(i) = std::numeric_limits<double>::quiet_NaN();
  return a;
}

/// A fixed-size vector from anything numpy can turn into a 1-D float array of n values.
template <int N>
Eigen::Matrix<double, N, 1> to_vec(const py::handle& h, const char* what, const char* order) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 1 || a.size() != N) {
    throw py::value_error(std::string(what) + ": expected " + std::to_string(N) + " numbers " +
                          order);
  }
  Eigen::Matrix<double, N, 1> v;
  const double* p = a.data();
  for (int i = 0; i < N; ++i) v[i] = p[i];
  return v;
}

double to_double(const py::handle& h, const char* what) {
  try {
    return py::float_(py::reinterpret_borrow<py::object>(h)).cast<double>();
  } catch (const py::error_already_set&) {
    throw py::value_error(std::string(what) + ": expected a number");
  }
}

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
  if (!warn.str().empty() && PyErr_WarnEx(PyExc_UserWarning, warn.str().c_str(), 1) != 0) {
    throw py::error_already_set();
  }
  return page.html.string();
}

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

Run run_source(const py::object& source, const py::object& set,
               const std::optional<std::string>& controller, bool timeseries) {
  Prepared p = prepare(load_source(source, set, controller), timeseries);
  {
    py::gil_scoped_release nogil;
    simulate_prepared(p);
  }
  return finish(p);
}

/// The library's executor (study/executor.hpp) with the GIL released.
void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& work) {
  py::gil_scoped_release nogil;
  study::parallel_for(n, jobs, work);
}

py::dict compare(const py::object& source, const py::object& controllers, const py::object& set,
                 bool timeseries, int jobs) {
  std::vector<std::string> names;
  if (controllers.is_none()) {
    names = study::controller_type_list();
  } else {
    names = to_strings(controllers, "controllers: expected a list of controller types");
  }
  // The checks and messages of `quadtwist compare --controllers`.
  (void)study::parse_controller_names(names, "--controllers", "");
  if (names.empty()) throw InputError("--controllers", "", "give at least one controller");
  std::vector<Prepared> runs;
  runs.reserve(names.size());
  for (const std::string& c : names)
    runs.push_back(prepare(load_source(source, set, c), timeseries));
  parallel_for(runs.size(), jobs, [&](std::size_t i) { simulate_prepared(runs[i]); });
  py::dict out;
  for (std::size_t i = 0; i < runs.size(); ++i) out[py::str(names[i])] = finish(runs[i]);
  return out;
}

/// docs/campaigns.md from Python: the campaign file (a path, or a dict of the file's YAML: with its
/// `campaign:` key or the inner map), every (flight, controller) flown as by
/// `quadtwist campaign`, the records returned column by column.
py::dict campaign_run(const py::object& source, const py::object& set, int jobs) {
  const std::vector<std::string> sets = to_strings(set);
  campaign::Campaign c;
  if (py::isinstance<py::dict>(source)) {
    py::dict d = source.cast<py::dict>();
    if (!d.contains("campaign")) {
      py::dict wrapped;
      wrapped["campaign"] = d;
      d = wrapped;
    }
    c = campaign::parse_campaign(dict_to_yaml(d), "<dict>", sets);
  } else if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__")) {
    c = campaign::load_campaign(py::str(source).cast<std::string>(), sets);
  } else {
    throw py::type_error("campaign: source must be a campaign file path or a dict");
  }
  const std::size_t nc = c.controllers.size();
  // docs/campaigns.md#envelopes: (sweep point, flight) units, flight i the same at every point.
  const std::vector<campaign::SweepPoint> points = campaign::sweep_points(c);
  const auto nflights = static_cast<std::size_t>(c.flights);
  const std::size_t units = points.size() * nflights;
  std::vector<campaign::FlightRecord> recs(units * nc);
  parallel_for(units, jobs, [&](std::size_t u) {
    const campaign::FlightDraw d =
        campaign::draw_flight(c, static_cast<std::int64_t>(u % nflights), points[u / nflights]);
    for (std::size_t k = 0; k < nc; ++k) recs[u * nc + k] = campaign::fly(c, d, c.controllers[k]);
  });
  const std::vector<std::string> drawn = campaign::drawn_columns(c);
  const std::vector<std::string>& metrics = metric_names();
  py::dict per_controller, success;
  for (std::size_t k = 0; k < nc; ++k) {
    const std::size_t nf = units;  // rows: every (sweep point, flight)
    auto column = [&](auto&& get) {
      std::vector<double> v(nf);
      for (std::size_t i = 0; i < nf; ++i) v[i] = get(recs[i * nc + k]);
      return to_numpy(std::move(v));
    };
    py::dict cols;
    cols["flight"] = column([](const auto& r) { return static_cast<double>(r.flight); });
    py::list seeds;  // uint64: exact as Python ints
    std::int64_t wins = 0;
    for (std::size_t i = 0; i < nf; ++i) {
      seeds.append(py::int_(recs[i * nc + k].seed));
      if (recs[i * nc + k].success) ++wins;
    }
    cols["seed"] = seeds;
    for (std::size_t j = 0; j < drawn.size(); ++j)
      cols[py::str(drawn[j])] = column([j](const auto& r) { return r.values[j]; });
    py::array_t<bool> ok(static_cast<py::ssize_t>(nf)), won(static_cast<py::ssize_t>(nf));
    for (std::size_t i = 0; i < nf; ++i) {
      ok.mutable_at(static_cast<py::ssize_t>(i)) = recs[i * nc + k].ok;
      won.mutable_at(static_cast<py::ssize_t>(i)) = recs[i * nc + k].success;
    }
    cols["ok"] = ok;
    cols["diverged_at"] = column([](const auto& r) {
      return r.ok ? std::numeric_limits<double>::quiet_NaN() : r.diverged_at;
    });
    cols["success"] = won;
    if (!c.sweeps.empty()) {
      cols["sweep"] = column([](const auto& r) { return static_cast<double>(r.sweep); });
      cols["sweep_index"] =
          column([](const auto& r) { return static_cast<double>(r.sweep_index); });
    }
    for (std::size_t q = 0; q < c.criteria.size(); ++q) {
      py::array_t<bool> a(static_cast<py::ssize_t>(nf));
      for (std::size_t i = 0; i < nf; ++i)
        a.mutable_at(static_cast<py::ssize_t>(i)) = recs[i * nc + k].criteria[q];
      cols[py::str("success_" + c.criteria[q].name)] = a;
    }
    for (std::size_t j = 0; j < metrics.size(); ++j)
      cols[py::str(metrics[j])] = column([j](const auto& r) { return r.metrics[j]; });
    per_controller[py::str(c.controllers[k])] = cols;
    const auto runs = static_cast<std::int64_t>(nf);
    const campaign::Interval w = campaign::wilson_interval(wins, runs);
    py::dict sd;
    sd["successes"] = wins;
    sd["flights"] = runs;
    sd["rate"] = static_cast<double>(wins) / static_cast<double>(runs);
    sd["wilson95"] = py::make_tuple(w.low, w.high);
    success[py::str(c.controllers[k])] = sd;
  }
  py::dict out;
  out["flights"] = c.flights;
  out["seed"] = py::int_(c.seed);
  out["controllers"] = c.controllers;
  out["drawn"] = drawn;
  out["metrics"] = metrics;
  out["records"] = per_controller;
  out["success"] = success;
  if (!c.sweeps.empty()) {
    // Per sweep and controller, under the first criterion: the curve and the margins.
    py::list env;
    std::size_t first = 0;  // the first point of the sweep
    for (std::size_t s = 0; s < c.sweeps.size(); ++s) {
      const campaign::Sweep& sw = c.sweeps[s];
      const std::size_t nv = sw.values.size();
      py::dict sj, per;
      py::list vals;
      for (std::size_t v = 0; v < nv; ++v) {
        if (sw.values[v].size() == 1) {
          vals.append(sw.values[v][0]);
        } else {
          vals.append(sw.values[v]);
        }
      }
      sj["sweep"] = sw.label;
      sj["values"] = vals;
      sj["target"] = c.target;
      for (std::size_t k = 0; k < nc; ++k) {
        std::vector<double> rate(nv), low(nv), high(nv), succ(nv);
        for (std::size_t v = 0; v < nv; ++v) {
          std::int64_t ok = 0;
          for (std::size_t i = 0; i < nflights; ++i)
            ok += recs[((first + v) * nflights + i) * nc + k].success ? 1 : 0;
          const campaign::Interval w = campaign::wilson_interval(ok, c.flights);
          succ[v] = static_cast<double>(ok);
          rate[v] = static_cast<double>(ok) / static_cast<double>(c.flights);
          low[v] = w.low;
          high[v] = w.high;
        }
        const campaign::Margins m = campaign::margins(low, rate, c.target);
        py::dict cj;
        cj["margin"] = m.margin < 0 ? py::object(py::str("none")) : py::object(vals[m.margin]);
        cj["point_margin"] =
            m.point_margin < 0 ? py::object(py::str("none")) : py::object(vals[m.point_margin]);
        cj["successes"] = to_numpy(std::move(succ));
        cj["rate"] = to_numpy(std::move(rate));
        cj["wilson95_low"] = to_numpy(std::move(low));
        cj["wilson95_high"] = to_numpy(std::move(high));
        per[py::str(c.controllers[k])] = cj;
      }
      sj["controllers"] = per;
      env.append(sj);
      first += nv;
    }
    out["envelope"] = env;
  }
  return out;
}

py::dict reference_dict(const ReferenceSample& r) {
  py::dict d;
  d["pos"] = small_array(r.pos);
  d["vel"] = small_array(r.vel);
  d["acc"] = small_array(r.acc);
  d["psi"] = r.psi;
  d["dpsi"] = r.dpsi;
  d["ddpsi"] = r.ddpsi;
  return d;
}

/// The control law of a scenario, stepped by the caller (docs/model.md#discrete-time-execution
/// steps 2–4 and 7).
class PyController {
 public:
  PyController(const py::object& source, const py::object& set,
               const std::optional<std::string>& controller)
      : ls_(load_source(source, set, controller)),
        ctrl_(make_controller(ls_.scenario.controller)) {}

  void reset() {
    ctrl_->reset();
    computed_ = false;
  }

  ReferenceSample reference_of(const py::object& ref, double t) const {
    if (ref.is_none()) return evaluate_reference(ls_.scenario.reference, t);
    if (py::isinstance<py::dict>(ref)) {
      ReferenceSample r;
      bool have_pos = false, have_psi = false;
      for (const auto& [key_h, value] : ref.cast<py::dict>()) {
        const std::string key = py::str(key_h).cast<std::string>();
        if (key == "pos") {
          r.pos = to_vec<3>(value, "ref.pos", "(x, y, z)");
          have_pos = true;
        } else if (key == "vel") {
          r.vel = to_vec<3>(value, "ref.vel", "(vx, vy, vz)");
        } else if (key == "acc") {
          r.acc = to_vec<3>(value, "ref.acc", "(ax, ay, az)");
        } else if (key == "psi") {
          r.psi = to_double(value, "ref.psi");
          have_psi = true;
        } else if (key == "dpsi") {
          r.dpsi = to_double(value, "ref.dpsi");
        } else if (key == "ddpsi") {
          r.ddpsi = to_double(value, "ref.ddpsi");
        } else {
          throw py::value_error("ref." + key +
                                ": unknown key (allowed: pos, vel, acc, psi, dpsi, ddpsi)");
        }
      }
      if (!have_pos || !have_psi) {
        throw py::value_error(
            "ref: needs at least 'pos' and 'psi' (vel, acc, dpsi, ddpsi default to 0)");
      }
      return r;
    }
    if (py::hasattr(ref, "__float__")) {
      return evaluate_reference(ls_.scenario.reference, to_double(ref, "ref"));
    }
    throw py::type_error("ref: expected a dict {pos, vel, acc, psi, dpsi, ddpsi} or a time");
  }

  py::dict compute(double t, const py::handle& x_h, const py::object& ref) {
    const Vec12 x =
        to_vec<12>(x_h, "x", "(x, y, z, phi, theta, psi, vx, vy, vz, dphi, dtheta, dpsi)");
    const ReferenceSample r = reference_of(ref, t);
    ctrl_->compute(t, x, r, out_);
    computed_ = true;
    py::dict d;
    const Vec4 u(out_.input.u1, out_.input.torque[0], out_.input.torque[1], out_.input.torque[2]);
    d["u"] = small_array(u);
    d["force"] = small_array(out_.input.force);
    d["desired"] = small_array(out_.desired);
    d["desired_rate"] = small_array(out_.desired_rate);
    d["phi_raw"] = out_.phi_raw;
    d["theta_raw"] = out_.theta_raw;
    d["s"] = ctrl_->has_surface() ? small_array(out_.s) : nan_array(6);
    d["lambda1"] = ctrl_->has_gains() ? small_array(out_.lambda1) : nan_array(6);
    d["lambda2"] = ctrl_->has_gains() ? small_array(out_.lambda2) : nan_array(6);
    return d;
  }

  void advance(bool saturated) {
    if (!computed_) throw py::value_error("advance(): call compute() first");
    ctrl_->advance(ls_.scenario.sample_time, saturated);
    computed_ = false;
  }

  [[nodiscard]] const LoadedScenario& loaded() const noexcept { return ls_; }
  [[nodiscard]] const quadtwist::Controller& law() const noexcept { return *ctrl_; }

 private:
  LoadedScenario ls_;
  std::unique_ptr<quadtwist::Controller> ctrl_;
  ControlOutput out_;
  bool computed_ = false;
};

}  // namespace

PYBIND11_MODULE(quadtwist, m) {
  m.doc() = kModuleDoc;
  m.attr("__version__") = QUADTWIST_VERSION;
  // ValueError with the CLI's one-line message (what the CLI prints after "error: ").
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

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
scenario, on up to `jobs` threads (0 = all cores), and returns a dict controller -> Run.
Each Run equals run(source, set, controller=c).)doc");

  m.def("campaign", &campaign_run, py::arg("source"), py::arg("set") = py::none(), py::kw_only(),
        py::arg("jobs") = 0,
        R"doc(Flies a Monte Carlo campaign (as `quadtwist campaign`, without files): `source` is
a campaign file path or a dict of its YAML, `set` applies to the base scenario. Every flight
is flown by each controller with identical draws, on up to `jobs` threads (0 = all cores),
the GIL released. Returns a dict: flights, seed, controllers, drawn (the drawn columns),
metrics (the metric names), records (controller -> dict of numpy arrays by flight: flight,
seed (a list of ints), each drawn column, ok, diverged_at (NaN when ok), success, each
metric; +inf where a diverged flight has no value) and success (controller -> successes,
flights, rate, wilson95 = (low, high)). The numbers equal flights.csv of the CLI's run.)doc");

  py::class_<PyController>(m, "Controller", R"doc(The scenario's control law, stepped from your
own plant: at each sample call compute(t, x, ref), apply out['u'] (u1 total thrust, u2..u4
body torques) over one sample_time, then advance(). Only the law runs here: the scenario's
plant, disturbances, wind, rotors and sensors do not apply (x is what the law sees).)doc")
      .def(py::init<const py::object&, const py::object&, const std::optional<std::string>&>(),
           py::arg("source"), py::arg("set") = py::none(), py::arg("controller") = py::none())
      .def("reset", &PyController::reset,
           "Back to the initial state (integrals, z, lambda1, command filter, events).")
      .def(
          "compute", &PyController::compute, py::arg("t"), py::arg("x"),
          py::arg("ref") = py::none(),
          R"doc(Steps 2-4 of the sample loop (docs/architecture.md) at sample time t. x: 12 numbers (x, y, z, phi, theta, psi,
vx, vy, vz, dphi, dtheta, dpsi). ref: a dict {pos, vel, acc, psi, dpsi, ddpsi}, or a time at
which the scenario's reference is evaluated, or None (= t). Returns a dict of numpy arrays:
u (u1..u4), force (the floored u_x, u_y, u_z; what coupling: none applies), desired
(x_d, y_d, z_d, phi_d, theta_d, psi_d), desired_rate, s, lambda1, lambda2 (NaN where the
controller has none) and the floats phi_raw, theta_raw.)doc")
      .def("advance", &PyController::advance, py::arg("saturated") = false,
           R"doc(Step 7 of the sample loop: forward-Euler update of every controller state by
sample_time, with the values of the last compute(). saturated: your allocator could not
deliver the last u (a rotor command left its limits); with controller.anti_windup: freeze such
a sample, or one whose eq. (2) guards engaged, leaves the integrators and adaptive gains
unchanged (docs/controller.md#anti-windup).)doc")
      .def(
          "reference",
          [](const PyController& c, double t) {
            return reference_dict(evaluate_reference(c.loaded().scenario.reference, t));
          },
          py::arg("t"), "The scenario's reference at time t, as the dict compute() takes.")
      .def_property_readonly(
          "scenario", [](const PyController& c) { return scenario_dict(c.loaded().scenario); },
          "the resolved scenario as a dict")
      .def_property_readonly(
          "sample_time", [](const PyController& c) { return c.loaded().scenario.sample_time; },
          "Ts [s]")
      .def_property_readonly(
          "type",
          [](const PyController& c) {
            return std::string(to_string(c.loaded().scenario.controller.type));
          },
          "controller type")
      .def_property_readonly(
          "has_surface", [](const PyController& c) { return c.law().has_surface(); },
          "whether s is meaningful")
      .def_property_readonly(
          "has_gains", [](const PyController& c) { return c.law().has_gains(); },
          "whether lambda1, lambda2 are meaningful")
      .def_property_readonly(
          "lambda1", [](const PyController& c) { return small_array(c.law().lambda1()); },
          "lambda1 after the last update")
      .def_property_readonly(
          "lambda2", [](const PyController& c) { return small_array(c.law().lambda2()); },
          "lambda2 after the last update")
      .def_property_readonly(
          "events",
          [](const PyController& c) {
            const auto& e = c.law().events();
            py::dict d;
            d["thrust_floor"] = e.thrust_floor;
            d["asin_clamp"] = e.asin_clamp;
            d["max_tilt_phi"] = e.max_tilt_phi;
            d["max_tilt_theta"] = e.max_tilt_theta;
            return d;
          },
          "event counts since the last reset (thrust floor, asin clamp, max tilt)");
}
