// quadtwist Python module — the experiment layer: campaign() and tune() run the library's
// campaign runner (study/campaign_run.hpp) and tuning driver (study/tuning.hpp) with the GIL
// released, and return their records as dicts and numpy columns; write_report(dir) writes
// the folder `quadtwist campaign` or `quadtwist tune` writes, with the library's writers.
#include "studies.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <limits>
#include <memory>
#include <sstream>

#include "convert.hpp"
#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"
#include "quadtwist/falsify/falsify.hpp"
#include "quadtwist/html/report.hpp"
#include "quadtwist/metrics/named.hpp"
#include "quadtwist/report/campaign.hpp"
#include "quadtwist/report/falsify.hpp"
#include "quadtwist/report/tuning.hpp"
#include "quadtwist/study/campaign_run.hpp"
#include "quadtwist/study/controller_name.hpp"
#include "quadtwist/study/envelope.hpp"
#include "quadtwist/study/stats.hpp"
#include "quadtwist/study/tuning.hpp"
#include "runs.hpp"

namespace quadtwist::python {

namespace fs = std::filesystem;

namespace {

/// What a campaign flew, for CampaignResult.write_report.
struct CampaignData {
  campaign::Campaign c;
  std::vector<campaign::FlightRecord> records;
};

/// What a tuning did, for TuneResult.write_report.
struct TuneData {
  tune::Tuning t;
  std::vector<study::TunedController> tcs;
  bool several = false;
};

py::handle g_campaign, g_tune;  // quadtwist.CampaignResult, quadtwist.TuneResult

/// A file's YAML as a dict (with its `KEY:` top-level key or the inner map), or its path.
std::optional<std::string> file_or_text(const py::object& source, const char* key,
                                        std::string& text) {
  if (py::isinstance<py::dict>(source)) {
    py::dict d = source.cast<py::dict>();
    if (!d.contains(key)) {
      py::dict wrapped;
      wrapped[key] = d;
      d = wrapped;
    }
    text = dict_to_yaml(d);
    return std::nullopt;
  }
  if (auto p = path_of(source)) return p;
  throw py::type_error(std::string(key) + ": source must be a " + key + " file path or a dict");
}

/// Creates `dir` or throws InputError naming it.
void make_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("write_report " + dir.string(), "", "cannot create the directory");
  }
}

std::string write_campaign_report(const py::object& self, const fs::path& dir, bool plots) {
  const auto data = self.attr("_data").cast<std::shared_ptr<CampaignData>>();
  std::ostringstream warn;
  html::ReportResult page;
  {
    py::gil_scoped_release nogil;
    make_dir(dir);
    report::write_campaign_outputs(dir, data->c, data->records, plots, &warn);
    page = html::write_report(dir, &warn);
  }
  warn_python(warn.str());
  return page.html.string();
}

std::string write_tune_report(const py::object& self, const fs::path& dir, bool plots, int jobs) {
  const auto data = self.attr("_data").cast<std::shared_ptr<TuneData>>();
  std::ostringstream warn;
  html::ReportResult page;
  {
    py::gil_scoped_release nogil;
    make_dir(dir);
    // As `quadtwist tune`: the nominal runs are flown again into their folders (the flight
    // sets' records are kept).
    for (study::TunedController& tc : data->tcs) {
      const fs::path d =
          data->several ? dir / study::ControllerName::controller_file_name(tc.ct.controller) : dir;
      study::measure_nominal(data->t, tc, d, plots, jobs);
      report::write_tune_outputs(d, data->t, tc, plots, jobs, &warn);
    }
    if (data->several) report::write_tuned_comparison(dir, data->t, data->tcs, plots, &warn);
    page = html::write_report(dir, &warn);
  }
  warn_python(warn.str());
  return page.html.string();
}

}  // namespace

