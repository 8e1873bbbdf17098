// quadtwist — the files of a falsification (report/falsify.hpp, docs/falsify.md#outputs).
#include "quadtwist/report/falsify.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/run_output.hpp"
#include "quadtwist/plot/gnuplot.hpp"
#include "quadtwist/report/figures.hpp"
#include "quadtwist/report/number.hpp"
#include "quadtwist/requirements/robustness_json.hpp"
#include "quadtwist/study/controller_name.hpp"

namespace quadtwist::report {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using falsify::Evaluation;
using falsify::Problem;
using falsify::RunRecord;

namespace {

json point_json(const Problem& p, const Evaluation& e) {
  json o = json::object();
  for (std::size_t i = 0; i < p.search.size(); ++i) o[p.search[i].name] = e.values[i];
  return o;
}

std::string point_text(const Problem& p, const Evaluation& e) {
  std::string s;
  for (std::size_t i = 0; i < p.search.size(); ++i) {
    s += fmt::format("{}{} = {:.4g}", i ? ", " : "", p.search[i].name, e.values[i]);
  }
  return s;
}

std::string rho_short(double rho) {
  return std::isfinite(rho) ? fmt::format("{:.4g}", rho) : robustness_text(rho);
}

std::vector<std::vector<const RunRecord*>> by_controller(const Problem& p,
                                                         const std::vector<RunRecord>& runs) {
  std::vector<std::vector<const RunRecord*>> out(p.controllers.size());
  for (const RunRecord& r : runs) out[r.controller].push_back(&r);
  return out;
}

std::string file_label(const Problem& p, std::size_t c) {
  return study::ControllerName::controller_file_name(p.controllers[c]);
}

/// figures/rho_LABEL.{png,svg}: ρ of every evaluation against its number, per run, with the
/// best so far and the zero line; figures/values_LABEL: each searched value against the
/// evaluation, coloured by ρ.
bool plot_controller(const fs::path& fig, const Problem& p, std::size_t c,
                     const std::vector<const RunRecord*>& runs, const std::string& gp,
                     std::ostream* log) {
  const std::string label = file_label(p, c);
  const std::size_t q = p.requirement_index;
  std::string dat = "# run evaluation rho best_so_far";
  for (const auto& s : p.search) dat.append(" ").append(s.name);
  dat += "\n";
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const RunRecord* r : runs) {
    double best = std::numeric_limits<double>::infinity();
    for (const Evaluation& e : r->evaluations) {
      const double rho = e.rho[q];
      if (std::isfinite(rho)) {
        best = std::min(best, rho);
        lo = std::min(lo, rho);
        hi = std::max(hi, rho);
      }
      dat += fmt::format("{} {} {} {}", r->run, e.number, data_number(rho), data_number(best));
      for (double v : e.values) dat.append(" ").append(data_number(v));
      dat += "\n";
    }
    dat += "\n\n";  // one gnuplot data block per run
  }
  const fs::path data = fig / fmt::format("falsify_{}.dat", label);
  write_file_atomic(data, dat);
  const std::string title = fmt::format("{}: robustness of {} per evaluation ({} runs)",
                                        p.controllers[c], p.requirement, runs.size());
  std::string body = fmt::format(
      "set datafile missing 'NaN'\nset title {} noenhanced\nset xlabel 'evaluation'\n"
      "set ylabel 'robustness'\nset grid\nset key outside right\n"
      "plot 0 with lines lw 2 lc rgb '#d62728' title 'ρ = 0'",
      plot::quote(title));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    body += fmt::format(
        ", {} index {} using 2:4 with steps lw 1.5 title 'run {}', '' index {} using 2:3 with "
        "points pt 7 ps 0.4 notitle",
        plot::quote(data.string()), i, runs[i]->run, i);
  }
  body += "\n";
  // The searched values, one panel each, coloured by ρ.
  const std::size_t d = p.search.size();
  std::string values = fmt::format(
      "set datafile missing 'NaN'\nset multiplot layout {},1 title {} noenhanced\n"
      "set palette defined (0 '#d62728', 1 '#ffdd57', 2 '#1f77b4')\n"
      "set cbrange [{}:{}]\nset cblabel 'robustness'\nset grid\nunset key\n",
      d,
      plot::quote(fmt::format("{}: searched values coloured by the robustness of {}",
                              p.controllers[c], p.requirement)),
      std::isfinite(lo) ? lo : -1.0,
      std::isfinite(hi) && hi > lo ? hi : (std::isfinite(lo) ? lo + 1 : 1.0));
  for (std::size_t i = 0; i < d; ++i) {
    values += fmt::format(
        "set ylabel {} noenhanced\nset xlabel {}\nplot {} using 2:{}:3 with points pt 7 ps 0.5 "
        "palette\n",
        plot::quote(p.search[i].name), i + 1 == d ? "'evaluation'" : "''",
        plot::quote(data.string()), 5 + i);
  }
  values += "unset multiplot\n";
  std::string s;
  for (const auto& [stem, text, height] :
       {std::tuple{fmt::format("rho_{}", label), body, 500},
        std::tuple{fmt::format("values_{}", label), values, static_cast<int>(180 * d + 120)}}) {
    for (bool png : {true, false}) {
      s += png ? fmt::format("set terminal pngcairo size 900,{} font ',11'\nset output {}\n",
                             height, plot::quote((fig / (stem + ".png")).string()))
               : fmt::format("set terminal svg size 900,{} dynamic\nset output {}\n", height,
                             plot::quote((fig / (stem + ".svg")).string()));
      s += text + "unset output\nreset\n";
    }
  }
  write_file_atomic(fig / fmt::format("falsify_{}.gp", label), s);
  if (!plot::run_gnuplot(gp, s).ok()) {
    if (log != nullptr) *log << "warning: gnuplot failed: falsification figures skipped\n";
    return false;
  }
  return true;
}

}  // namespace

