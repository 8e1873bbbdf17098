// quadtwist — the Markdown of sections 1–3 (claims 1–5) of `reproduce`'s report.md, its
// figures and console lines (report/reproduce_paper.hpp); sections 4–6 are in
// reproduce_finding.cpp, claim 6 in reproduce_claim6.cpp.
#include "quadtwist/report/reproduce_paper.hpp"

#include <fmt/format.h>

#include <cmath>

#include "quadtwist/report/figures.hpp"
#include "quadtwist/report/number.hpp"
#include "reproduce_internal.hpp"

namespace quadtwist::report {

namespace fs = std::filesystem;
using study::PaperRun;
using study::RunRecord;

namespace reproduce_text {

std::string f3(double v) { return table_number(v, kNoValue, "{:.3f}"); }
std::string g4(double v) { return table_number(v, kNoValue); }
std::string g3(double v) { return table_number(v, kNoValue, "{:.3g}"); }
std::string opt3(const std::optional<double>& v, const char* none) {
  return v ? fmt::format("{:.3f} s", *v) : std::string(none);
}
std::string vec6(const Vec6& v) {
  return fmt::format("[{:g} {:g} {:g} {:g} {:g} {:g}]", v[0], v[1], v[2], v[3], v[4], v[5]);
}
std::string status(const RunRecord& r) {
  return r.result.status == RunStatus::kOk
             ? "ok"
             : fmt::format("**diverged** at {:.3f} s", r.result.diverged_at);
}

}  // namespace reproduce_text

namespace {

using namespace reproduce_text;

std::string reference_text(const ReferenceParams& r) {
  switch (r.type) {
    case ReferenceType::kHelix:
      return fmt::format("helix r = {:g} m, w = {:g} rad/s, z0 = {:g} m, climb {:g} m/s", r.radius,
                         r.omega, r.z0, r.climb_rate);
    case ReferenceType::kLemniscate:
      return fmt::format("lemniscate a = {:g} m, w = {:g} rad/s, z0 = {:g} m", r.amplitude, r.omega,
                         r.z0);
    case ReferenceType::kSetpoint:
      return fmt::format("setpoint ({:g}, {:g}, {:g}) m", r.position[0], r.position[1],
                         r.position[2]);
  }
  return "?";
}

std::string yaw_text(const YawParams& y) {
  return y.type == YawType::kConstant
             ? fmt::format("ψ_d = {:g} rad", y.value)
             : fmt::format("ψ_d = {:g} + {:g} sin({:g} t) rad", y.offset, y.amplitude, y.omega);
}

// The scenario the paper gives against quadtwist's choices.
std::string setup(const study::PaperStudy& p) {
  const Scenario& sc = p.scenario();
  const ControllerParams& c = sc.controller;
  std::string md = "## 1. Setup: what the paper gives and what we chose\n\n";
  md += "| item | the paper | this run (quadtwist's choice) |\n|---|---|---|\n";
  md += fmt::format(
      "| model | eq. (1), m = 1 kg, k_f = 0.02, I = (0.005445, 0.005445, 0.010890) kg·m², g = 9.81 "
      "| m = {:g}, k_f = {:g}, k_r = {:g}, I = ({:g}, {:g}, {:g}), g = {:g} (docs/model.md) |\n",
      sc.vehicle.mass, sc.vehicle.drag, sc.vehicle.rot_drag, sc.vehicle.inertia[0],
      sc.vehicle.inertia[1], sc.vehicle.inertia[2], sc.vehicle.gravity);
  md +=
      "| how thrust reaches translation | eq. (1) with u_x, u_y, u_z (ambiguous) | both: "
      "`coupling: attitude` (physical, default) and `coupling: none` (as printed) "
      "(docs/model.md) |\n";
  md += fmt::format(
      "| step | 1 ms (Simulink) | Ts = {:g} s, RK4 with {} substep(s), ZOH "
      "(docs/model.md, discrete-time execution) |\n",
      sc.sample_time, sc.substeps);
  md += fmt::format(
      "| adaptive law | ω1 = [5 5 5 10 10 5], γ1 = 2, χ = 1, ε = 5, λ(0) = 0 | ω1 = {}, γ1 = {}, "
      "χ = {}, ε = {}, λ1(0) = {} (docs/controller.md) |\n",
      vec6(c.omega1), vec6(c.gamma1), vec6(c.chi), vec6(c.epsilon), vec6(c.lambda1_init));
  md += fmt::format(
      "| λ2(0) | \"all λ are 0\" (contradicts eq. 13) | χ + ε²/4 + λ1(0)ε/4 = {:g} "
      "(docs/errata.md) |\n",
      p.lambda2_0);
  md += fmt::format(
      "| surface gains | not given | α1 = {:g}, β1 = {}, β2 = {}, β3 = {} "
      "(docs/scenario-reference.md, chosen by a sweep) |\n",
      c.alpha1, vec6(c.beta1), vec6(c.beta2), vec6(c.beta3));
  md += fmt::format(
      "| trajectory | not given (a helix in Fig. 3) | {}; {} (docs/scenario-reference.md) |\n",
      reference_text(sc.reference), yaw_text(sc.reference.yaw));
  md += fmt::format(
      "| disturbance | \"uncertainties\", not given | {} deterministic term(s); "
      "implied bound on |ḋ|: {} (docs/model.md) |\n",
      sc.disturbance.size(), vec6(p.delta));
  md += fmt::format(
      "| attitude-command derivatives | not given | 2nd-order filter ωn = {:g} rad/s, "
      "ζ = {:g} (docs/controller.md) |\n",
      c.command_filter.omega_n, c.command_filter.zeta);
  md += fmt::format(
      "| eq. (2) guards | none | thrust floor u_z ≥ {:g} N, asin clamp, max_tilt {} "
      "(docs/controller.md) |\n",
      c.thrust_floor, c.max_tilt > 0 ? fmt::format("{:g} rad", c.max_tilt) : std::string("none"));
  md += fmt::format(
      "| baselines | \"traditional SMC\", not specified | smc k = {}, Φ = {}; stsmc λ1 = {}, "
      "λ2 = {}; pid Kp = {}, Ki = {}, Kd = {} (docs/controller.md) |\n",
      vec6(c.k), vec6(c.boundary_layer), vec6(c.lambda1), vec6(c.lambda2), vec6(c.kp), vec6(c.ki),
      vec6(c.kd));
  md += fmt::format(
      "| duration | not given | {:g} s; metrics: settle band {:g} m, steady window t ≥ "
      "{:g} s |\n\n",
      sc.duration, sc.metrics.settle_band, sc.metrics.steady_after);
  return md;
}

std::string runs_table(const study::PaperStudy& p) {
  std::string md = "## 2. The runs\n\n";
  md += fmt::format(
      "| run | coupling | status | settling [s] | rise [s] | steady RMSE ‖e_p‖ [m] | chattering "
      "u1 [N/s] | u2 [N·m/s] | HF > {:g} Hz u2 | final max λ1 "
      "|\n|---|---|---|---|---|---|---|---|---|---|\n",
      p.scenario().metrics.hf_cutoff);
  for (const RunRecord& r : p.runs) {
    const RunMetrics& m = r.result.metrics;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.label,
                      r.loaded.scenario.coupling == Coupling::kAttitude ? "attitude" : "none",
                      status(r), opt3(m.settling_time, "never"), opt3(m.rise_time, "—"),
                      g3(study::steady_rmse_norm(r)), g4(m.chattering[0]), g4(m.chattering[1]),
                      m.hf_fraction ? fmt::format("{:.3f}", (*m.hf_fraction)[1]) : "—",
                      r.result.has_gains ? g4(m.lambda1_final.head<3>().maxCoeff()) : "—");
  }
  return md + "\n";
}

std::string claim1(const study::PaperStudy& p) {
  std::string md = "### Claim 1 — the sliding variables converge to zero in finite time\n\n";
  md += fmt::format(
      "In sampled time s never reaches exactly 0; we measure practical convergence: the first "
      "time after which max over the six axes of |s| stays ≤ {:g} (and ≤ {:g}) to the end of "
      "the run, and max |s| over x, y, z in the last second.\n\n",
      p.s_tol, p.s_tol_fine);
  md += fmt::format(
      "| run | max|s| ≤ {:g} from | max|s| ≤ {:g} from | max |s_p| in the last second "
      "|\n|---|---|---|---|\n",
      p.s_tol, p.s_tol_fine);
  for (const study::SlidingRow& row : p.sliding) {
    md += fmt::format(
        "| {} | {} | {} | {} |\n", p.run(row.run).label,
        row.divergence_is_never && row.diverged ? "never (diverged)" : opt3(row.within_tol),
        row.diverged ? "never (diverged)" : opt3(row.within_fine), g3(row.max_abs_s_last_second));
  }
  const study::SlidingRow& cascade = p.sliding[1];
  md += fmt::format(
      "\nVerdict (tolerance {:g}): {}. {} As printed, the residual |s| is {} in the last second "
      "and grows with λ1 (the discrete super-twisting band scales with the gain). With the "
      "dead-band fix s reaches |s| ≤ 2μ = {:g} at {} and stays near the band |s| ≈ μ, not at "
      "zero (practical sliding by design).\n\n",
      p.s_tol, claim_verdict(p.claim1),
      cascade.diverged
          ? "In the cascade the paper's law never stays on the sliding set: it diverges."
          : (cascade.within_tol ? "In the cascade the paper's law stays on the sliding set."
                                : "In the cascade the paper's law never stays on the sliding "
                                  "set within the run."),
      g3(p.sliding[0].max_abs_s_last_second), 2.0 * p.mu_fix, opt3(p.fix_within_band));
  return md;
}

std::string claims_2_and_3(const study::PaperStudy& p) {
  const RunMetrics& paper = p.run(study::kPaperAstsmc).result.metrics;
  const RunMetrics& smc_att = p.run(study::kPaperSmc).result.metrics;
  const RunMetrics& eq1 = p.run(study::kEq1Astsmc).result.metrics;
  const RunMetrics& smc_none = p.run(study::kEq1Smc).result.metrics;
  std::string md = "### Claim 2 — faster response than traditional sliding mode\n\n";
  md +=
      "| coupling | astsmc settling | smc settling | astsmc rise | smc rise "
      "|\n|---|---|---|---|---|\n";
  md += fmt::format("| attitude | {} | {} | {} | {} |\n", opt3(paper.settling_time),
                    opt3(smc_att.settling_time), opt3(paper.rise_time, "—"),
                    opt3(smc_att.rise_time, "—"));
  md += fmt::format("| none | {} | {} | {} | {} |\n\n", opt3(eq1.settling_time),
                    opt3(smc_none.settling_time), opt3(eq1.rise_time, "—"),
                    opt3(smc_none.rise_time, "—"));
  md += fmt::format(
      "Verdict: {} (\"faster\" = settles to ‖e_p‖ ≤ {:g} m at least 5 % earlier; a difference of "
      "a few samples is no difference). The dead-band fix settles in {} in the cascade.\n\n",
      claim_verdict(p.claim2), p.scenario().metrics.settle_band,
      opt3(p.run(study::kDeadbandAstsmc).result.metrics.settling_time));

  auto rmse = [&p](PaperRun i) { return g3(study::steady_rmse_norm(p.run(i))); };
  md += "### Claim 3 — higher tracking accuracy\n\n";
  md += "| coupling | astsmc steady RMSE ‖e_p‖ [m] | smc steady RMSE ‖e_p‖ [m] |\n|---|---|---|\n";
  md += fmt::format("| attitude | {} | {} |\n", rmse(study::kPaperAstsmc), rmse(study::kPaperSmc));
  md += fmt::format("| none | {} | {} |\n\n", rmse(study::kEq1Astsmc), rmse(study::kEq1Smc));
  md += fmt::format("Verdict: {}. With the dead-band fix the cascade's steady RMSE is {} m.\n\n",
                    claim_verdict(p.claim3), rmse(study::kDeadbandAstsmc));
  return md;
}

std::string claim4(const study::PaperStudy& p) {
  std::string md = "### Claim 4 — significantly less chattering\n\n";
  md +=
      "Chattering index: total variation per second of each input (docs/metrics.md). "
      "\"Significantly less\" is read as at least a factor of 2 below smc on every input.\n\n";
  md += "| run | u1 [N/s] | u2 [N·m/s] | u3 [N·m/s] | u4 [N·m/s] |\n|---|---|---|---|---|\n";
  for (PaperRun i : {study::kPaperAstsmc, study::kPaperSmc, study::kDeadbandAstsmc,
                     study::kEq1Astsmc, study::kEq1Smc}) {
    const Vec4& ch = p.run(i).result.metrics.chattering;
    md += fmt::format("| {} | {} | {} | {} | {} |\n", p.run(i).label, g4(ch[0]), g4(ch[1]),
                      g4(ch[2]), g4(ch[3]));
  }
  auto ratios = [&p](PaperRun a, PaperRun b) {
    const Vec4 r = study::chattering_ratio(p.run(a), p.run(b));
    return fmt::format("{} | {} | {} | {}", g3(r[0]), g3(r[1]), g3(r[2]), g3(r[3]));
  };
  md += fmt::format(
      "| smc ÷ astsmc, attitude | {} |\n| smc ÷ astsmc, none | {} |\n| smc ÷ dead band, "
      "attitude | {} |\n",
      ratios(study::kPaperAstsmc, study::kPaperSmc), ratios(study::kEq1Astsmc, study::kEq1Smc),
      ratios(study::kDeadbandAstsmc, study::kPaperSmc));
  md += fmt::format(
      "\nVerdict: {}. The paper's chattering grows with λ1 (section 4); the dead-band fix {} "
      "chatter at least 2× less than smc on every input in the cascade.\n\n",
      claim_verdict(p.claim4), p.fix_less_chattering ? "does" : "does not");
  return md;
}

std::string claim5(const study::PaperStudy& p) {
  std::string md = "### Claim 5 — the gains adjust themselves\n\n";
  md +=
      "Measured: λ1 at 1, 5, 10 s and at the end, and its late growth: the mean λ1 over the last "
      "quarter of the run minus that over the third quarter, divided by the maximum λ1 (≈ 0.25 "
      "for a gain that grows linearly, ≈ 0 for one that settles; \"adapts\" is read as ≤ "
      "0.05).\n\n";
  md +=
      "| run | λ1_x(1 s) | λ1_x(5 s) | λ1_x(10 s) | λ1_x end | late growth "
      "|\n|---|---|---|---|---|---|\n";
  for (const study::GainRow& g : p.gains) {
    md += fmt::format("| {} | {} | {} | {} | {} | {:.3f} |\n", p.run(g.run).label, g4(g.at_1s),
                      g4(g.at_5s), g4(g.at_10s), g4(g.end), g.late_growth);
  }
  md += fmt::format(
      "\nVerdict: {}. With μ = 0 the law of eq. (13) raises λ1 at ω1√(γ1/2) = {:g}/s whenever "
      "s ≠ 0, and in sampled time s is never exactly 0. The dead-band (Shtessel) law's late "
      "growth is {:.3f}.\n\n",
      claim_verdict(p.claim5), p.adapt_rate, p.gains[2].late_growth);
  return md;
}

}  // namespace