/// docs/falsify.md from Python: the falsification file (a path, or a dict of its YAML), every
/// search run as by `quadtwist falsify` on up to `jobs` threads, without files.
py::object falsify_run(const py::object& source, const py::object& jobs) {
  std::string text;
  falsify::Problem p;
  if (const auto path = file_or_text(source, "falsify", text)) {
    p = falsify::load_problem(*path, {});
  } else {
    p = falsify::parse_problem(text, "<dict>", {});
  }
  const int threads = jobs.is_none() ? 0 : jobs.cast<int>();
  std::vector<falsify::RunRecord> runs;
  {
    py::gil_scoped_release nogil;
    runs = falsify::run_all(p, threads);
  }
  py::dict out;
  out["summary"] = py::module_::import("json").attr("loads")(report::falsify_summary_json(p, runs));
  // history.csv column by column: controller and status as lists, the numbers as arrays.
  py::list controller, status;
  std::vector<double> run, evaluation;
  std::vector<std::vector<double>> values(p.search.size()), rho(p.requirement_names.size());
  for (const falsify::RunRecord& r : runs) {
    for (const falsify::Evaluation& e : r.evaluations) {
      controller.append(p.controllers[r.controller]);
      status.append(falsify::to_string(e.status));
      run.push_back(static_cast<double>(r.run));
      evaluation.push_back(static_cast<double>(e.number));
      for (std::size_t i = 0; i < values.size(); ++i) values[i].push_back(e.values[i]);
      for (std::size_t q = 0; q < rho.size(); ++q) rho[q].push_back(e.rho[q]);
    }
  }
  py::dict h;
  h["controller"] = controller;
  h["run"] = to_numpy(std::move(run));
  h["evaluation"] = to_numpy(std::move(evaluation));
  for (std::size_t i = 0; i < values.size(); ++i) {
    h[py::str(p.search[i].name)] = to_numpy(std::move(values[i]));
  }
  for (std::size_t q = 0; q < rho.size(); ++q) {
    h[py::str("rho_" + p.requirement_names[q])] = to_numpy(std::move(rho[q]));
  }
  h["status"] = status;
  out["history"] = h;
  return out;
}

