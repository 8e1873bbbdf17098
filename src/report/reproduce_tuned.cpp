// quadtwist — `reproduce`, section 8 of report.md: tuned against tuned, its files, its table
// and the claims restated for tuned controllers (report/reproduce_sections.hpp; docs/tuning.md).
#include <fmt/format.h>

#include <string>
#include <system_error>
#include <vector>

#include "quadtwist/report/number.hpp"
#include "quadtwist/report/reproduce_sections.hpp"
#include "quadtwist/report/tuning.hpp"

namespace quadtwist::report {

namespace fs = std::filesystem;
using study::FlightStats;

namespace {

std::string g4(double v) { return table_number(v, kInfinite); }

std::string hv(bool b) { return b ? std::string("holds") : std::string("does not hold"); }

}  // namespace

std::vector<std::string> write_tuned_section(const study::TunedRuns& runs, const fs::path& out,
                                             bool plots, int jobs, std::ostream* log) {
  std::vector<std::string> figures;
  if (runs.tuned.empty()) return figures;
  const fs::path dir = out / "tuned";
  for (const study::TunedController& tc : runs.tuned) {
    write_tune_outputs(dir / tc.ct.controller, runs.tuning, tc, false, jobs, log);
  }
  write_tuned_comparison(dir, runs.tuning, runs.tuned, plots, log);
  if (plots) {
    for (const char* f : {"cdf_steady_rmse", "box_steady_rmse"}) {
      const fs::path p = dir / "validation" / "figures" / (std::string(f) + ".png");
      std::error_code ec;
      if (fs::exists(p, ec)) figures.push_back(fs::relative(p, out).string());
    }
  }
  return figures;
}

SectionText tuned_text(const study::TunedSectionData& d, const std::vector<std::string>& figures,
                       bool plots) {
  SectionText sec;
  std::string& md = sec.markdown;
  md = "## 8. Tuned against tuned\n\n";
  if (d.skipped) {
    md += "Skipped (`--tune-budget 0`).\n\n";
    return sec;
  }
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
      d.budget, d.evaluation_flights, d.validation_flights);
  md +=
      "| controller | gains | objective | success | 95 % Wilson | diverged | steady RMSE median "
      "[m] | p95 | settling median [s] | chattering u1 median [N/s] |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  std::string values;
  for (const study::TunedSectionRow& row : d.rows) {
    for (int v = 0; v < 2; ++v) {
      const FlightStats& x = v == 0 ? row.def : row.tuned;
      md += fmt::format("| {} | {} | {} | {}/{} | {:.1f}–{:.1f} % | {} | {} | {} | {} | {} |\n",
                        row.controller, v == 0 ? "default" : "tuned", g4(x.objective), x.successes,
                        x.flights, 100 * x.wilson.low, 100 * x.wilson.high, x.divergences,
                        g4(x.rmse_median_all), g4(x.rmse_p95_all), g4(x.settling_median),
                        g4(x.chattering_median[0]));
    }
    std::string vals;
    for (std::size_t p = 0; p < row.values.size(); ++p) {
      vals +=
          fmt::format("{}`{}` = {:.4g}", p ? ", " : "", row.values[p].first, row.values[p].second);
    }
    values +=
        fmt::format("- {} (`tuned/{}/tuned.yaml`): {}\n", row.controller, row.controller, vals);
    sec.console.push_back(fmt::format(
        "  section 8 {:<7} tuned: validation objective {} (default {}), {} of {} diverged",
        row.controller, g4(row.tuned.objective), g4(row.def.objective), row.tuned.divergences,
        row.tuned.flights));
  }
  md +=
      "\nMedians over the validation flights; a diverged flight counts as ∞ RMSE and never "
      "settled (the full run's duration). The objective is the tuning objective (a diverged "
      "flight scores at least 10⁶). Tuned values:\n\n" +
      values + "\n";
  // The claims, restated for tuned controllers (the same criteria as section 3).
  const FlightStats& ast = d.astsmc;
  const FlightStats& smc = d.smc;
  md += "**The claims for tuned astsmc against tuned smc, on the validation flights:**\n\n";
  md += fmt::format(
      "- Claim 2, faster: median settling time {} s against {} s (criterion: at least 5 % "
      "earlier). Verdict: **{}**.\n",
      g4(ast.settling_median), g4(smc.settling_median), hv(d.claim2));
  md += fmt::format(
      "- Claim 3, more accurate: median steady RMSE ‖e_p‖ {} m against {} m (criterion: "
      "lower). Verdict: **{}**.\n",
      g4(ast.rmse_median_all), g4(smc.rmse_median_all), hv(d.claim3));
  md += fmt::format(
      "- Claim 4, significantly less chattering: median chattering u1..u4 {} / {} / {} / {} "
      "against {} / {} / {} / {} (criterion: at most half of smc's on every input). Verdict: "
      "**{}**.\n",
      g4(ast.chattering_median[0]), g4(ast.chattering_median[1]), g4(ast.chattering_median[2]),
      g4(ast.chattering_median[3]), g4(smc.chattering_median[0]), g4(smc.chattering_median[1]),
      g4(smc.chattering_median[2]), g4(smc.chattering_median[3]), hv(d.claim4));
  md += fmt::format(
      "- Claim 6, robust: tuned astsmc succeeds on {} of {} validation flights (95 % Wilson "
      "{:.1f}–{:.1f} %; success: not diverged, steady RMSE ≤ 5 cm, tilt ≤ 60°; criterion as in "
      "section 3: the lower end ≥ 90 %). Verdict: **{}**{}.\n\n",
      ast.successes, ast.flights, 100 * ast.wilson.low, 100 * ast.wilson.high, d.claim6,
      d.claim6 == "inconclusive" ? " (too few flights to decide; the budget and flights are "
                                   "small to keep `reproduce` short)"
                                 : "");
  md +=
      "A small budget on few flights: these verdicts say what equal tuning effort gives, not "
      "what the best gains are. `quadtwist tune` allows long budgets; `reproduce "
      "--tune-budget N` changes this one. Files: `tuned/report.md`, `tuned/<controller>/`, "
      "`tuned/validation/` (every validation flight).\n\n";
  if (plots) {
    for (const std::string& p : figures) {
      md += fmt::format("![{}]({})\n", fs::path(p).stem().string(), p);
    }
    md += "\n";
  }
  sec.console.push_back(fmt::format(
      "  section 8 tuned astsmc vs tuned smc:   claim 2 {}, claim 3 {}, claim 4 {}, claim 6 {}",
      hv(d.claim2), hv(d.claim3), hv(d.claim4), d.claim6));
  return sec;
}

}  // namespace quadtwist::report