std::string claim_verdict(const study::ClaimVerdict& v) {
  if (v.attitude) return "**holds**";
  if (v.none) return "**holds only in the as-printed model** (`coupling: none`)";
  return "**does not hold**";
}

std::string plain(std::string s) {
  for (std::size_t i; (i = s.find("**")) != std::string::npos;) s.erase(i, 2);
  for (std::size_t i; (i = s.find('`')) != std::string::npos;) s.erase(i, 1);
  return s;
}

PaperFigures draw_paper_figures(const study::PaperStudy& p, int jobs, std::ostream* log,
                                const PlotOptions& options) {
  PaperFigures f;
  f.plots = true;
  f.runs = run_figures_parallel(
      {&p.run(study::kEq1Astsmc), &p.run(study::kPaperAstsmc), &p.run(study::kDeadbandAstsmc)},
      jobs, log, options);
  // The comparison figures read a run's label, colour, controller, folder, metrics and series.
  auto entry = [&p](PaperRun i) {
    const RunRecord& r = p.run(i);
    RunRecord e;
    e.label = std::string(to_string(r.loaded.scenario.controller.type));
    e.colour_key = r.colour_key;
    e.scenario = r.scenario;
    e.loaded = r.loaded;
    e.dir = r.dir;
    e.result = r.result;
    e.series = r.series;
    return e;
  };
  std::vector<RunRecord> att;
  for (PaperRun i : {study::kPaperAstsmc, study::kDeadbandAstsmc, study::kPaperStsmc,
                     study::kPaperSmc, study::kPaperPid})
    att.push_back(entry(i));
  att[1].label = "astsmc dead band";
  att[1].colour_key = "astsmc-deadband";
  std::vector<RunRecord> none;
  for (PaperRun i : {study::kEq1Astsmc, study::kEq1Stsmc, study::kEq1Smc, study::kEq1Pid})
    none.push_back(entry(i));
  f.attitude = comparison_figures(p.out, "attitude", "coupling: attitude (physical cascade)", att,
                                  log, options);
  f.none =
      comparison_figures(p.out, "none", "coupling: none (eq. 1 as printed)", none, log, options);
  return f;
}

