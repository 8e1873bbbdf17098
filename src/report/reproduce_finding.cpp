// quadtwist — sections 4 (why the paper's law diverges in the cascade, and the fix), 5 (errata)
// and 6 (figures) of `reproduce`'s report.md (report/reproduce_paper.hpp,
// docs/metrics.md#windowed-statistics-reportmd-section-4, docs/errata.md).
#include <fmt/format.h>

#include <cmath>

#include "quadtwist/report/reproduce_paper.hpp"
#include "reproduce_internal.hpp"

namespace quadtwist::report {

namespace fs = std::filesystem;
using study::RunRecord;

namespace {

using namespace reproduce_text;

std::string finding(const study::PaperStudy& p) {
  const RunRecord& paper = p.run(study::kPaperAstsmc);
  const RunRecord& fix = p.run(study::kDeadbandAstsmc);
  const RunRecord& stsmc = p.run(study::kPaperStsmc);
  const bool paper_diverged = paper.result.status != RunStatus::kOk;
  std::string md = paper_diverged
                       ? "## 4. Why the paper's law diverges in the cascade, and the fix\n\n"
                       : "## 4. The paper's law in the cascade, and the fix\n\n";
  md += fmt::format(
      "- λ1 grows at ω1√(γ1/2) = {:g} per second on x, y, z (λ1 passes the eq. (24) bound {} at "
      "t ≈ {} s), and λ2 = χ + ε²/4 + λ1 ε/4 follows it.\n",
      p.adapt_rate, f3(p.bound_x), f3(p.bound_time));
  md += fmt::format(
      "- In the cascade (`paper`) the tilt first exceeds 30° at {}; the thrust floor engages on "
      "{} samples; the run {}{}.\n",
      opt3(p.tilt30), paper.result.events.thrust_floor, status(paper),
      paper_diverged ? fmt::format(" ({})", paper.result.reason) : "");
  if (paper_diverged) {
    md +=
        "- The position super-twisting loop switches ever harder while the attitude loop and the "
        "command filter (ωn) lag behind it: the two form a growing limit cycle, the tilt "
        "saturates the thrust floor, and the vehicle climbs away. As printed (`coupling: none`) "
        "the attitude loop cannot feed back into position, so the same law tracks — but λ1 and "
        "the chattering still grow without bound.\n\n";
  } else {
    md += fmt::format(
        "- In this configuration the paper's law did not diverge within the {:g} s of the run; "
        "λ1 still grows at the rate above, so a longer run is the test (the `paper` preset "
        "diverges at t ≈ 15.4 s).\n\n",
        p.scenario().duration);
  }
  md += "Window by window (1-s windows; chattering = total variation per second):\n\n";
  md +=
      "| window [s] | λ1_x paper | max tilt paper [°] | max ‖e_p‖ paper [m] | chattering u2 paper "
      "| λ1_x as printed | chattering u2 as printed | λ1_x dead band | max ‖e_p‖ dead band [m] "
      "|\n|---|---|---|---|---|---|---|---|---|\n";
  auto cell = [](const std::optional<double>& v, auto fn) { return v ? fn(*v) : std::string("—"); };
  auto tilt = [](double deg) { return fmt::format("{:.1f}", deg); };
  for (std::size_t i = 0; i < p.windows.size(); ++i) {
    const study::WindowRow& w = p.windows[i];
    md += fmt::format("| {}–{} | {} | {} | {} | {} | {} | {} | {} | {} |\n", i, i + 1,
                      cell(w.paper_lambda1, g4), cell(w.paper_tilt_deg, tilt),
                      cell(w.paper_max_ep, g3), cell(w.paper_tv_u2, g4), cell(w.eq1_lambda1, g4),
                      cell(w.eq1_tv_u2, g4), cell(w.fix_lambda1, g4), cell(w.fix_max_ep, g3));
  }
  md += fmt::format(
      "\n**The fix** (`paper-deadband`: `adaptation: shtessel`, μ = {:g}; Shtessel, Taleb, "
      "Plestan 2012): λ1 rises while |s| > μ and falls while |s| < μ. In the cascade the run "
      "ends {}, settles in {}, with steady RMSE ‖e_p‖ = {} m and final λ1 = {}. **Its cost in "
      "accuracy**: the as-printed paper law reaches {} m; the dead band keeps s near |s| ≈ μ "
      "instead of 0, so the cascade's error stays at the {} m level. The fix makes the "
      "*adaptive* law usable; it does not make it the most accurate controller here: the "
      "fixed-gain stsmc with small position gains reaches {} m in the same cascade, with "
      "chattering u1 {} N/s against the fix's {} N/s.\n\n",
      p.mu_fix, status(fix), opt3(fix.result.metrics.settling_time),
      g3(study::steady_rmse_norm(fix)), vec6(fix.result.metrics.lambda1_final),
      g3(study::steady_rmse_norm(p.run(study::kEq1Astsmc))), g3(study::steady_rmse_norm(fix)),
      g3(study::steady_rmse_norm(stsmc)), g4(stsmc.result.metrics.chattering[0]),
      g4(fix.result.metrics.chattering[0]));
  return md;
}

std::string errata(const study::PaperStudy& p) {
  const ControllerParams& c = p.scenario().controller;
  std::string md = "## 5. Errata of the paper (docs/errata.md)\n\n";
  md += fmt::format(
      "- Eq. (24) at ε = {:g}, χ = {:g}: λ1 > {} for δ = 0 and {} for the scenario's δ_x = {:g}; "
      "it needs ε > 4.\n",
      c.epsilon[0], c.chi[0], f3(p.bound_no_disturbance), f3(p.bound_x), p.delta[0]);
  md +=
      "- Eqs. (11) vs (15): with a time-varying λ2, λ2∫sign(s)dt ≠ ∫λ2 sign(s)dt; the proof needs "
      "ż = −λ2 sign(s) (our default, `switching_form: integral`). \"ė2 = sign(s) + ḋ\" should "
      "read \"ė2 = −λ2 sign(e1) + ḋ\".\n";
  md +=
      "- Eq. (17) is written with the standard Moreno–Osorio P; with the paper's own P the "
      "coefficients are (2χ + ε²/2, −ε/2, 1). In (18)–(19) the last term is −(ε/2)|e1|^(−1/2) "
      "e2²; in (23) the (1,1) entry has ε²λ1/4; in (30) the first \"=\" is \"≤\".\n";
  md += fmt::format(
      "- \"The initial value of all λi is 0\" contradicts (13): λ2(0) = χ + ε²/4 = {:g}.\n",
      p.lambda2_0);
  md +=
      "- \"Systems (5) and (6)\" means (4) and (5); \"superhelix\" means super-twisting; the "
      "inertia unit is kg·m².\n";
  md +=
      "- The proof assumes λ1 − λ1* < 0 for all time, which fails when λ̇1 > 0 unless s reaches "
      "exactly 0 — never in sampled time (section 4).\n- Eq. (2) uses ψ_d; it is exact with the "
      "actual ψ. We follow the paper.\n\n";
  return md;
}

std::string figures(const study::PaperStudy& p, const PaperFigures& f) {
  std::string md = "## 6. Figures\n\n";
  if (!f.plots) {
    return md +
           "Figures were not drawn (`--no-plots`); `quadtwist plot DIR` draws a run's figures.\n";
  }
  auto rel = [&p](study::PaperRun i, const char* name) {
    return fs::relative(p.run(i).dir / "figures" / (std::string(name) + ".png"), p.out).string();
  };
  if (f.runs) {
    md += fmt::format(
        "Fig. 3 analogue (trajectory), as printed and with the fix:\n\n![]({}) ![]({})\n\n",
        rel(study::kEq1Astsmc, "trajectory3d"), rel(study::kDeadbandAstsmc, "trajectory3d"));
    md += fmt::format(
        "Fig. 4 analogue (position and attitude), with the fix:\n\n![]({}) ![]({})\n\n",
        rel(study::kDeadbandAstsmc, "position"), rel(study::kDeadbandAstsmc, "attitude"));
    md += fmt::format(
        "The gain drift (λ1, λ2 with the eq. (24) bound) of the paper's law in the cascade, and "
        "its inputs:\n\n![]({}) ![]({})\n\n",
        rel(study::kPaperAstsmc, "gains"), rel(study::kPaperAstsmc, "inputs"));
  }
  const char* captions[2] = {
      "Every controller in the physical cascade (`coupling: attitude`; the paper's law in blue "
      "until it diverges, the dead-band fix in light blue):",
      "Every controller on eq. (1) as printed (`coupling: none`):"};
  int ci = 0;
  for (const auto* stems : {&f.attitude, &f.none}) {
    if (!stems->empty()) md += fmt::format("{}\n\n", captions[ci]);
    for (const std::string& s : *stems) md += fmt::format("![{}](figures/{}.png)\n", s, s);
    md += "\n";
    ++ci;
  }
  return md;
}

}  // namespace

std::string paper_finding_markdown(const study::PaperStudy& p, const PaperFigures& f) {
  return finding(p) + errata(p) + figures(p, f);
}

}  // namespace quadtwist::report