FalsifyStats falsify_stats(const Problem& p, const std::vector<const RunRecord*>& runs) {
  FalsifyStats s;
  s.runs = static_cast<std::int64_t>(runs.size());
  std::vector<double> e;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto f = runs[i]->first_falsification(p.requirement_index);
    s.to_falsify.push_back(f);
    if (f) e.push_back(static_cast<double>(*f));
    const auto obj = [&](const RunRecord* r) {
      return r->evaluations.empty() ? falsify::kPenalty
                                    : r->evaluations[r->best].objective(p.requirement_index);
    };
    if (obj(runs[i]) < obj(runs[s.worst])) s.worst = i;  // ties: the lowest run
  }
  s.falsified = static_cast<std::int64_t>(e.size());
  if (!e.empty()) {
    double sum = 0.0;
    for (double v : e) sum += v;  // run order
    s.mean = sum / static_cast<double>(e.size());
    std::sort(e.begin(), e.end());
    s.median = campaign::percentile_sorted(e, 0.5);
    s.max = e.back();
  }
  return s;
}

std::string run_verdict(const Problem& p, const RunRecord& r) {
  const std::size_t q = p.requirement_index;
  if (r.evaluations.empty()) return "no evaluation";
  if (const auto f = r.first_falsification(q)) {
    const Evaluation& e = r.evaluations[static_cast<std::size_t>(*f - 1)];
    return fmt::format("falsified at evaluation {}: ρ = {}{} at {}", *f, rho_short(e.rho[q]),
                       e.status == falsify::Status::kDiverged ? " (diverged)" : "",
                       point_text(p, e));
  }
  const Evaluation& b = r.evaluations[r.best];
  return fmt::format("not falsified in {} evaluations; closest ρ = {} at {}", r.evaluations.size(),
                     rho_short(b.rho[q]), point_text(p, b));
}

std::string falsify_history_csv(const Problem& p, const std::vector<RunRecord>& runs) {
  std::string csv = "controller,run,evaluation";
  for (const auto& s : p.search) csv.append(",").append(s.name);
  for (const std::string& n : p.requirement_names) csv.append(",rho_").append(n);
  csv += ",status\n";
  for (const RunRecord& r : runs) {
    for (const Evaluation& e : r.evaluations) {
      csv += fmt::format("{},{},{}", p.controllers[r.controller], r.run, e.number);
      for (double v : e.values) csv.append(",").append(csv_number(v));
      for (double rho : e.rho) csv.append(",").append(robustness_text(rho));
      csv += fmt::format(",{}\n", falsify::to_string(e.status));
    }
  }
  return csv;
}

std::string counterexample_name(const Problem& p, const RunRecord& r) {
  return fmt::format("counterexamples/{}-run{}.yaml", file_label(p, r.controller), r.run);
}

