// quadtwist CLI — `reproduce`, section 9 "Which law survives"
// (docs/campaigns.md#which-law-survives). The campaign is campaigns/envelope-laws.yaml as written
// (compiled in), with the small form's overrides: flights per point from --survival-flights, 10-s
// flights (the steady window starts at 5 s as everywhere), then the command line's --set. The tuned
// table is tunings/envelope-laws.yaml with --tune-budget evaluations per contender and its
// validation flights at the base point as many as the campaign's flights per point.
#include "reproduce_survival.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "campaign.hpp"
#include "quadtwist/study/controller_name.hpp"
#include "quadtwist/study/survival.hpp"
#include "study_files.hpp"
#include "tune.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;
using study::SurvivalCurve;
using study::SurvivalTable;

namespace {

constexpr const char* kCampaignFile = "campaigns/envelope-laws.yaml";
constexpr const char* kTuningFile = "tunings/envelope-laws.yaml";
constexpr double kRequired = 0.9;  // claim 6, as in section 3

std::string g3(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : "∞"; }

/// What an axis is called in the tables (the key when it is none of the study's).
std::string axis_name(const SurvivalTable& t, std::size_t s) {
  static const std::map<std::string, std::string> names = {
      {"actuators.time_constant", "motor time constant [s]"},
      {"sensors.position.delay+sensors.velocity.delay+sensors.attitude.delay", "sensor delay [s]"},
      {"wind.turbulence.w20", "turbulence w20 [m/s]"},
      {"vehicle.drag", "vehicle drag [N·s/m]"},
      {"controller.model.mass", "controller's mass [kg]"},
      {"faults[0].effectiveness", "rotor 2 effectiveness"}};
  const auto it = names.find(t.sweeps[s]);
  std::string n = it != names.end() ? it->second : t.sweeps[s];
  // A two-sided question is two sweeps of one key: say which way each goes.
  const auto same = std::count(t.sweeps.begin(), t.sweeps.end(), t.sweeps[s]);
  if (same > 1 && t.values[s].size() >= 2) {
    n += std::stod(t.values[s][1]) < std::stod(t.values[s][0]) ? ", down" : ", up";
  }
  return n;
}

std::string names_of(const SurvivalTable& t, const std::vector<std::size_t>& idx) {
  if (idx.size() == t.contenders.size() && idx.size() > 1) return "all tie";
  std::string s;
  for (std::size_t i = 0; i < idx.size(); ++i) s += (i ? ", " : "") + t.contenders[idx[i]];
  return s.empty() ? std::string("none") : s;
}

std::string reach_text(const SurvivalTable& t, std::size_t s, const SurvivalCurve& c) {
  return fmt::format("{} ({})", study::margin_text(t, s, c.m.margin),
                     study::margin_text(t, s, c.m.point_margin));
}

/// The first sweep point whose value is the base scenario's own: where the base tables are
/// read (every sweep includes it, and by common random numbers every such point flies the
/// same flights).
campaign::SweepPoint base_point(const campaign::Campaign& c) {
  for (std::size_t s = 0; s < c.sweeps.size(); ++s) {
    const campaign::Sweep& sw = c.sweeps[s];
    for (std::size_t k = 0; k < sw.values.size(); ++k) {
      bool all = !sw.scale;
      for (std::size_t j = 0; j < sw.keys.size() && all; ++j) {
        const double v = sw.values[k].size() == 1 ? sw.values[k][0] : sw.values[k][j];
        for (double b : sw.keys[j].base) all = all && b == v;
      }
      if (all) return {static_cast<int>(s), static_cast<int>(k)};
    }
  }
  return {0, 0};
}

struct BaseStats {
  std::int64_t flights = 0, tracks = 0, flies = 0;
  double rmse_median = 0, u2_median = 0;
};

/// Per contender at one point: successes of each criterion, median steady RMSE (diverged
/// flights left out) and median chattering u2.
std::vector<BaseStats> base_stats(const campaign::Campaign& c,
                                  const std::vector<FlightRecord>& recs, campaign::SweepPoint p,
                                  std::size_t tracks, std::size_t flies) {
  std::vector<BaseStats> out;
  for (const std::string& ctl : c.controllers) {
    std::vector<FlightRecord> mine;
    BaseStats b;
    for (const FlightRecord& r : recs) {
      if (r.controller != ctl || r.sweep != p.sweep || r.sweep_index != p.index) continue;
      mine.push_back(r);
      ++b.flights;
      b.tracks += tracks < r.criteria.size() && r.criteria[tracks] ? 1 : 0;
      b.flies += flies < r.criteria.size() && r.criteria[flies] ? 1 : 0;
    }
    const study::FlightStats s = study::flight_stats(mine, "", c.duration);
    b.rmse_median = s.rmse_median;
    b.u2_median = s.chattering_median[1];
    out.push_back(b);
  }
  return out;
}

std::string rate_text(std::int64_t k, std::int64_t n) {
  const campaign::Interval w = campaign::wilson_interval(k, n);
  return fmt::format("{}/{} ({:.0f}–{:.0f} %)", k, n, 100 * w.low, 100 * w.high);
}

/// Whether a contender is an adaptive law: it flies astsmc.
std::vector<bool> adaptive_flags(const campaign::Campaign& c) {
  std::vector<bool> out;
  const campaign::SweepPoint p = campaign::sweep_points(c).front();
  for (const std::string& ctl : c.controllers) {
    const Scenario sc = campaign::flight_scenario(c, campaign::draw_flight(c, 0, p), ctl);
    out.push_back(sc.controller.type == ControllerType::kAstsmc);
  }
  return out;
}

/// The fewest successes of n whose Wilson lower end reaches the target, as words.
std::string needed(std::int64_t n, double target) {
  for (std::int64_t k = 0; k <= n; ++k) {
    if (campaign::wilson_interval(k, n).low >= target)
      return fmt::format("{} of {} successes", k, n);
  }
  return fmt::format("more than {} flights (even {} of {} cannot clear it)", n, n, n);
}

struct TunedRow {
  std::string contender;
  std::int64_t flights = 0, tracks = 0, flies = 0, def_tracks = 0, def_flies = 0;
};

std::int64_t successes(const std::vector<FlightRecord>& rs, std::size_t criterion) {
  std::int64_t n = 0;
  for (const FlightRecord& r : rs) n += criterion < r.criteria.size() && r.criteria[criterion];
  return n;
}

/// The tuned table: every contender of tunings/envelope-laws.yaml tuned with the same
/// budget on the same flights, then flown (defaults and tuned) on held-back flights at the
/// base point.
std::vector<TunedRow> tuned_table(const ReproduceArgs& a, const std::vector<std::string>& sets,
                                  const fs::path& dir) {
  YAML::Node root = YAML::Load(kEnvelopeLawsTuning);
  root["tune"]["optimizer"]["max_evaluations"] = a.tune_budget;
  root["tune"]["validate_on"]["flights"] = a.survival_flights;
  YAML::Emitter em;
  em << root;
  const tune::Tuning t = tune::parse_tuning(em.c_str(), kTuningFile, sets);
  std::cerr << fmt::format(
      "reproduce: section 9, {} contenders tuned with {} evaluations each on {} flights\n",
      t.tunings.size(), a.tune_budget, t.evaluation.size());
  std::vector<TunedRow> rows;
  for (const tune::ControllerTuning& ct : t.tunings) {
    TunedController tc = run_tuning(t, ct, a.jobs, true, nullptr);
    const fs::path d = dir / study::ControllerName::controller_file_name(ct.controller);
    measure(t, tc, d, false, a.jobs);
    write_tune_outputs(d, t, tc, false, a.jobs);
    // The study's criteria, in its order: tracks, then flies.
    const std::size_t tk = 0, fk = 1;
    TunedRow r;
    r.contender = ct.controller;
    r.flights = static_cast<std::int64_t>(tc.validation.tuned_runs.size());
    r.tracks = successes(tc.validation.tuned_runs, tk);
    r.flies = successes(tc.validation.tuned_runs, fk);
    r.def_tracks = successes(tc.validation.def_runs, tk);
    r.def_flies = successes(tc.validation.def_runs, fk);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

SurvivalSection survival_section(const ReproduceArgs& a, const fs::path& out) {
  SurvivalSection sec;
  std::string& md = sec.markdown;
  md = "## 9. Which law survives\n\n";
  if (a.survival_flights <= 0) {
    md += "Skipped (`--survival-flights 0`).\n\n";
    return sec;
  }
  // The small form: the study file as written, its flights per point replaced, 10-s flights.
  YAML::Node root = YAML::Load(kEnvelopeLawsCampaign);
  const std::int64_t full_flights = root["campaign"]["flights"].as<std::int64_t>();
  root["campaign"]["flights"] = a.survival_flights;
  YAML::Emitter em;
  em << root;
  std::vector<std::string> sets = {"duration=10"};
  sets.insert(sets.end(), a.sets.begin(), a.sets.end());
  const campaign::Campaign c = campaign::parse_campaign(em.c_str(), kCampaignFile, sets);
  const std::size_t points = campaign::sweep_points(c).size();
  const double steady_after =
      parse_scenario(c.base_text, c.base_source, c.sets).metrics.steady_after;
  std::cerr << fmt::format(
      "reproduce: section 9, which law survives: {} contenders × {} sweep points × {} flights "
      "of {} s\n",
      c.controllers.size(), points, c.flights, c.duration);
  const std::vector<FlightRecord> recs = run_campaign_in_memory(c, a.jobs, false);
  const fs::path dir = out / "survival";
  write_campaign_outputs(dir, c, recs, !a.no_plots);
  sec.folders.push_back(dir);

  const SurvivalTable t = study::survival_table(c, recs, adaptive_flags(c));
  const std::size_t tracks = t.criterion("tracks"), flies = t.criterion("flies");
  const std::size_t smc = t.contender("smc"), paper = t.contender("paper");
  const campaign::SweepPoint bp = base_point(c);
  const std::vector<BaseStats> base = base_stats(c, recs, bp, tracks, flies);

  md += fmt::format(
      "Is there an adaptive super-twisting law that keeps the paper's promise in a real "
      "vehicle? `{}` flies nine contenders on the same flights: the paper's law (μ = 0), the "
      "dead band (μ = 0.05), the dual-layer and barrier gain laws with and without the "
      "anti-windup freeze (docs/controller.md#dual-layer, #barrier, #anti-windup), and the "
      "fixed-gain stsmc, smc and pid, each with its defaults. The base point is "
      "`paper-realistic` moved to where more than one law can succeed: motors with a 0.02-s "
      "time constant, light turbulence (w20 = 7.72 m/s), the real drag 0.4 N·s/m (the "
      "controller assumes 0.02), and a neutral rotor fault to sweep. Per flight the inertia "
      "(× U(0.8, 1.2) per element) and the start position (U(−0.5, 0.5) m per axis) are "
      "drawn. Each sweep moves one axis away from the base, the easiest value first; every "
      "point flies the same flights. Here in its small form: {} flights per point, {:g}-s "
      "flights (steady window from {:g} s), {} points, {} runs. The full study ({} flights per "
      "point, 20-s flights) is `quadtwist campaign {}`, its tuned table `quadtwist tune {}`.\n\n",
      kCampaignFile, c.flights, c.duration, steady_after, points, recs.size(), full_flights,
      kCampaignFile, kTuningFile);
  md += fmt::format(
      "Two criteria: **tracks** (steady RMSE ‖e_p‖ ≤ 5 cm, tilt ≤ 60°, not diverged) and "
      "**flies** (steady RMSE ≤ 0.5 m, tilt ≤ 60°, not diverged). A cell is `T margin (point "
      "margin) · F margin (point margin)`: the margin is the last value up to which the "
      "Wilson 95 % lower end of the success rate stays ≥ {:.0f} % at every value, the point "
      "margin the last value whose success rate is ≥ {:.0f} % (docs/campaigns.md#envelopes); "
      "`none`: the first value already fails. Best per column in bold. Beside it, at the "
      "base point: the median steady RMSE (undiverged flights) and the median chattering of "
      "u2. With {} flights, a margin needs {} at every value up to it.\n\n",
      100 * t.target, 100 * t.target, c.flights, needed(c.flights, t.target));
  // The table.
  md += "| contender |";
  for (std::size_t s = 0; s < t.sweeps.size(); ++s) md += fmt::format(" {} |", axis_name(t, s));
  md += " steady RMSE at base | chattering u2 at base |\n|---|";
  for (std::size_t s = 0; s < t.sweeps.size(); ++s) md += "---|";
  md += "---|---|\n";
  std::vector<std::vector<std::size_t>> best_t, best_f;
  for (std::size_t s = 0; s < t.sweeps.size(); ++s) {
    best_t.push_back(study::widest(t, tracks, s));
    best_f.push_back(study::widest(t, flies, s));
  }
  auto bold = [](const std::string& x, bool b) { return b ? "**" + x + "**" : x; };
  auto in = [](const std::vector<std::size_t>& v, std::size_t i) {
    return std::find(v.begin(), v.end(), i) != v.end();
  };
  for (std::size_t i = 0; i < t.contenders.size(); ++i) {
    md += fmt::format("| {} |", t.contenders[i]);
    for (std::size_t s = 0; s < t.sweeps.size(); ++s) {
      md += fmt::format(" T {} · F {} |",
                        bold(reach_text(t, s, t.at(tracks, s, i)), in(best_t[s], i)),
                        bold(reach_text(t, s, t.at(flies, s, i)), in(best_f[s], i)));
    }
    md += fmt::format(" {} m | {} |\n", g3(base[i].rmse_median), g3(base[i].u2_median));
  }
  md += fmt::format(
      "\nFiles: `survival/report.md` (the campaign's own report: margin table, success per "
      "value with Wilson bands), `survival/envelope.csv`, `survival/flights.csv`, "
      "`survival/worst/` (re-runnable).\n\n");
  // Verdicts.
  md += "**Verdicts:**\n\n";
  md += "- Widest margin on each axis (tracks / flies):";
  for (std::size_t s = 0; s < t.sweeps.size(); ++s) {
    const auto& bt = best_t[s];
    const auto& bf = best_f[s];
    md += fmt::format("{} {}: {} ({}) / {} ({})", s ? ";" : "", axis_name(t, s), names_of(t, bt),
                      reach_text(t, s, t.at(tracks, s, bt[0])), names_of(t, bf),
                      reach_text(t, s, t.at(flies, s, bf[0])));
  }
  md += ".\n";
  const std::vector<std::size_t> win_t = study::adaptive_winners(t, tracks);
  const std::vector<std::size_t> win_f = study::adaptive_winners(t, flies);
  auto winners = [&](const std::vector<std::size_t>& w) {
    return w.empty() ? std::string("no adaptive law does") : names_of(t, w) + " does";
  };
  md += fmt::format(
      "- Does any adaptive law beat every fixed-gain law (stsmc, smc, pid) on every axis "
      "(its margin, then its point margin, strictly further)? Tracks: {}. Flies: {}.\n",
      winners(win_t), winners(win_f));
  // Claim 6, absolutely and relatively.
  std::string abs_line, rel_line;
  std::vector<std::string> rel_console;
  for (std::size_t i = 0; i < t.contenders.size(); ++i) {
    if (!t.adaptive[i]) continue;
    const std::string v = study::absolute_verdict(base[i].tracks, base[i].flights, kRequired);
    abs_line += fmt::format("{} {} {} (**{}**)", abs_line.empty() ? "" : ";", t.contenders[i],
                            rate_text(base[i].tracks, base[i].flights), v);
    if (smc < t.contenders.size()) {
      std::vector<std::string> axes;
      for (std::size_t s = 0; s < t.sweeps.size(); ++s) {
        if (study::more_robust_than(t.at(flies, s, i), t.at(flies, s, smc)))
          axes.push_back(axis_name(t, s));
      }
      rel_line += fmt::format("\n  - {}: on {} of {} axes{}{}", t.contenders[i], axes.size(),
                              t.sweeps.size(), axes.empty() ? "" : ": ", fmt::join(axes, "; "));
      rel_console.push_back(fmt::format("{} {}/{}", t.contenders[i], axes.size(), t.sweeps.size()));
    }
  }
  md += fmt::format(
      "- Claim 6 (robust to disturbances and model uncertainty), absolutely, by section 3's "
      "criterion at the base point (tracks; holds when the Wilson lower end ≥ 90 %, does not "
      "hold when its upper end is below): {}.\n",
      abs_line);
  if (smc < t.contenders.size()) {
    md += fmt::format(
        "- Claim 6 relatively, against the paper's own comparator smc (flies): a law is more "
        "robust than smc on an axis when its margin reaches at least as far along the list "
        "(`none` reaches nowhere; two `none`s compare the first value) and its success rate "
        "at smc's margin is not lower (Wilson intervals that do not overlap are a "
        "difference). More robust than smc:{}\n",
        rel_line);
  }
  md += "\n";
  // The tuned table at the base point.
  if (a.tune_budget > 0) {
    const std::vector<TunedRow> rows = tuned_table(a, sets, dir / "tuned");
    md += fmt::format(
        "**Tuned at the base point.** Each contender tuned by `quadtwist tune {}` with the "
        "same budget ({} evaluation(s), `--tune-budget`) on the same flights, the built-in "
        "parameter set of its law (docs/tuning.md#built-in-parameter-sets), then flown with "
        "its defaults and tuned on {} held-back flights at the base point:\n\n",
        kTuningFile, a.tune_budget, a.survival_flights);
    md +=
        "| contender | tuned: tracks | tuned: flies | defaults: tracks | defaults: flies |\n"
        "|---|---|---|---|---|\n";
    for (const TunedRow& r : rows) {
      md += fmt::format("| {} | {} | {} | {} | {} |\n", r.contender, rate_text(r.tracks, r.flights),
                        rate_text(r.flies, r.flights), rate_text(r.def_tracks, r.flights),
                        rate_text(r.def_flies, r.flights));
    }
    md += "\nFiles: `survival/tuned/<contender>/` (tuned.yaml, history.csv, report.md).\n\n";
  } else {
    md += "The tuned table is skipped (`--tune-budget 0`).\n\n";
  }
  if (!a.no_plots) {
    for (std::size_t s = 0; s < t.sweeps.size(); ++s) {
      const fs::path p = dir / "figures" / fmt::format("envelope_success_{}.png", s);
      std::error_code ec;
      if (fs::exists(p, ec))
        md += fmt::format("![envelope {}](survival/figures/envelope_success_{}.png)\n", s, s);
    }
    md += "\n";
  }
  // Console.
  sec.console.push_back(fmt::format(
      "  section 9 which law survives ({} flights/point): an adaptive law beating every "
      "fixed-gain law on every axis: tracks {}, flies {}",
      c.flights, win_t.empty() ? "none" : names_of(t, win_t),
      win_f.empty() ? "none" : names_of(t, win_f)));
  std::string widest_line = "  section 9 widest tracks margin:";
  for (std::size_t s = 0; s < t.sweeps.size(); ++s)
    widest_line += fmt::format("{} {} {}", s ? ";" : "", axis_name(t, s), names_of(t, best_t[s]));
  sec.console.push_back(widest_line);
  if (paper < t.contenders.size()) {
    sec.console.push_back(fmt::format(
        "  section 9 claim 6: absolute (paper's law, base point) {}; more robust than smc "
        "(flies, axes): {}",
        study::absolute_verdict(base[paper].tracks, base[paper].flights, kRequired),
        fmt::join(rel_console, ", ")));
  }
  return sec;
}

}  // namespace quadtwist::app