/// docs/campaigns.md from Python: the campaign file (a path, or a dict of the file's YAML: with
/// its `campaign:` key or the inner map), every (flight, controller) flown as by
/// `quadtwist campaign`, the records returned column by column.
py::object campaign_run(const py::object& source, const py::object& set, int jobs) {
  const std::vector<std::string> sets = to_strings(set);
  auto data = std::make_shared<CampaignData>();
  std::string text;
  if (const auto path = file_or_text(source, "campaign", text)) {
    data->c = campaign::load_campaign(*path, sets);
  } else {
    data->c = campaign::parse_campaign(text, "<dict>", sets);
  }
  const campaign::Campaign& c = data->c;
  const std::size_t nc = c.controllers.size();
  // docs/campaigns.md#envelopes: (sweep point, flight) units, flight i the same at every point;
  // the library's runner, records sorted by (sweep point, flight, controller).
  const std::size_t units = static_cast<std::size_t>(study::CampaignPlan(c).units());
  {
    py::gil_scoped_release nogil;
    data->records = study::run_campaign_in_memory(c, jobs);
  }
  const std::vector<campaign::FlightRecord>& recs = data->records;
  const std::vector<study::FlightStats> stats = study::controller_stats(c, recs);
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
    for (std::size_t i = 0; i < nf; ++i) seeds.append(py::int_(recs[i * nc + k].seed));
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
    // docs/requirements.md#outputs: each requirement's robustness as floats (±inf, nan).
    for (std::size_t q = 0; q < c.requirements.size(); ++q) {
      cols[py::str("rho_" + c.requirements[q])] = column([q](const auto& r) {
        return q < r.rho.size() ? r.rho[q] : std::numeric_limits<double>::quiet_NaN();
      });
    }
    per_controller[py::str(c.controllers[k])] = cols;
    const study::FlightStats& st = stats[k];
    py::dict sd;
    sd["successes"] = st.successes;
    sd["flights"] = st.flights;
    sd["rate"] = static_cast<double>(st.successes) / static_cast<double>(st.flights);
    sd["wilson95"] = py::make_tuple(st.wilson.low, st.wilson.high);
    success[py::str(c.controllers[k])] = sd;
  }
  py::object out = g_campaign();
  out["flights"] = c.flights;
  out["seed"] = py::int_(c.seed);
  out["controllers"] = c.controllers;
  out["drawn"] = drawn;
  out["metrics"] = metrics;
  out["records"] = per_controller;
  out["success"] = success;
  if (!c.sweeps.empty()) {
    // Per sweep and controller, under the first criterion: the curve and the margins
    // (study/envelope.hpp, as the CLI's summary.json).
    const study::Envelope e = study::envelope(c, recs);
    py::list env;
    for (std::size_t s = 0; s < c.sweeps.size(); ++s) {
      const campaign::Sweep& sw = c.sweeps[s];
      py::dict sj, per;
      py::list vals;
      for (const std::vector<double>& v : sw.values) {
        if (v.size() == 1) {
          vals.append(v[0]);
        } else {
          vals.append(v);
        }
      }
      sj["sweep"] = sw.label;
      sj["values"] = vals;
      sj["target"] = c.target;
      for (const study::EnvelopeCurve& cv : e.curves) {
        if (cv.sweep != s || cv.criterion != 0) continue;
        std::vector<double> succ(cv.successes.begin(), cv.successes.end());
        py::dict cj;
        cj["margin"] =
            cv.m.margin < 0 ? py::object(py::str("none")) : py::object(vals[cv.m.margin]);
        cj["point_margin"] = cv.m.point_margin < 0 ? py::object(py::str("none"))
                                                   : py::object(vals[cv.m.point_margin]);
        cj["successes"] = to_numpy(std::move(succ));
        cj["rate"] = to_numpy(std::vector<double>(cv.rate));
        cj["wilson95_low"] = to_numpy(std::vector<double>(cv.low));
        cj["wilson95_high"] = to_numpy(std::vector<double>(cv.high));
        per[py::str(cv.controller)] = cj;
      }
      sj["controllers"] = per;
      env.append(sj);
    }
    out["envelope"] = env;
  }
  out.attr("_data") = py::cast(data);
  return out;
}