std::string falsify_summary_json(const Problem& p, const std::vector<RunRecord>& runs) {
  const std::size_t q = p.requirement_index;
  json j;
  j["requirement"] = p.requirement;
  j["formula"] = p.formula;
  j["algorithm"] = p.algorithm;
  j["max_evaluations"] = p.max_evaluations;
  j["runs"] = p.runs;
  j["stop"] = p.stop_first ? "first" : "worst";
  json cs = json::object();
  const auto groups = by_controller(p, runs);
  for (std::size_t c = 0; c < p.controllers.size(); ++c) {
    const auto& rs = groups[c];
    const FalsifyStats s = falsify_stats(p, rs);
    json o;
    o["falsified"] = s.falsified;
    o["runs"] = s.runs;
    json e = json::array();
    for (const auto& f : s.to_falsify) e.push_back(f ? json(*f) : json(nullptr));
    o["evaluations_to_falsify"] = e;
    o["mean"] = s.falsified ? json(s.mean) : json(nullptr);
    o["median"] = s.falsified ? json(s.median) : json(nullptr);
    o["max"] = s.falsified ? json(s.max) : json(nullptr);
    json best = json::array();
    for (const RunRecord* r : rs) {
      if (r->evaluations.empty()) continue;
      const Evaluation& b = r->evaluations[r->best];
      best.push_back({{"run", r->run},
                      {"robustness", requirements::robustness_json<json>(b.rho[q])},
                      {"evaluation", b.number},
                      {"point", point_json(p, b)}});
    }
    o["best"] = best;
    if (!rs.empty() && !rs[s.worst]->evaluations.empty()) {
      const RunRecord& w = *rs[s.worst];
      const Evaluation& b = w.evaluations[w.best];
      o["worst"] = {{"run", w.run},
                    {"robustness", requirements::robustness_json<json>(b.rho[q])},
                    {"evaluation", b.number},
                    {"point", point_json(p, b)},
                    {"counterexample", counterexample_name(p, w)}};
    } else {
      o["worst"] = nullptr;
    }
    cs[p.controllers[c]] = o;
  }
  j["controllers"] = cs;
  return j.dump(2) + "\n";
}

void write_falsify_outputs(const fs::path& dir, const Problem& p,
                           const std::vector<RunRecord>& runs, bool plots, std::ostream* log,
                           const FalsifyOutputOptions& options) {
  const std::size_t q = p.requirement_index;
  std::error_code ec;
  fs::create_directories(dir / "counterexamples", ec);
  write_file_atomic(dir / "history.csv", falsify_history_csv(p, runs));
  const std::string& formula = p.formula;
  write_file_atomic(dir / "summary.json", falsify_summary_json(p, runs));
  // Every run's best point, as a scenario `quadtwist run` flies again.
  for (const RunRecord& r : runs) {
    if (r.evaluations.empty()) continue;
    const Evaluation& b = r.evaluations[r.best];
    std::string text = fmt::format(
        "# The best point of falsification run {} of {} on requirement {} ({}): robustness {}.\n"
        "# `quadtwist run` flies it again to the same robustness.\n",
        r.run, p.controllers[r.controller], p.requirement, p.file, robustness_text(b.rho[q]));
    try {
      text += to_yaml(falsify::point_scenario(p, r.controller, b.values));
    } catch (const InputError& e) {
      text += fmt::format("# (this point fails validation: {}: {})\n", e.key(), e.reason());
    }
    write_file_atomic(dir / counterexample_name(p, r), text);
  }
  // The worst point of each controller, flown again with its time series and figures.
  const auto groups = by_controller(p, runs);
  const auto gp = plots ? plot::find_gnuplot() : std::nullopt;
  if (plots && !gp && log != nullptr) {
    *log << "warning: gnuplot not found (install gnuplot-nox): falsification figures skipped\n";
  }
  std::string md = fmt::format("# Falsification of `{}`\n\n", p.requirement);
  md += fmt::format(
      "- file: `{}`; base: `{}`\n- requirement `{}`: `{}`\n- algorithm `{}`, at most {} "
      "evaluations per run, {} runs per controller, stop: {}\n- the box ({} searched values):\n\n",
      p.file, p.base.base, p.requirement, formula, p.algorithm, p.max_evaluations, p.runs,
      p.stop_first ? "first (a run ends at its first ρ < 0)"
                   : "worst (every run spends its budget)",
      p.search.size());
  md += "| searched value | keys | low | high |\n|---|---|---|---|\n";
  for (const auto& s : p.search) {
    std::string keys;
    for (const auto& t : s.targets) keys += (keys.empty() ? "`" : ", `") + t.path + "`";
    if (s.knot >= 0)
      keys = fmt::format("`wind.profile` at t = {} s",
                         p.profile_times[static_cast<std::size_t>(s.knot)]);
    md += fmt::format("| `{}` | {} | {} | {} |\n", s.name, keys, s.lower, s.upper);
  }
  md +=
      "\n## Results\n\nA search proves nothing when it finds nothing: \"not falsified\" is what "
      "it says, never \"holds\".\n\n"
      "| controller | falsified | evaluations to falsify (mean / median / max) | lowest ρ | "
      "counterexample |\n|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < p.controllers.size(); ++c) {
    const auto& rs = groups[c];
    if (rs.empty()) continue;
    const FalsifyStats s = falsify_stats(p, rs);
    const RunRecord& w = *rs[s.worst];
    const double wr = w.evaluations.empty() ? std::numeric_limits<double>::quiet_NaN()
                                            : w.evaluations[w.best].rho[q];
    md += fmt::format("| {} | {} of {} | {} | {} (run {}) | `{}` |\n", p.controllers[c],
                      s.falsified, s.runs,
                      s.falsified ? fmt::format("{:.1f} / {:.1f} / {:.0f}", s.mean, s.median, s.max)
                                  : std::string("—"),
                      rho_short(wr), w.run, counterexample_name(p, w));
  }
  for (std::size_t c = 0; c < p.controllers.size(); ++c) {
    const auto& rs = groups[c];
    if (rs.empty()) continue;
    md += fmt::format("\n### {}\n\n", p.controllers[c]);
    for (const RunRecord* r : rs) md += fmt::format("- run {}: {}\n", r->run, run_verdict(p, *r));
    const FalsifyStats s = falsify_stats(p, rs);
    const RunRecord& w = *rs[s.worst];
    if (w.evaluations.empty()) continue;
    const fs::path wdir = dir / "worst" / file_label(p, c);
    try {
      LoadedScenario ls;
      ls.scenario = falsify::point_scenario(p, c, w.evaluations[w.best].values);
      ls.source = counterexample_name(p, w);  // relative: the folder may move
      ls.name = fmt::format("{}-run{}", file_label(p, c), w.run);
      // The figures from every row, the CSV thinned as asked.
      SeriesColumns series;
      RunOutputOptions ro;
      ro.every = options.timeseries_every;
      ro.series = gp ? &series : nullptr;
      (void)run_and_write(ls, wdir, ro);
      bool drawn = false;
      if (gp)
        drawn = run_figures(wdir, ls.scenario, series, log, PlotOptions{options.svg, options.svg});
      md += fmt::format("\nThe lowest point (run {}) flown again: `worst/{}/`{}.\n", w.run,
                        file_label(p, c), drawn ? " (figures in its `figures/`)" : "");
    } catch (const InputError& e) {
      md += fmt::format("\nThe lowest point fails validation ({}: {}).\n", e.key(), e.reason());
    }
    if (gp) {
      fs::create_directories(dir / "figures", ec);
      if (plot_controller(dir / "figures", p, c, rs, *gp, log)) {
        md += fmt::format(
            "\n![robustness per evaluation](figures/rho_{0}.png)\n\n![searched values coloured "
            "by robustness](figures/values_{0}.png)\n",
            file_label(p, c));
      }
    }
  }
  md +=
      "\nFiles: `history.csv` (every evaluation), `summary.json`, `counterexamples/` (each "
      "run's best point as a scenario), `worst/` (each controller's lowest point flown "
      "again).\n";
  write_file_atomic(dir / "report.md", md);
}

