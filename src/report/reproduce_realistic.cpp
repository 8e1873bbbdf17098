// quadtwist — `reproduce`, section 7 of report.md: the realistic world's tables, the
// one-layer-at-a-time ablations, what the runs say and the figures
// (report/reproduce_sections.hpp; docs/realistic-world.md).
#include <fmt/format.h>

#include <string>
#include <system_error>
#include <vector>

#include "quadtwist/report/figures.hpp"
#include "quadtwist/report/number.hpp"
#include "quadtwist/report/reproduce_sections.hpp"

namespace quadtwist::report {

namespace fs = std::filesystem;
using study::RealisticOutcome;
using study::RealisticVariant;
using study::RunRecord;
using study::steady_rmse_norm;

namespace {

std::string g3(double v) { return table_number(v, kNoValue, "{:.3g}"); }

RealisticOutcome outcome(const RunRecord& r) { return study::realistic_outcome(r); }

std::string cell(const RunRecord& r) {
  switch (outcome(r)) {
    case RealisticOutcome::kTracks:
      return fmt::format("tracks ({:.3g} m)", steady_rmse_norm(r));
    case RealisticOutcome::kLoses:
      return fmt::format("**loses** ({:.3g} m, {:.0f}°)", steady_rmse_norm(r),
                         r.result.metrics.max_tilt_deg);
    case RealisticOutcome::kDiverges:
      return fmt::format("**diverges** at {:.2f} s", r.result.diverged_at);
  }
  return "?";
}

std::string state(const RunRecord& r) {
  switch (outcome(r)) {
    case RealisticOutcome::kTracks:
      return fmt::format("tracks (steady RMSE {:.3g} m)", steady_rmse_norm(r));
    case RealisticOutcome::kLoses:
      return fmt::format("flies but loses tracking (steady RMSE {:.3g} m, tilt up to {:.0f}°)",
                         steady_rmse_norm(r), r.result.metrics.max_tilt_deg);
    case RealisticOutcome::kDiverges:
      return fmt::format("diverges at t = {:.2f} s ({})", r.result.diverged_at, r.result.reason);
  }
  return std::string();
}

const char* word(RealisticOutcome o) {
  return o == RealisticOutcome::kTracks  ? "tracks"
         : o == RealisticOutcome::kLoses ? "loses"
                                         : "diverges";
}

std::string join_labels(const std::vector<std::string>& v) {
  if (v.empty()) return "none";
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    s += (i == 0 ? "" : (i + 1 == v.size() ? " and " : ", ")) + v[i];
  }
  return s;
}

}  // namespace

RealisticFigures realistic_figures(const study::RealisticRuns& runs, const fs::path& out, int jobs,
                                   std::ostream* log, const PlotOptions& options) {
  RealisticFigures f;
  f.plots = true;
  if (log) *log << "reproduce: drawing the realistic-world figures\n";
  const std::size_t nc = runs.controllers.size();
  const auto& main = runs.main;
  std::vector<RunRecord> w(main.begin(), main.begin() + static_cast<std::ptrdiff_t>(nc));
  std::vector<RunRecord> r(main.begin() + static_cast<std::ptrdiff_t>(nc), main.end());
  for (std::size_t i = 0; i < nc; ++i) {
    w[i].label = runs.controllers[i].label;
    r[i].label = runs.controllers[i].label;
  }
  f.wind = comparison_figures(out, "wind", "paper-wind: every controller", w, log, options);
  f.realistic =
      comparison_figures(out, "realistic", "paper-realistic: every controller", r, log, options);
  const RunRecord& db = main[nc + 1];  // paper-realistic, dead band
  f.dead_band_drawn =
      run_figures_parallel(std::vector<const RunRecord*>{&main[1], &db}, jobs, log, options);
  if (f.dead_band_drawn) {
    for (const char* n : {"wind", "rotors", "wrench", "measured", "position", "gains"}) {
      const fs::path p = db.dir / "figures" / (std::string(n) + ".png");
      std::error_code ec;
      if (fs::exists(p, ec)) f.dead_band.push_back(fs::relative(p, out).string());
    }
  }
  return f;
}

