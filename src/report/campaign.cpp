// quadtwist — the files of a campaign (report/campaign.hpp): flights.csv, summary.json,
// report.md and worst/; the figures are campaign_figures.cpp's, the envelope's files
// envelope.cpp's.
#include "quadtwist/report/campaign.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "campaign_internal.hpp"
#include "envelope.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/report/number.hpp"
#include "quadtwist/requirements/robustness_json.hpp"
#include "quadtwist/study/controller_name.hpp"
#include "quadtwist/study/envelope.hpp"
#include "quadtwist/study/stats.hpp"

namespace quadtwist::report {

namespace fs = std::filesystem;
using campaign::FlightRecord;
using detail::bin_edges;
using detail::bin_of;
using detail::Column;
using detail::kBins;
using detail::metric_index;
using nlohmann::json;

namespace {

constexpr int kWorst = 5;

/// Worst first: diverged (earliest first), then the largest steady RMSE.
bool worse(const FlightRecord& a, const FlightRecord& b) {
  if (a.ok != b.ok) return !a.ok;
  if (!a.ok && a.diverged_at != b.diverged_at) return a.diverged_at < b.diverged_at;
  const std::size_t k = metric_index("steady_rmse_p");
  if (a.ok && a.metrics[k] != b.metrics[k]) return a.metrics[k] > b.metrics[k];
  if (a.flight != b.flight) return a.flight < b.flight;
  return std::pair(a.sweep, a.sweep_index) < std::pair(b.sweep, b.sweep_index);
}

/// worst/CONTROLLER/flight-I.yaml, with the sweep point when the campaign has sweeps.
std::string worst_name(const FlightRecord& r) {
  return r.sweep < 0 ? fmt::format("flight-{}.yaml", r.flight)
                     : fmt::format("flight-{}-sweep{}-{}.yaml", r.flight, r.sweep, r.sweep_index);
}

/// Per requirement of one controller's flights: how many hold (a diverged flight holds
/// nothing), and the mean / median / p95 of the finite robustness values, with the count of
/// the others (docs/requirements.md#outputs).
json requirement_stats(const campaign::Campaign& c, const std::vector<FlightRecord>& recs,
                       const std::string& ctl) {
  json out = json::object();
  for (std::size_t q = 0; q < c.requirements.size(); ++q) {
    std::vector<double> v;
    std::int64_t n = 0, holds = 0, non_finite = 0;
    for (const FlightRecord& r : recs) {
      if (r.controller != ctl || q >= r.rho.size()) continue;
      ++n;
      if (r.ok && r.rho[q] >= 0.0) ++holds;
      if (std::isfinite(r.rho[q])) {
        v.push_back(r.rho[q]);
      } else {
        ++non_finite;
      }
    }
    double sum = 0.0;
    for (double x : v) sum += x;  // flight order
    const double mean = v.empty() ? 0.0 : sum / static_cast<double>(v.size());
    std::sort(v.begin(), v.end());
    const campaign::Interval w = campaign::wilson_interval(holds, n);
    auto nn = [&](double x) { return v.empty() ? json(nullptr) : json(x); };
    out[c.requirements[q]] = {
        {"flights", n},
        {"holds", holds},
        {"rate", n ? static_cast<double>(holds) / static_cast<double>(n) : 0.0},
        {"wilson_95", {w.low, w.high}},
        {"finite", v.size()},
        {"non_finite", non_finite},
        {"mean", nn(mean)},
        {"median", nn(campaign::percentile_sorted(v, 0.5))},
        {"p95", nn(campaign::percentile_sorted(v, 0.95))},
        {"min", nn(v.empty() ? 0.0 : v.front())}};
  }
  return out;
}

}  // namespace

void write_campaign_outputs(const fs::path& dir, const campaign::Campaign& c,
                            const std::vector<FlightRecord>& recs, bool plots, std::ostream* log) {
  std::error_code dir_ec;
  fs::create_directories(dir, dir_ec);
  const std::vector<std::string> drawn = campaign::drawn_columns(c);
  const auto& mnames = metric_names();
  // flights.csv
  const bool swept = !c.sweeps.empty();
  // docs/campaigns.md#envelopes: the sweep point leads, as the rows are sorted by it.
  std::string csv = swept ? "sweep,sweep_value,flight,controller,seed" : "flight,controller,seed";
  for (const std::string& d : drawn) csv.append(",").append(d);
  csv += ",status,diverged_at,success";
  for (const campaign::Criterion& k : c.criteria) csv += ",success_" + k.name;
  for (const std::string& m : mnames) csv.append(",").append(m);
  for (const char* g : {"lambda1_final_", "lambda1_max_"}) {
    for (const char* ax : {"x", "y", "z", "phi", "theta", "psi"})
      csv += fmt::format(",{}{}", g, ax);
  }
  for (const std::string& q : c.requirements) csv.append(",rho_").append(q);
  csv += "\n";
  for (const FlightRecord& r : recs) {
    if (swept) {
      const campaign::Sweep& sw = c.sweeps[static_cast<std::size_t>(r.sweep)];
      csv += fmt::format("{},{},", sw.label, campaign::sweep_value_text(sw, r.sweep_index));
    }
    csv += fmt::format("{},{},{}", r.flight, r.controller, r.seed);
    for (double v : r.values) csv.append(",").append(csv_number(v));
    csv += fmt::format(",{},{},{}", r.ok ? "ok" : "diverged",
                       r.ok ? std::string() : csv_number(r.diverged_at), r.success ? 1 : 0);
    for (bool k : r.criteria) csv += k ? ",1" : ",0";
    for (double v : r.metrics) csv.append(",").append(csv_number(v));
    for (const auto* g : {&r.lambda1_final, &r.lambda1_max}) {
      for (int i = 0; i < 6; ++i)
        csv.append(",").append(*g ? csv_number((**g)[static_cast<std::size_t>(i)]) : std::string());
    }
    for (double v : r.rho) csv.append(",").append(requirements::robustness_text(v));
    csv += "\n";
  }
  write_file_atomic(dir / "flights.csv", csv);

  // Statistics.
  std::vector<Column> cols;
  for (std::size_t j = 0; j < drawn.size(); ++j) cols.push_back({drawn[j], j});
  const std::vector<study::FlightStats> stats = study::controller_stats(c, recs);
  json summary;
  summary["campaign"] = json::parse(c.manifest);
  summary["runs"] = recs.size();
  json per = json::object();
  std::map<std::string, std::vector<const FlightRecord*>> worst;
  for (std::size_t ci = 0; ci < c.controllers.size(); ++ci) {
    const std::string& ctl = c.controllers[ci];
    const study::FlightStats& s = stats[ci];
    json j;
    j["flights"] = s.flights;
    j["successes"] = s.successes;
    j["success_rate"] =
        s.flights ? static_cast<double>(s.successes) / static_cast<double>(s.flights) : 0.0;
    j["wilson_95"] = {s.wilson.low, s.wilson.high};
    j["divergences"] = s.divergences;
    json mj = json::object();
    for (std::size_t m = 0; m < mnames.size(); ++m) {
      std::vector<double> v;
      for (const FlightRecord& r : recs) {
        if (r.controller == ctl && std::isfinite(r.metrics[m])) v.push_back(r.metrics[m]);
      }
      std::sort(v.begin(), v.end());
      double sum = 0;
      for (double x : v) sum += x;
      auto nn = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
      mj[mnames[m]] = {
          {"n", v.size()},
          {"mean", v.empty() ? json(nullptr) : json(sum / static_cast<double>(v.size()))},
          {"median", nn(campaign::percentile_sorted(v, 0.5))},
          {"p95", nn(campaign::percentile_sorted(v, 0.95))},
          {"max", v.empty() ? json(nullptr) : json(v.back())}};
    }
    j["metrics"] = mj;
    if (!c.requirements.empty()) j["requirements"] = requirement_stats(c, recs, ctl);
    std::vector<const FlightRecord*> mine;
    for (const FlightRecord& r : recs) {
      if (r.controller == ctl) mine.push_back(&r);
    }
    std::sort(mine.begin(), mine.end(),
              [](const FlightRecord* a, const FlightRecord* b) { return worse(*a, *b); });
    if (mine.size() > kWorst) mine.resize(kWorst);
    json wj = json::array();
    for (const FlightRecord* r : mine) wj.push_back(r->flight);
    j["worst_flights"] = wj;
    worst[ctl] = mine;
    // Dependence on each varied column: equal-count bins.
    json dep = json::object();
    for (const Column& col : cols) {
      std::vector<double> all;
      for (const FlightRecord& r : recs) all.push_back(r.values[col.index]);
      const std::vector<double> e = bin_edges(all);
      json bins = json::array();
      for (int b = 0; b < kBins; ++b) {
        int n = 0, ok = 0;
        std::vector<double> rm;
        for (const FlightRecord* r : [&] {
               std::vector<const FlightRecord*> v;
               for (const FlightRecord& x : recs)
                 if (x.controller == ctl) v.push_back(&x);
               return v;
             }()) {
          if (bin_of(r->values[col.index], e) != b) continue;
          ++n;
          ok += r->success ? 1 : 0;
          if (std::isfinite(r->metrics[metric_index("steady_rmse_p")]))
            rm.push_back(r->metrics[metric_index("steady_rmse_p")]);
        }
        std::sort(rm.begin(), rm.end());
        const double med = campaign::percentile_sorted(rm, 0.5);
        bins.push_back({{"from", e[static_cast<std::size_t>(b)]},
                        {"to", e[static_cast<std::size_t>(b + 1)]},
                        {"flights", n},
                        {"success_rate", n ? json(static_cast<double>(ok) / n) : json(nullptr)},
                        {"median_steady_rmse_p", std::isfinite(med) ? json(med) : json(nullptr)}});
      }
      dep[col.name] = bins;
    }
    j["by_key"] = dep;
    per[ctl] = j;
  }
  summary["controllers"] = per;
  const study::Envelope env = study::envelope(c, recs);
  if (!c.criteria.empty()) summary["criteria"] = criteria_json(c, recs);
  if (swept) {
    summary["envelope"] = envelope_json(c, env);
    write_file_atomic(dir / "envelope.csv", envelope_csv(c, env));
  }
  write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");

  // worst/<controller>/flight-<i>.yaml
  std::error_code ec;
  fs::remove_all(dir / "worst", ec);
  for (const auto& [ctl, list] : worst) {
    // Folder names replace every character outside [A-Za-z0-9_-] (docs/controller.md#law-names).
    const std::string folder = study::ControllerName::controller_file_name(ctl);
    fs::create_directories(dir / "worst" / folder, ec);
    for (const FlightRecord* r : list) {
      campaign::FlightDraw d;
      d.flight = r->flight;
      d.sweep = r->sweep;
      d.sweep_index = r->sweep_index;
      d.seed = r->seed;
      d.values = r->values;
      write_file_atomic(dir / "worst" / folder / worst_name(*r),
                        to_yaml(campaign::flight_scenario(c, d, ctl)));
    }
  }

  // report.md
  std::string md = fmt::format("# Campaign `{}`\n\n", c.file);
  md += fmt::format(
      "Base scenario `{}`{}; {} flights × {} controllers ({}), campaign seed {}, {} s each. "
      "Every controller flies the same draws. Success: status ok",
      c.base, c.sets.empty() ? "" : " with --set", c.flights, c.controllers.size(),
      fmt::join(c.controllers, ", "), c.seed, c.duration);
  for (const auto& [m, b] : c.success) md += fmt::format(", {} ≤ {}", m, b);
  for (const std::string& q : c.success_requirements)
    md += fmt::format(", requirement `{}` holds", q);
  if (!c.criteria.empty()) {
    md += fmt::format(" (criterion `{}`, the first of", c.criteria[0].name);
    for (const campaign::Criterion& k : c.criteria) {
      md += fmt::format(" `{}`:", k.name);
      for (const auto& [m, b] : k.bounds) md += fmt::format(" {} ≤ {}", m, b);
      md += ";";
    }
    md.pop_back();
    md += ")";
  }
  md +=
      ". Definitions of the metrics: docs/metrics.md; the file format and the draws: "
      "docs/campaigns.md.\n\n";
  if (swept) {
    md += fmt::format(
        "Swept: each of the {} flights is flown at every grid value of every sweep with the "
        "same draws.\n\n",
        c.flights);
    md += margin_table(c, env);
  }
  if (!c.vary.empty()) {
    md += "Varied:\n\n";
    for (const campaign::VaryKey& v : c.vary) {
      const auto& d = v.dist;
      std::string what;
      switch (d.kind) {
        case campaign::DistKind::kUniform:
          what = fmt::format("uniform [{}, {}]", d.a, d.b);
          break;
        case campaign::DistKind::kNormal:
          what = fmt::format("normal (mean {}, std {})", d.a, d.b);
          break;
        case campaign::DistKind::kLognormal:
          what = fmt::format("lognormal (μ {}, σ {})", d.a, d.b);
          break;
        case campaign::DistKind::kChoice:
          what = fmt::format("choice of {}", fmt::join(d.choices, ", "));
          break;
      }
      if (d.scale) what.insert(0, "× base value, ");
      if (d.min) what += fmt::format(", ≥ {}", *d.min);
      if (d.max) what += fmt::format(", ≤ {}", *d.max);
      md += fmt::format("- `{}`: {}\n", v.path, what);
    }
    md += "\n";
  }
  md +=
      "## Per controller\n\n| controller | success | 95 % Wilson interval | diverged | steady RMSE "
      "median [m] | p95 | max | mean |\n|---|---|---|---|---|---|---|---|\n";
  for (const study::FlightStats& s : stats) {
    md += fmt::format(
        "| {} | {}/{} ({:.1f} %) | {:.1f}–{:.1f} % | {} | {} | {} | {} | {} |\n", s.controller,
        s.successes, s.flights,
        s.flights ? 100.0 * static_cast<double>(s.successes) / static_cast<double>(s.flights) : 0.0,
        100.0 * s.wilson.low, 100.0 * s.wilson.high, s.divergences,
        table_number(s.rmse_median, kNoValue), table_number(s.rmse_p95, kNoValue),
        table_number(s.rmse_max, kNoValue), table_number(s.rmse_mean, kNoValue));
  }
  md +=
      "\nThe RMSE statistics are over the flights that did not diverge. Every metric's mean, "
      "median, p95 and max are in `summary.json`; every run is a row of `flights.csv`.\n\n";
  if (!c.requirements.empty()) {
    // docs/requirements.md#outputs: a diverged flight holds nothing; ρ statistics over the
    // finite values.
    md +=
        "## Requirements\n\nA requirement holds in a flight when its robustness ρ ≥ 0 and the "
        "flight did not diverge; the median and p95 of ρ are over the finite values (`rho_NAME` "
        "in `flights.csv`).\n\n| controller | requirement | holds | median ρ | p95 ρ | non-finite "
        "|\n|---|---|---|---|---|---|\n";
    for (const std::string& ctl : c.controllers) {
      const json rs = requirement_stats(c, recs, ctl);
      for (const std::string& q : c.requirements) {
        const json& e = rs.at(q);
        auto num = [](const json& x) {
          return x.is_null() ? std::string(kNoValue) : fmt::format("{:.4g}", x.get<double>());
        };
        md += fmt::format("| {} | `{}` | {}/{} | {} | {} | {} |\n", ctl, q,
                          e["holds"].get<std::int64_t>(), e["flights"].get<std::int64_t>(),
                          num(e["median"]), num(e["p95"]), e["non_finite"].get<std::int64_t>());
      }
    }
    md += "\n";
  }
  md +=
      "## Worst flights\n\nDiverged flights first (earliest first), then the largest steady "
      "RMSE. Each file re-runs with `quadtwist run FILE`.\n\n";
  for (const auto& [ctl, list] : worst) {
    md += fmt::format("- {}:", ctl);
    for (const FlightRecord* r : list) {
      md += fmt::format(
          " [flight {}{}](worst/{}/{}) ({})", r->flight,
          r->sweep < 0
              ? std::string()
              : fmt::format(" at {} = {}", c.sweeps[static_cast<std::size_t>(r->sweep)].label,
                            campaign::sweep_value_text(c.sweeps[static_cast<std::size_t>(r->sweep)],
                                                       r->sweep_index)),
          study::ControllerName::controller_file_name(ctl), worst_name(*r),
          r->ok ? fmt::format("{:.3g} m", r->metrics[metric_index("steady_rmse_p")])
                : fmt::format("diverged at {:.2f} s", r->diverged_at));
    }
    md += "\n";
  }
  md += "\n";
  if (!cols.empty()) {
    md +=
        "## How success depends on each varied key\n\nSuccess rate per controller in 5 "
        "equal-count bins of the drawn value:\n\n";
    for (const Column& col : cols) {
      md += fmt::format("**`{}`**\n\n| bin |", col.name);
      for (const std::string& ctl : c.controllers) md += fmt::format(" {} |", ctl);
      md += "\n|---|";
      for (std::size_t i = 0; i < c.controllers.size(); ++i) md += "---|";
      md += "\n";
      const json& any = per[c.controllers[0]]["by_key"][col.name];
      for (int b = 0; b < kBins; ++b) {
        md += fmt::format("| {:.4g} – {:.4g} |",
                          any[static_cast<std::size_t>(b)]["from"].get<double>(),
                          any[static_cast<std::size_t>(b)]["to"].get<double>());
        for (const std::string& ctl : c.controllers) {
          const json& bj = per[ctl]["by_key"][col.name][static_cast<std::size_t>(b)];
          md += bj["success_rate"].is_null()
                    ? std::string(" — |")
                    : fmt::format(" {:.0f} % |", 100.0 * bj["success_rate"].get<double>());
        }
        md += "\n";
      }
      md += "\n";
    }
  }
  if (plots) {
    std::vector<std::string> figs = detail::draw_campaign_figures(dir, c, recs, cols, log);
    for (std::string& f : draw_envelope_figures(dir, c, env)) figs.push_back(std::move(f));
    if (!figs.empty()) {
      md += "## Figures\n\n";
      for (const std::string& f : figs) md += fmt::format("![{}](figures/{}.png)\n", f, f);
      md += "\n";
    }
  }
  write_file_atomic(dir / "report.md", md);
}

}  // namespace quadtwist::report
