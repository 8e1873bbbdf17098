// quadtwist CLI — `reproduce`, claim 6: "robust to disturbances and model uncertainty",
// tested by a Monte Carlo campaign of paper-realistic (docs/campaigns.md): mass and inertia ±20 %,
// the real drag, the turbulence intensity and the start position drawn per flight, every
// controller on the same draws (the paper's law and the dead band are two campaigns with one
// seed and one `vary`, so their draws are identical too).
#include <fmt/format.h>

#include <iostream>

#include "campaign.hpp"
#include "reproduce_realistic.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

namespace {

std::string campaign_text(std::int64_t flights, const char* controllers) {
  return fmt::format(
      "campaign:\n"
      "  base: paper-realistic\n"
      "  flights: {}\n"
      "  seed: 2026\n"
      "  controllers: [{}]\n"
      "  vary:\n"
      "    vehicle.mass: {{scale: {{uniform: [0.8, 1.2]}}}}\n"
      "    vehicle.inertia: {{scale: {{uniform: [0.8, 1.2]}}}}\n"
      "    vehicle.drag: {{uniform: [0.2, 0.6]}}\n"
      "    wind.turbulence.w20: {{uniform: [0, 15.43]}}\n"
      "    initial_state.position: {{uniform: [-0.5, 0.5]}}\n"
      "  success: {{steady_rmse_p: 0.05, max_tilt_deg: 60}}\n",
      flights, controllers);
}

// The claim holds when the paper's law succeeds on at least 90 % of the flights with 95 %
// confidence (Wilson lower bound ≥ 0.9), fails when the upper bound is below 0.9.
constexpr double kRequired = 0.9;

std::string verdict_of(const ControllerStats& s) {
  if (s.wilson.low >= kRequired) return "holds";
  if (s.wilson.high < kRequired) return "does not hold";
  return "inconclusive";
}

}  // namespace

ClaimSix claim_six(const ReproduceArgs& a, const fs::path& out) {
  ClaimSix res;
  std::vector<std::string> law_sets = a.sets;
  law_sets.push_back("controller.adaptation=paper");
  law_sets.push_back("controller.mu=0");
  const campaign::Campaign law = campaign::parse_campaign(
      campaign_text(a.flights, "astsmc"), "reproduce claim 6 (the paper's law)", law_sets);
  const campaign::Campaign rest = campaign::parse_campaign(
      campaign_text(a.flights, "astsmc, stsmc, smc, pid"), "reproduce claim 6", a.sets);
  std::cerr << fmt::format("reproduce: claim 6, a campaign of {} flights × 5 controllers\n",
                           a.flights);
  const auto law_runs = run_campaign_in_memory(law, a.jobs, true);
  const auto rest_runs = run_campaign_in_memory(rest, a.jobs, true);
  write_campaign_outputs(out / "campaign" / "paper-law", law, law_runs, !a.no_plots);
  write_campaign_outputs(out / "campaign" / "others", rest, rest_runs, !a.no_plots);
  std::vector<ControllerStats> stats = controller_stats(law, law_runs);
  stats[0].controller = "astsmc, the paper's law";
  for (ControllerStats s : controller_stats(rest, rest_runs)) {
    if (s.controller == "astsmc") s.controller = "astsmc, dead band";
    stats.push_back(s);
  }
  std::string md = "### Claim 6 — robust to disturbances and model uncertainty\n\n";
  md += fmt::format(
      "A Monte Carlo campaign (`quadtwist campaign`, docs/campaigns.md): {} flights of "
      "`paper-realistic` (section 7), each with the vehicle's mass and each inertia scaled by "
      "U(0.8, 1.2), the real drag U(0.2, 0.6) N·s/m (the controller still believes 0.02), the "
      "turbulence intensity w20 ~ U(0, 15.43) m/s and the start position U(−0.5, 0.5) m per "
      "axis. Every controller flies the same {} draws. A flight succeeds when it does not "
      "diverge, its steady RMSE ‖e_p‖ is at most 5 cm and its tilt stays within 60°. "
      "Criterion: the claim holds if the paper's law succeeds on at least {:.0f} % of the "
      "flights with 95 % confidence (the lower end of the Wilson interval ≥ {:.0f} %), and does "
      "not hold if even the upper end is below.\n\n",
      a.flights, a.flights, 100 * kRequired, 100 * kRequired);
  md +=
      "| controller | success | 95 % Wilson interval | diverged | steady RMSE median [m] | "
      "p95 | max |\n|---|---|---|---|---|---|---|\n";
  auto g4 = [](double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "—"; };
  for (const ControllerStats& s : stats) {
    md += fmt::format(
        "| {} | {}/{} ({:.1f} %) | {:.1f}–{:.1f} % | {} | {} | {} | {} |\n", s.controller,
        s.successes, s.flights,
        s.flights ? 100.0 * static_cast<double>(s.successes) / static_cast<double>(s.flights) : 0.0,
        100.0 * s.wilson.low, 100.0 * s.wilson.high, s.divergences, g4(s.rmse_median),
        g4(s.rmse_p95), g4(s.rmse_max));
  }
  res.verdict = verdict_of(stats[0]);
  md += fmt::format(
      "\nRMSE percentiles over the flights that did not diverge. **Verdict: {}** for the "
      "paper's law; with the dead band the same criterion gives: {}. Every flight is a row of "
      "`campaign/*/flights.csv`; `campaign/*/report.md` shows how success depends on each "
      "drawn value, with the figures, and `campaign/*/worst/` holds the worst flights as "
      "re-runnable scenarios.\n\n",
      res.verdict, verdict_of(stats[1]));
  if (!a.no_plots) {
    for (const char* d : {"others"}) {
      for (const char* f : {"cdf_steady_rmse", "box_steady_rmse"}) {
        const fs::path p = out / "campaign" / d / "figures" / (std::string(f) + ".png");
        std::error_code ec;
        if (fs::exists(p, ec)) md += fmt::format("![{}]({})\n", f, fs::relative(p, out).string());
      }
    }
    md += "\n";
  }
  res.markdown = md;
  res.dead_band_verdict = verdict_of(stats[1]);
  return res;
}

}  // namespace quadtwist::app
