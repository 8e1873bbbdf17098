// quadtwist — claim 6 of `reproduce`'s report.md: the campaign folders and the Markdown
// (report/reproduce_paper.hpp, docs/campaigns.md, study/reproduce_claim6.hpp).
#include <fmt/format.h>

#include <system_error>

#include "quadtwist/report/campaign.hpp"
#include "quadtwist/report/number.hpp"
#include "quadtwist/report/reproduce_paper.hpp"

namespace quadtwist::report {

namespace fs = std::filesystem;

Claim6Files write_claim6_outputs(const study::Claim6Study& s, const fs::path& out, bool plots,
                                 std::ostream* log) {
  write_campaign_outputs(out / "campaign" / "paper-law", s.law, s.law_records, plots, log);
  write_campaign_outputs(out / "campaign" / "others", s.others, s.others_records, plots, log);
  Claim6Files f;
  f.plots = plots;
  if (!plots) return f;
  for (const char* stem : {"cdf_steady_rmse", "box_steady_rmse"}) {
    const fs::path p = out / "campaign" / "others" / "figures" / (std::string(stem) + ".png");
    std::error_code ec;
    if (fs::exists(p, ec)) f.figures.emplace_back(stem, fs::relative(p, out).string());
  }
  return f;
}

std::string claim6_markdown(const study::Claim6Study& s, const Claim6Files& f) {
  const double required = 100 * study::kClaim6Required;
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
      s.flights, s.flights, required, required);
  md +=
      "| controller | success | 95 % Wilson interval | diverged | steady RMSE median [m] | "
      "p95 | max |\n|---|---|---|---|---|---|---|\n";
  for (const study::FlightStats& c : s.stats) {
    md += fmt::format(
        "| {} | {}/{} ({:.1f} %) | {:.1f}–{:.1f} % | {} | {} | {} | {} |\n", c.controller,
        c.successes, c.flights,
        c.flights ? 100.0 * static_cast<double>(c.successes) / static_cast<double>(c.flights) : 0.0,
        100.0 * c.wilson.low, 100.0 * c.wilson.high, c.divergences,
        table_number(c.rmse_median, kNoValue), table_number(c.rmse_p95, kNoValue),
        table_number(c.rmse_max, kNoValue));
  }
  md += fmt::format(
      "\nRMSE percentiles over the flights that did not diverge. **Verdict: {}** for the "
      "paper's law; with the dead band the same criterion gives: {}. Every flight is a row of "
      "`campaign/*/flights.csv`; `campaign/*/report.md` shows how success depends on each "
      "drawn value, with the figures, and `campaign/*/worst/` holds the worst flights as "
      "re-runnable scenarios.\n\n",
      study::to_string(s.verdict), study::to_string(s.dead_band_verdict));
  if (f.plots) {
    for (const auto& [stem, path] : f.figures) md += fmt::format("![{}]({})\n", stem, path);
    md += "\n";
  }
  return md;
}

}  // namespace quadtwist::report
