// quadtwist CLI — `reproduce`, section 8 "tuned against tuned" (docs/tuning.md): astsmc (with the
// dead band of paper-realistic), stsmc, smc and pid each tuned by `tune` with the same small
// budget on the same few realistic flights, then compared on held-back validation flights;
// the verdicts on claims 2–4 and 6 restated for tuned controllers.
#include <fmt/format.h>

#include <iostream>

#include "tune.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

namespace {

// The claim-6 draws of section 3 (mass, inertia, drag, turbulence, start position), fewer
// flights and other seeds: 4 to tune on, 8 held back.
std::string tuning_text(std::int64_t budget) {
  return fmt::format(
      "tune:\n"
      "  base: paper-realistic\n"
      "  controller: astsmc\n"
      "  objective: {{metric: itae_p, plus: {{chattering_u1: 0.001}}}}\n"
      "  aggregate: mean\n"
      "  evaluate_on:\n"
      "    campaign:\n"
      "      flights: 4\n"
      "      seed: 31\n"
      "      vary:\n"
      "        vehicle.mass: {{scale: {{uniform: [0.8, 1.2]}}}}\n"
      "        vehicle.inertia: {{scale: {{uniform: [0.8, 1.2]}}}}\n"
      "        vehicle.drag: {{uniform: [0.2, 0.6]}}\n"
      "        wind.turbulence.w20: {{uniform: [0, 15.43]}}\n"
      "        initial_state.position: {{uniform: [-0.5, 0.5]}}\n"
      "      success: {{steady_rmse_p: 0.05, max_tilt_deg: 60}}\n"
      "  validate_on: {{flights: 8, seed: 32}}\n"
      "  optimizer: {{algorithm: bobyqa, max_evaluations: {}, seed: 1}}\n",
      budget);
}

constexpr double kRequired = 0.9;  // claim 6, as in section 3

std::string verdict6(const SetStats& s) {
  if (s.wilson.low >= kRequired) return "holds";
  if (s.wilson.high < kRequired) return "does not hold";
  return "inconclusive";
}

std::string g4(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "∞"; }

}  // namespace