std::string paper_claims_markdown(const study::PaperStudy& p) {
  std::string overrides;
  for (const std::string& s : p.sets) overrides += " --set " + s;
  std::string md =
      "# Reproducing *Trajectory Control of Quadrotor UAV Based on Adaptive Super-twisting "
      "Sliding Mode*\n\n";
  md += fmt::format(
      "Generated by quadtwist {} with `quadtwist reproduce{}`. Every number below is computed "
      "from the {} runs under `runs/` (each with its `summary.json`, `timeseries.csv` and "
      "`scenario.yaml`); `comparison.md` lists them all. Metric definitions: "
      "`docs/metrics.md`.\n\n",
      QUADTWIST_VERSION, overrides, p.runs.size());
  md += setup(p);
  md += runs_table(p);
  md += "## 3. The paper's claims, tested\n\n";
  md += claim1(p);
  md += claims_2_and_3(p);
  md += claim4(p);
  md += claim5(p);
  return md;
}

std::vector<std::string> paper_console(const study::PaperStudy& p) {
  return {
      "  claim 1 finite-time convergence of s:  " + plain(claim_verdict(p.claim1)),
      "  claim 2 faster than smc:               " + plain(claim_verdict(p.claim2)),
      "  claim 3 more accurate than smc:        " + plain(claim_verdict(p.claim3)),
      "  claim 4 significantly less chattering: " + plain(claim_verdict(p.claim4)),
      "  claim 5 self-adjusting gains:          " + plain(claim_verdict(p.claim5)),
  };
}

}  // namespace quadtwist::report