SectionText realistic_text(const study::RealisticRuns& runs, const RealisticFigures& figures) {
  SectionText res;
  const auto& ctls = runs.controllers;
  const auto& main = runs.main;
  const std::size_t nc = ctls.size();
  std::string& md = res.markdown;
  md += "## 7. The realistic world: wind, rotors, sensors\n\n";
  md +=
      "The paper claims robustness \"to external disturbances and model uncertainties\" but "
      "flies only in an ideal world. Here every controller flies two harder worlds "
      "(docs/realistic-world.md):\n\n"
      "- `paper-wind`: `paper-deadband` in moderate Dryden turbulence (w20 = 15.43 m/s), a "
      "2 m/s mean wind and a 3 m/s gust at t = 8 s, with a real rotor drag of 0.4 N·s/m that "
      "the controller does not know (it believes the paper's 0.02);\n"
      "- `paper-realistic`: `paper-wind` flown through four rotors (X layout, 5 N each, PX4 "
      "sequential desaturation, 50 ms motor lag) with noisy, delayed sensors (motion capture "
      "at 200 Hz with 5 ms delay, a gyro at 1 kHz).\n\n"
      "The paper's law is astsmc with `adaptation: paper, mu: 0`; the dead band is the fix of "
      "section 4. A controller **tracks** when it does not diverge, its steady RMSE ‖e_p‖ "
      "(t ≥ 5 s) is at most 5 cm and its tilt stays within 60°; otherwise it **loses** "
      "tracking or **diverges**.\n\n";
  std::size_t preset_index = 0;
  for (const char* preset : {"paper-wind", "paper-realistic"}) {
    md += fmt::format("### `{}`\n\n", preset);
    md +=
        "| controller | status | steady RMSE ‖e_p‖ [m] | max tilt [°] | saturated share | "
        "rotor chattering [N/s] | max λ1 (x) | outcome |\n|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < nc; ++i) {
      const RunRecord& r = main[preset_index * nc + i];
      const RunMetrics& m = r.result.metrics;
      const std::string st = r.result.status == RunStatus::kOk
                                 ? "ok"
                                 : fmt::format("diverged at {:.3f} s", r.result.diverged_at);
      const std::string sat = m.saturation_share ? g3(*m.saturation_share) : "—";
      const std::string chat =
          m.rotor_chattering ? g3(m.rotor_chattering->sum() / 4.0) : std::string("—");
      const std::string l1 = r.result.has_gains ? g3(m.lambda1_max[0]) : "—";
      md += fmt::format("| {} | {} | {} | {:.1f} | {} | {} | {} | {} |\n", ctls[i].label, st,
                        g3(steady_rmse_norm(r)), m.max_tilt_deg, sat, chat, l1, cell(r));
    }
    md += "\n";
    ++preset_index;
  }
  md +=
      "Saturated share: the share of samples whose unconstrained rotor thrusts B⁻¹U left "
      "[f_min, f_max]. Rotor chattering: the total variation per second of the actual rotor "
      "thrusts, the mean over the four rotors.\n\n";

  // Which survive, and why.
  auto table = [&](const std::vector<RealisticVariant>& vars, const std::vector<RunRecord>& rs) {
    std::string t = "| variant |";
    for (const auto& c : ctls) t += fmt::format(" {} |", c.label);
    t += "\n|---|";
    for (std::size_t i = 0; i < nc; ++i) t += "---|";
    t += "\n";
    for (std::size_t v = 0; v < vars.size(); ++v) {
      t += fmt::format("| {} |", vars[v].label);
      for (std::size_t i = 0; i < nc; ++i) t += fmt::format(" {} |", cell(rs[v * nc + i]));
      t += "\n";
    }
    return t + "\n";
  };
  md += "### Why: one layer at a time\n\n";
  md +=
      "Each layer removed from `paper-realistic` on its own (the rest kept), then each layer "
      "added on its own to the ideal `paper-deadband` world. Every cell is a run (summaries "
      "under `runs/realistic-without/` and `runs/ideal-plus/`).\n\n";
  md += "**Removed from paper-realistic:**\n\n" + table(runs.removals, runs.removed);
  md += "**Added alone to paper-deadband:**\n\n" + table(runs.additions, runs.added);

  md += "### What the runs say\n\n";
  const auto& rem = runs.removed;
  const auto& add = runs.added;
  for (std::size_t i = 0; i < nc; ++i) {
    const RunRecord& wind = main[i];
    const RunRecord& real = main[nc + i];
    std::string s = fmt::format("- **{}**: ", ctls[i].label);
    s += fmt::format("on paper-wind it {}; on paper-realistic it {}.", state(wind), state(real));
    if (outcome(real) != RealisticOutcome::kTracks) {
      std::vector<std::string> fixes, breaks;
      for (std::size_t v = 1; v < runs.removals.size(); ++v) {
        if (outcome(rem[v * nc + i]) == RealisticOutcome::kTracks) {
          fixes.push_back(runs.removals[v].label);
        }
      }
      for (std::size_t v = 1; v < runs.additions.size(); ++v) {
        if (outcome(add[v * nc + i]) != RealisticOutcome::kTracks &&
            outcome(add[i]) == RealisticOutcome::kTracks) {
          breaks.push_back(runs.additions[v].label);
        }
      }
      s += fmt::format(
          " Removing one layer restores tracking for: {}. Alone in the ideal world, these break "
          "it: {}.",
          join_labels(fixes), join_labels(breaks));
    }
    if (real.result.has_gains && real.loaded.scenario.controller.type == ControllerType::kAstsmc) {
      s += fmt::format(" Its λ1 (x) reached {:.3g} (the same law in the ideal world: {:.3g}).",
                       real.result.metrics.lambda1_max[0], add[i].result.metrics.lambda1_max[0]);
    }
    md += s + "\n";
    res.console.push_back(fmt::format("  realistic {:<24} paper-wind: {:<10} paper-realistic: {}",
                                      ctls[i].label, word(outcome(wind)), word(outcome(real))));
  }
  md += "\n";

  // Figures.
  if (figures.plots) {
    if (!figures.wind.empty() || !figures.realistic.empty()) {
      md += "Every controller on `paper-wind`, then on `paper-realistic`:\n\n";
      for (const auto* figs : {&figures.wind, &figures.realistic}) {
        for (const std::string& s : *figs) md += fmt::format("![{}](figures/{}.png)\n", s, s);
        md += "\n";
      }
    }
    if (figures.dead_band_drawn) {
      md +=
          "The dead band on `paper-realistic`: the wind it meets, its rotor thrusts against "
          "their limits, the commanded against the delivered wrench, and what its sensors told "
          "it:\n\n";
      for (const std::string& p : figures.dead_band) md += fmt::format("![]({})\n", p);
      md += "\n";
    }
  } else {
    md += "Figures were not drawn (`--no-plots`).\n\n";
  }
  return res;
}

}  // namespace quadtwist::report