TunedSection tuned_section(const ReproduceArgs& a, const fs::path& out) {
  TunedSection sec;
  std::string& md = sec.markdown;
  md = "## 8. Tuned against tuned\n\n";
  if (a.tune_budget <= 0) {
    md += "Skipped (`--tune-budget 0`).\n\n";
    return sec;
  }
  const std::vector<std::string> ctls = {"astsmc", "stsmc", "smc", "pid"};
  const tune::Tuning t =
      tune::parse_tuning(tuning_text(a.tune_budget), "reproduce section 8", a.sets, ctls);
  std::cerr << fmt::format(
      "reproduce: section 8, 4 controllers tuned with {} evaluations each on {} flights\n",
      a.tune_budget, t.evaluation.size());
  const fs::path dir = out / "tuned";
  std::vector<TunedController> tcs;
  for (const tune::ControllerTuning& ct : t.tunings) {
    TunedController tc = run_tuning(t, ct, a.jobs, true, nullptr);
    measure(t, tc, dir / ct.controller, false, a.jobs);
    write_tune_outputs(dir / ct.controller, t, tc, false, a.jobs);
    tcs.push_back(std::move(tc));
  }
  write_tuned_comparison(dir, t, tcs, !a.no_plots, a.jobs);
  const double dur = t.validation.campaign.duration;
  std::vector<SetStats> val;
  for (const TunedController& tc : tcs) val.push_back(set_stats(t, tc.validation.tuned_runs, dur));
  const SetStats& ast = val[0];
  const SetStats& smc = val[2];

  md += fmt::format(
      "The comparisons above pit the paper's law against baselines with hand-picked gains. "
      "Here every controller gets the same tuning budget (`quadtwist tune`, docs/tuning.md): "
      "{} evaluations of NLopt BOBYQA (seed 1), each evaluation flying the same {} "
      "`paper-realistic` flights of the claim-6 draws (campaign seed 31), objective ITAE of "
      "the position plus 0.001 × the chattering of u1, averaged over the flights. astsmc uses "
      "the dead-band adaptation of `paper-realistic`. Tuned parameters (x, y, z share one value "
      "each, log scale): astsmc β1, β2, μ; stsmc β1, λ1, λ2; smc β1, β2, k; pid kp, ki, kd "
      "(bounds in docs/tuning.md). Then every controller, default and tuned, flies {} "
      "held-back validation flights (campaign seed 32) that tuning never saw.\n\n",
      a.tune_budget, t.evaluation.size(), t.validation.campaign.flights);
  md +=
      "| controller | gains | objective | success | 95 % Wilson | diverged | steady RMSE median "
      "[m] | p95 | settling median [s] | chattering u1 median [N/s] |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  std::string values;
  for (std::size_t k = 0; k < tcs.size(); ++k) {
    const SetStats d = set_stats(t, tcs[k].validation.def_runs, dur);
    const SetStats& s = val[k];
    for (int v = 0; v < 2; ++v) {
      const SetStats& x = v == 0 ? d : s;
      md += fmt::format("| {} | {} | {} | {}/{} | {:.1f}–{:.1f} % | {} | {} | {} | {} | {} |\n",
                        tcs[k].ct.controller, v == 0 ? "default" : "tuned", g4(x.objective),
                        x.successes, x.flights, 100 * x.wilson.low, 100 * x.wilson.high,
                        x.divergences, g4(x.rmse_median_all), g4(x.rmse_p95_all),
                        g4(x.settling_median), g4(x.chattering_median[0]));
    }
    std::string vals;
    for (std::size_t p = 0; p < tcs[k].ct.parameters.size(); ++p) {
      vals += fmt::format("{}`{}` = {:.4g}", p ? ", " : "", tcs[k].ct.parameters[p].path,
                          tcs[k].best_x[p]);
    }
    values += fmt::format("- {} (`tuned/{}/tuned.yaml`): {}\n", tcs[k].ct.controller,
                          tcs[k].ct.controller, vals);
    sec.console.push_back(fmt::format(
        "  section 8 {:<7} tuned: validation objective {} (default {}), {} of {} diverged",
        tcs[k].ct.controller, g4(s.objective), g4(d.objective), s.divergences, s.flights));
  }
  md +=
      "\nMedians over the validation flights; a diverged flight counts as ∞ RMSE and never "
      "settled (the full run's duration). The objective is the tuning objective (a diverged "
      "flight scores at least 10⁶). Tuned values:\n\n" +
      values + "\n";
  // The claims, restated for tuned controllers (the same criteria as section 3).
  const bool c2 = ast.settling_median <= 0.95 * smc.settling_median;
  const bool c3 = ast.rmse_median_all < smc.rmse_median_all;
  bool c4 = true;
  for (int u = 0; u < 4; ++u) c4 = c4 && 2.0 * ast.chattering_median[u] <= smc.chattering_median[u];
  const std::string c6 = verdict6(ast);
  auto hv = [](bool b) { return b ? std::string("holds") : std::string("does not hold"); };
  md += "**The claims for tuned astsmc against tuned smc, on the validation flights:**\n\n";
  md += fmt::format(
      "- Claim 2, faster: median settling time {} s against {} s (criterion: at least 5 % "
      "earlier). Verdict: **{}**.\n",
      g4(ast.settling_median), g4(smc.settling_median), hv(c2));
  md += fmt::format(
      "- Claim 3, more accurate: median steady RMSE ‖e_p‖ {} m against {} m (criterion: "
      "lower). Verdict: **{}**.\n",
      g4(ast.rmse_median_all), g4(smc.rmse_median_all), hv(c3));
  md += fmt::format(
      "- Claim 4, significantly less chattering: median chattering u1..u4 {} / {} / {} / {} "
      "against {} / {} / {} / {} (criterion: at most half of smc's on every input). Verdict: "
      "**{}**.\n",
      g4(ast.chattering_median[0]), g4(ast.chattering_median[1]), g4(ast.chattering_median[2]),
      g4(ast.chattering_median[3]), g4(smc.chattering_median[0]), g4(smc.chattering_median[1]),
      g4(smc.chattering_median[2]), g4(smc.chattering_median[3]), hv(c4));
  md += fmt::format(
      "- Claim 6, robust: tuned astsmc succeeds on {} of {} validation flights (95 % Wilson "
      "{:.1f}–{:.1f} %; success: not diverged, steady RMSE ≤ 5 cm, tilt ≤ 60°; criterion as in "
      "section 3: the lower end ≥ 90 %). Verdict: **{}**{}.\n\n",
      ast.successes, ast.flights, 100 * ast.wilson.low, 100 * ast.wilson.high, c6,
      c6 == "inconclusive" ? " (too few flights to decide; the budget and flights are small to "
                             "keep `reproduce` short)"
                           : "");
  md += fmt::format(
      "A small budget on few flights: these verdicts say what equal tuning effort gives, not "
      "what the best gains are. `quadtwist tune` allows long budgets; `reproduce "
      "--tune-budget N` changes this one. Files: `tuned/report.md`, `tuned/<controller>/`, "
      "`tuned/validation/` (every validation flight).\n\n");
  if (!a.no_plots) {
    for (const char* f : {"cdf_steady_rmse", "box_steady_rmse"}) {
      const fs::path p = dir / "validation" / "figures" / (std::string(f) + ".png");
      std::error_code ec;
      if (fs::exists(p, ec)) md += fmt::format("![{}]({})\n", f, fs::relative(p, out).string());
    }
    md += "\n";
  }
  sec.console.push_back(fmt::format(
      "  section 8 tuned astsmc vs tuned smc:   claim 2 {}, claim 3 {}, claim 4 {}, claim 6 {}",
      hv(c2), hv(c3), hv(c4), c6));
  return sec;
}

}  // namespace quadtwist::app