/// docs/tuning.md from Python: the tuning file (a path, or a dict of its YAML), each
/// controller's optimization and the comparisons after it, as `quadtwist tune` makes them.
py::object tune_run(const py::object& source, const py::object& budget,
                    const py::object& controllers, int jobs, const py::object& set) {
  const std::vector<std::string> sets = to_strings(set);
  const std::vector<std::string> ctls =
      controllers.is_none()
          ? std::vector<std::string>()
          : to_strings(controllers, "controllers: expected a list of controller names");
  auto data = std::make_shared<TuneData>();
  std::string text;
  if (const auto path = file_or_text(source, "tune", text)) {
    data->t = tune::load_tuning(*path, sets, ctls);
  } else {
    data->t = tune::parse_tuning(text, "<dict>", sets, ctls);
  }
  tune::Tuning& t = data->t;
  if (!budget.is_none()) {  // the CLI's --budget
    const auto b = budget.cast<std::int64_t>();
    if (b < 1 || b > 100'000'000) {
      throw InputError("budget", "",
                       "expected 1 to 100000000 evaluations, got " + std::to_string(b));
    }
    t.optimizer.max_evaluations = b;
  }
  data->several = !ctls.empty() || !t.file_controllers.empty();  // as the CLI's `tune`
  {
    py::gil_scoped_release nogil;
    for (const tune::ControllerTuning& ct : t.tunings) {
      study::TunedController tc = study::run_tuning(t, ct, jobs);
      study::measure(t, tc, {}, false, jobs);
      data->tcs.push_back(std::move(tc));
    }
  }
  py::object out = g_tune();
  py::list names;
  py::dict summary, history;
  for (const study::TunedController& tc : data->tcs) {
    names.append(tc.ct.controller);
    summary[py::str(tc.ct.controller)] = json_loads(report::tuning_summary_json(t, tc));
    // history.csv's columns (all but the aggregate's name, which summary["aggregate"] gives).
    const std::size_t n = tc.history.size();
    auto column = [&](auto&& get) {
      std::vector<double> v(n);
      for (std::size_t i = 0; i < n; ++i) v[i] = get(i);
      return to_numpy(std::move(v));
    };
    py::dict h;
    h["evaluation"] = column([](std::size_t i) { return static_cast<double>(i); });
    for (std::size_t p = 0; p < tc.ct.parameters.size(); ++p)
      h[py::str(tc.ct.parameters[p].path)] = column([&](std::size_t i) { return tc.opt.x[i][p]; });
    h["objective"] = column([&](std::size_t i) { return tc.history[i].objective; });
    const std::vector<std::string> parts = t.objective.part_names();
    for (std::size_t p = 0; p < parts.size(); ++p)
      h[py::str(parts[p])] = column([&](std::size_t i) { return tc.history[i].parts[p]; });
    h["diverged"] =
        column([&](std::size_t i) { return static_cast<double>(tc.history[i].diverged); });
    h["failed"] = column([&](std::size_t i) { return static_cast<double>(tc.history[i].failed); });
    double best = std::numeric_limits<double>::infinity();
    h["best_so_far"] = column([&](std::size_t i) {
      best = std::min(best, tc.history[i].objective);
      return best;
    });
    history[py::str(tc.ct.controller)] = h;
  }
  out["file"] = t.file;
  out["controllers"] = names;
  out["summary"] = summary;
  out["history"] = history;
  if (data->several)
    out["comparison"] = json_loads(report::tuned_comparison_summary_json(t, data->tcs));
  out.attr("_data") = py::cast(data);
  return out;
}

void bind_studies(py::module_& m) {
  py::class_<CampaignData, std::shared_ptr<CampaignData>>(m, "_CampaignData");
  py::class_<TuneData, std::shared_ptr<TuneData>>(m, "_TuneData");
  g_campaign = make_result_class(m, "CampaignResult",
                                 "The result of campaign(): a dict (see campaign()) with "
                                 "write_report(dir).")
                   .release();
  g_campaign.attr("write_report") = py::cpp_function(
      &write_campaign_report, py::name("write_report"), py::is_method(g_campaign), py::arg("dir"),
      py::kw_only(), py::arg("plots") = true,
      R"doc(Writes what `quadtwist campaign --out DIR` writes from this campaign's records:
flights.csv, summary.json, report.md, worst/ (re-runnable scenario files), envelope.csv with
sweeps, the figures (plots=True, when gnuplot is installed) and report.html
(docs/report-html.md), whose scatter points name their flight. Nothing is flown again. Returns
the path of report.html; a missing gnuplot or plotting library is a UserWarning.)doc");
  g_tune = make_result_class(m, "TuneResult",
                             "The result of tune(): a dict (see tune()) with write_report(dir).")
               .release();
  g_tune.attr("write_report") = py::cpp_function(
      &write_tune_report, py::name("write_report"), py::is_method(g_tune), py::arg("dir"),
      py::kw_only(), py::arg("plots") = true, py::arg("jobs") = 0,
      R"doc(Writes what `quadtwist tune --out DIR` writes from this tuning (tuned.yaml,
history.csv, summary.json, report.md, the nominal, evaluation and validation comparisons,
figures when plots=True, report.html). The optimization is not run again; the nominal runs
are flown again into their folders (deterministic). Returns the path of report.html.)doc");
}

}  // namespace quadtwist::python