std::string run_record_json(const RunRecord& r) {
  json j;
  j["controller"] = r.controller;
  j["run"] = r.run;
  j["best"] = r.best;
  json es = json::array();
  for (const Evaluation& e : r.evaluations) {
    json rho = json::array();
    for (double v : e.rho) rho.push_back(requirements::robustness_json<json>(v));
    es.push_back({{"number", e.number},
                  {"values", e.values},
                  {"rho", rho},
                  {"status", falsify::to_string(e.status)},
                  {"reason", e.reason}});
  }
  j["evaluations"] = es;
  return j.dump();
}

bool parse_run_record(const Problem& p, const std::string& text, RunRecord& r) {
  try {
    const json j = json::parse(text);
    r = RunRecord{};
    r.controller = j.at("controller").get<std::size_t>();
    r.run = j.at("run").get<std::int64_t>();
    r.best = j.at("best").get<std::size_t>();
    for (const json& e : j.at("evaluations")) {
      Evaluation v;
      v.number = e.at("number").get<std::int64_t>();
      v.values = e.at("values").get<std::vector<double>>();
      for (const json& x : e.at("rho")) v.rho.push_back(requirements::robustness_from_json(x));
      const std::string st = e.at("status").get<std::string>();
      v.status = st == "ok"         ? falsify::Status::kOk
                 : st == "diverged" ? falsify::Status::kDiverged
                                    : falsify::Status::kInvalid;
      v.reason = e.at("reason").get<std::string>();
      if (v.values.size() != p.search.size() || v.rho.size() != p.requirement_names.size()) {
        return false;
      }
      r.evaluations.push_back(std::move(v));
    }
    return r.controller < p.controllers.size() &&
           r.best < std::max<std::size_t>(1, r.evaluations.size());
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace quadtwist::report
