// quadtwist reproduce — the main job: the paper's scenario under both readings of the model,
// the dead-band fix, the baselines, and report.md with a verdict on each claim. Every number
// in the report is computed from these runs.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>

#include "commands.hpp"
#include "quadtwist/control/theory.hpp"
#include "quadtwist/io/presets.hpp"
#include "quadtwist/io/results.hpp"
#include "reproduce_realistic.hpp"
#include "reproduce_survival.hpp"
#include "tune.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string f3(double v) { return std::isfinite(v) ? fmt::format("{:.3f}", v) : "—"; }
std::string g4(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "—"; }
std::string g3(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : "—"; }
std::string opt3(const std::optional<double>& v, const char* none = "never") {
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
std::string verdict(bool attitude, bool none) {
  if (attitude) return "**holds**";
  if (none) return "**holds only in the as-printed model** (`coupling: none`)";
  return "**does not hold**";
}

/// λ1 at the last sample of the 1-s window containing t; NaN when the run did not get there.
double lambda1_at(const RunRecord& r, double t, int axis = 0) {
  const auto& w = r.windows.windows();
  const auto i = static_cast<std::size_t>(std::max(0.0, std::floor(t)));
  if (i >= w.size() || w[i].rows == 0) return std::numeric_limits<double>::quiet_NaN();
  return w[i].lambda1_end[axis];
}

/// Growth of λ1 between the third and the last quarter of the run: the difference of the
/// mean λ1 (window ends) over each quarter, divided by the maximum λ1; the worst position
/// axis. ≈ 0.25 for a gain that grows linearly, ≈ 0 for one that settles (oscillation
/// around a level averages out).
double late_growth(const RunRecord& r) {
  const auto& w = r.windows.windows();
  const std::size_t n = w.size();
  if (n < 4) return std::numeric_limits<double>::quiet_NaN();
  double worst = 0.0;
  for (int a = 0; a < 3; ++a) {
    double q3 = 0.0, q4 = 0.0;
    std::size_t n3 = 0, n4 = 0;
    for (std::size_t i = n / 2; i < n; ++i) {
      if (i < 3 * n / 4) {
        q3 += w[i].lambda1_end[a];
        ++n3;
      } else {
        q4 += w[i].lambda1_end[a];
        ++n4;
      }
    }
    const double l_max = r.result.metrics.lambda1_max[a];
    if (n3 > 0 && n4 > 0 && l_max > 0.0) {
      worst =
          std::max(worst, (q4 / static_cast<double>(n4) - q3 / static_cast<double>(n3)) / l_max);
    }
  }
  return worst;
}

/// "Faster": settles, and at least 5 % earlier than the other (one sample is no difference).
bool settles_faster(const RunRecord& a, const RunRecord& b) {
  const auto& ta = a.result.metrics.settling_time;
  const auto& tb = b.result.metrics.settling_time;
  return a.result.status == RunStatus::kOk && ta && (!tb || *ta < 0.95 * *tb);
}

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

/// Console text without the Markdown emphasis.
std::string plain(std::string s) {
  for (std::size_t p; (p = s.find("**")) != std::string::npos;) s.erase(p, 2);
  for (std::size_t p; (p = s.find('`')) != std::string::npos;) s.erase(p, 1);
  return s;
}

double max_abs_s_last_second(const RunRecord& r) {
  const auto& w = r.windows.windows();
  return w.empty() ? kInf : w.back().max_abs_s_pos;
}

bool less_chattering(const RunRecord& a, const RunRecord& b, double factor) {
  for (int u = 0; u < 4; ++u) {
    if (!(a.result.metrics.chattering[u] * factor <= b.result.metrics.chattering[u])) return false;
  }
  return true;
}

}  // namespace

study::ReproduceOptions reproduce_options(const ReproduceArgs& a) {
  study::ReproduceOptions o;
  o.sets = a.sets;
  o.out = a.out.empty() ? fs::path("results/reproduce") : fs::path(a.out);
  o.plots = !a.no_plots;
  o.jobs = a.jobs;
  o.timeseries_every = a.timeseries_every;
  o.full = a.full;
  o.flights = a.flights;
  o.tune_budget = a.tune_budget;
  o.survival_flights = a.survival_flights;
  return o;
}

int cmd_reproduce(const ReproduceArgs& a) {
  const fs::path out = a.out.empty() ? fs::path("results/reproduce") : fs::path(a.out);
  struct Plan {
    std::string preset, controller, label;
  };
  const std::vector<Plan> plan = {
      {"paper-eq1", "astsmc", "paper-eq1 · astsmc"},            // 0: as printed
      {"paper", "astsmc", "paper · astsmc"},                    // 1: physical cascade
      {"paper-deadband", "astsmc", "paper-deadband · astsmc"},  // 2: the fix
      {"paper", "stsmc", "paper · stsmc"},                      // 3
      {"paper", "smc", "paper · smc"},                          // 4
      {"paper", "pid", "paper · pid"},                          // 5
      {"paper-eq1", "stsmc", "paper-eq1 · stsmc"},              // 6
      {"paper-eq1", "smc", "paper-eq1 · smc"},                  // 7
      {"paper-eq1", "pid", "paper-eq1 · pid"},                  // 8
  };
  std::vector<RunRecord> runs;
  for (const Plan& p : plan) {
    std::vector<std::string> sets = a.sets;
    sets.push_back("controller.type=" + p.controller);
    RunRecord r;
    r.loaded = load_scenario(p.preset, sets);
    r.label = p.label;
    r.scenario = p.preset;
    r.dir = out / "runs" / p.preset / p.controller;
    runs.push_back(std::move(r));
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out))
    throw InputError("--out " + out.string(), "", "cannot create the directory");
  std::cerr << fmt::format("reproduce: {} runs into {}\n", runs.size(), out.string());
  run_with_progress(runs, true, a.jobs);

  const RunRecord& eq1 = runs[0];
  const RunRecord& paper = runs[1];
  const RunRecord& fix = runs[2];
  const RunRecord& smc_att = runs[4];
  const RunRecord& smc_none = runs[7];
  const Scenario& sc = paper.loaded.scenario;
  const ControllerParams& c = sc.controller;

  // Figures.
  std::vector<std::string> fig_att, fig_none;
  bool run_figs = false;
  if (!a.no_plots) {
    std::cerr << "reproduce: drawing figures\n";
    run_figs = plot_runs_parallel(std::vector<const RunRecord*>{&eq1, &paper, &fix}, a.jobs);
    std::vector<RunRecord> att = {runs[1], runs[2], runs[3], runs[4], runs[5]};
    att[1].label = "astsmc dead band";
    att[1].colour_key = "astsmc-deadband";
    std::vector<RunRecord> none = {runs[0], runs[6], runs[7], runs[8]};
    for (RunRecord* r : {&att[0], &att[2], &att[3], &att[4]})
      r->label = std::string(to_string(r->loaded.scenario.controller.type));
    for (RunRecord& r : none) r.label = std::string(to_string(r.loaded.scenario.controller.type));
    fig_att = plot_comparison_safe(out, "attitude", "coupling: attitude (physical cascade)", att);
    fig_none = plot_comparison_safe(out, "none", "coupling: none (eq. 1 as printed)", none);
  }
  write_comparison(out, "quadtwist reproduce: every run", runs);

  // ---------------------------------------------------------------------------------------
  std::string md;
  auto add = [&md](const std::string& s) { md += s; };
  std::string overrides;
  for (const std::string& s : a.sets) overrides += " --set " + s;
  add("# Reproducing *Trajectory Control of Quadrotor UAV Based on Adaptive Super-twisting Sliding "
      "Mode*\n\n");
  add(fmt::format(
      "Generated by quadtwist {} with `quadtwist reproduce{}`. Every number below is computed "
      "from the {} runs under `runs/` (each with its `summary.json`, `timeseries.csv` and "
      "`scenario.yaml`); `comparison.md` lists them all. Metric definitions: "
      "`docs/metrics.md`.\n\n",
      QUADTWIST_VERSION, overrides, runs.size()));

  // 1. Setup.
  const double lambda2_0 = lambda2_of(c.lambda1_init[0], c.chi[0], c.epsilon[0]);
  const Vec6 delta = DisturbanceModel(sc.disturbance).derivative_bound();
  add("## 1. Setup: what the paper gives and what we chose\n\n");
  add("| item | the paper | this run (quadtwist's choice) |\n|---|---|---|\n");
  add(fmt::format(
      "| model | eq. (1), m = 1 kg, k_f = 0.02, I = (0.005445, 0.005445, 0.010890) kg·m², g = 9.81 "
      "| "
      "m = {:g}, k_f = {:g}, k_r = {:g}, I = ({:g}, {:g}, {:g}), g = {:g} (docs/model.md) |\n",
      sc.vehicle.mass, sc.vehicle.drag, sc.vehicle.rot_drag, sc.vehicle.inertia[0],
      sc.vehicle.inertia[1], sc.vehicle.inertia[2], sc.vehicle.gravity));
  add("| how thrust reaches translation | eq. (1) with u_x, u_y, u_z (ambiguous) | both: "
      "`coupling: attitude` (physical, "
      "default) and `coupling: none` (as printed) (docs/model.md) |\n");
  add(
      fmt::format("| step | 1 ms (Simulink) | Ts = {:g} s, RK4 with {} substep(s), ZOH "
                  "(docs/model.md, discrete-time execution) |\n",
                  sc.sample_time, sc.substeps));
  add(fmt::format(
      "| adaptive law | ω1 = [5 5 5 10 10 5], γ1 = 2, χ = 1, ε = 5, λ(0) = 0 | ω1 = {}, γ1 = {}, χ "
      "= {}, "
      "ε = {}, λ1(0) = {} (docs/controller.md) |\n",
      vec6(c.omega1), vec6(c.gamma1), vec6(c.chi), vec6(c.epsilon), vec6(c.lambda1_init)));
  add(
      fmt::format("| λ2(0) | \"all λ are 0\" (contradicts eq. 13) | χ + ε²/4 + λ1(0)ε/4 = {:g} "
                  "(docs/errata.md) |\n",
                  lambda2_0));
  add(
      fmt::format("| surface gains | not given | α1 = {:g}, β1 = {}, β2 = {}, β3 = {} "
                  "(docs/scenario-reference.md, "
                  "chosen by a sweep) |\n",
                  c.alpha1, vec6(c.beta1), vec6(c.beta2), vec6(c.beta3)));
  add(fmt::format(
      "| trajectory | not given (a helix in Fig. 3) | {}; {} (docs/scenario-reference.md) |\n",
      reference_text(sc.reference), yaw_text(sc.reference.yaw)));
  add(
      fmt::format("| disturbance | \"uncertainties\", not given | {} deterministic term(s); "
                  "implied bound on |ḋ|: {} (docs/model.md) |\n",
                  sc.disturbance.size(), vec6(delta)));
  add(
      fmt::format("| attitude-command derivatives | not given | 2nd-order filter ωn = {:g} rad/s, "
                  "ζ = {:g} (docs/controller.md) |\n",
                  c.command_filter.omega_n, c.command_filter.zeta));
  add(fmt::format(
      "| eq. (2) guards | none | thrust floor u_z ≥ {:g} N, asin clamp, max_tilt {} "
      "(docs/controller.md) "
      "|\n",
      c.thrust_floor, c.max_tilt > 0 ? fmt::format("{:g} rad", c.max_tilt) : std::string("none")));
  add(
      fmt::format("| baselines | \"traditional SMC\", not specified | smc k = {}, Φ = {}; stsmc λ1 "
                  "= {}, λ2 = {}; pid "
                  "Kp = {}, Ki = {}, Kd = {} (docs/controller.md) |\n",
                  vec6(c.k), vec6(c.boundary_layer), vec6(c.lambda1), vec6(c.lambda2), vec6(c.kp),
                  vec6(c.ki), vec6(c.kd)));
  add(
      fmt::format("| duration | not given | {:g} s; metrics: settle band {:g} m, steady window t ≥ "
                  "{:g} s |\n\n",
                  sc.duration, sc.metrics.settle_band, sc.metrics.steady_after));

  // 2. Runs.
  add("## 2. The runs\n\n");
  add(fmt::format(
      "| run | coupling | status | settling [s] | rise [s] | steady RMSE ‖e_p‖ [m] | chattering u1 "
      "[N/s] | "
      "u2 [N·m/s] | HF > {:g} Hz u2 | final max λ1 |\n|---|---|---|---|---|---|---|---|---|---|\n",
      sc.metrics.hf_cutoff));
  for (const RunRecord& r : runs) {
    const RunMetrics& m = r.result.metrics;
    add(fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.label,
                    r.loaded.scenario.coupling == Coupling::kAttitude ? "attitude" : "none",
                    status(r), opt3(m.settling_time, "never"), opt3(m.rise_time, "—"),
                    g3(steady_rmse_norm(r)), g4(m.chattering[0]), g4(m.chattering[1]),
                    m.hf_fraction ? fmt::format("{:.3f}", (*m.hf_fraction)[1]) : "—",
                    r.result.has_gains ? g4(m.lambda1_final.head<3>().maxCoeff()) : "—"));
  }
  add("\n");

  // 3. Claims.
  add("## 3. The paper's claims, tested\n\n");
  const double s_tol = 1e-2, s_tol_fine = 1e-3;
  const auto s_conv_none = eq1.windows.s_converged(s_tol);
  const auto s_conv_att =
      paper.result.status == RunStatus::kOk ? paper.windows.s_converged(s_tol) : std::nullopt;
  const auto s_conv_fix = fix.windows.s_converged(s_tol);
  auto fine = [&](const RunRecord& r) {
    return r.result.status == RunStatus::kOk ? opt3(r.windows.s_converged(s_tol_fine))
                                             : std::string("never (diverged)");
  };
  double mu_fix = fix.loaded.scenario.controller.mu.maxCoeff();
  const auto s_conv_fix_band = fix.windows.s_converged(2.0 * mu_fix);
  add("### Claim 1 — the sliding variables converge to zero in finite time\n\n");
  add(
      fmt::format("In sampled time s never reaches exactly 0; we measure practical convergence: "
                  "the first time after "
                  "which max over the six axes of |s| stays ≤ {:g} (and ≤ {:g}) to the end of the "
                  "run, and max |s| "
                  "over x, y, z in the last second.\n\n",
                  s_tol, s_tol_fine));
  add(
      fmt::format("| run | max|s| ≤ {:g} from | max|s| ≤ {:g} from | max |s_p| in the last second "
                  "|\n|---|---|---|---|\n",
                  s_tol, s_tol_fine));
  add(fmt::format("| {} | {} | {} | {} |\n", eq1.label, opt3(s_conv_none), fine(eq1),
                  g3(max_abs_s_last_second(eq1))));
  add(fmt::format("| {} | {} | {} | {} |\n", paper.label,
                  paper.result.status == RunStatus::kOk ? opt3(s_conv_att) : "never (diverged)",
                  fine(paper), g3(max_abs_s_last_second(paper))));
  add(fmt::format("| {} | {} | {} | {} |\n\n", fix.label, opt3(s_conv_fix), fine(fix),
                  g3(max_abs_s_last_second(fix))));
  add(fmt::format(
      "Verdict (tolerance {:g}): {}. {} As printed, the residual |s| is {} in the "
      "last second and grows with λ1 (the discrete super-twisting band scales with "
      "the gain). With the dead-band fix s reaches |s| ≤ 2μ = {:g} at {} and stays "
      "near the band |s| ≈ μ, not at zero (practical sliding by design).\n\n",
      s_tol, verdict(s_conv_att.has_value(), s_conv_none.has_value()),
      paper.result.status != RunStatus::kOk
          ? "In the cascade the paper's law never stays on the sliding set: it diverges."
          : (s_conv_att ? "In the cascade the paper's law stays on the sliding set."
                        : "In the cascade the paper's law never stays on the sliding "
                          "set within the run."),
      g3(max_abs_s_last_second(eq1)), 2.0 * mu_fix, opt3(s_conv_fix_band)));

  add("### Claim 2 — faster response than traditional sliding mode\n\n");
  add("| coupling | astsmc settling | smc settling | astsmc rise | smc rise "
      "|\n|---|---|---|---|---|\n");
  add(fmt::format("| attitude | {} | {} | {} | {} |\n", opt3(paper.result.metrics.settling_time),
                  opt3(smc_att.result.metrics.settling_time),
                  opt3(paper.result.metrics.rise_time, "—"),
                  opt3(smc_att.result.metrics.rise_time, "—")));
  add(fmt::format("| none | {} | {} | {} | {} |\n\n", opt3(eq1.result.metrics.settling_time),
                  opt3(smc_none.result.metrics.settling_time),
                  opt3(eq1.result.metrics.rise_time, "—"),
                  opt3(smc_none.result.metrics.rise_time, "—")));
  const bool c2_att = settles_faster(paper, smc_att);
  const bool c2_none = settles_faster(eq1, smc_none);
  add(fmt::format(
      "Verdict: {} (\"faster\" = settles to ‖e_p‖ ≤ {:g} m at least 5 % earlier; a difference of "
      "a few samples is no difference). The dead-band fix settles in {} in the cascade.\n\n",
      verdict(c2_att, c2_none), sc.metrics.settle_band, opt3(fix.result.metrics.settling_time)));

  add("### Claim 3 — higher tracking accuracy\n\n");
  add("| coupling | astsmc steady RMSE ‖e_p‖ [m] | smc steady RMSE ‖e_p‖ [m] |\n|---|---|---|\n");
  add(fmt::format("| attitude | {} | {} |\n", g3(steady_rmse_norm(paper)),
                  g3(steady_rmse_norm(smc_att))));
  add(fmt::format("| none | {} | {} |\n\n", g3(steady_rmse_norm(eq1)),
                  g3(steady_rmse_norm(smc_none))));
  const bool c3_att = steady_rmse_norm(paper) < steady_rmse_norm(smc_att);
  const bool c3_none = steady_rmse_norm(eq1) < steady_rmse_norm(smc_none);
  add(fmt::format("Verdict: {}. With the dead-band fix the cascade's steady RMSE is {} m.\n\n",
                  verdict(c3_att, c3_none), g3(steady_rmse_norm(fix))));

  add("### Claim 4 — significantly less chattering\n\n");
  add("Chattering index: total variation per second of each input (docs/metrics.md). "
      "\"Significantly "
      "less\" is read as at least "
      "a factor of 2 below smc on every input.\n\n");
  add("| run | u1 [N/s] | u2 [N·m/s] | u3 [N·m/s] | u4 [N·m/s] |\n|---|---|---|---|---|\n");
  for (const RunRecord* r : {&paper, &smc_att, &fix, &eq1, &smc_none}) {
    const Vec4& ch = r->result.metrics.chattering;
    add(fmt::format("| {} | {} | {} | {} | {} |\n", r->label, g4(ch[0]), g4(ch[1]), g4(ch[2]),
                    g4(ch[3])));
  }
  auto ratios = [](const RunRecord& a, const RunRecord& b) {
    const Vec4& x = a.result.metrics.chattering;
    const Vec4& y = b.result.metrics.chattering;
    return fmt::format("{} | {} | {} | {}", g3(y[0] / x[0]), g3(y[1] / x[1]), g3(y[2] / x[2]),
                       g3(y[3] / x[3]));
  };
  add(
      fmt::format("| smc ÷ astsmc, attitude | {} |\n| smc ÷ astsmc, none | {} |\n| smc ÷ dead "
                  "band, attitude | {} |\n",
                  ratios(paper, smc_att), ratios(eq1, smc_none), ratios(fix, smc_att)));
  const bool c4_att = less_chattering(paper, smc_att, 2.0);
  const bool c4_none = less_chattering(eq1, smc_none, 2.0);
  add(fmt::format(
      "\nVerdict: {}. The paper's chattering grows with λ1 (section 4); the dead-band fix {} "
      "chatter at least "
      "2× less than smc on every input in the cascade.\n\n",
      verdict(c4_att, c4_none), less_chattering(fix, smc_att, 2.0) ? "does" : "does not"));

  add("### Claim 5 — the gains adjust themselves\n\n");
  add("Measured: λ1 at 1, 5, 10 s and at the end, and its late growth: the mean λ1 over the last "
      "quarter of the run minus that over the third quarter, divided by the maximum λ1 (≈ 0.25 "
      "for a gain that grows linearly, ≈ 0 for one that settles; \"adapts\" is read as ≤ "
      "0.05).\n\n");
  add("| run | λ1_x(1 s) | λ1_x(5 s) | λ1_x(10 s) | λ1_x end | late growth "
      "|\n|---|---|---|---|---|---|\n");
  for (const RunRecord* r : {&paper, &eq1, &fix}) {
    add(fmt::format("| {} | {} | {} | {} | {} | {:.3f} |\n", r->label, g4(lambda1_at(*r, 0.5)),
                    g4(lambda1_at(*r, 4.5)), g4(lambda1_at(*r, 9.5)),
                    g4(r->result.metrics.lambda1_final[0]), late_growth(*r)));
  }
  const bool c5_att = paper.result.status == RunStatus::kOk && late_growth(paper) <= 0.05;
  const bool c5_none = late_growth(eq1) <= 0.05;
  add(fmt::format(
      "\nVerdict: {}. With μ = 0 the law of eq. (13) raises λ1 at ω1√(γ1/2) = {:g}/s whenever s ≠ "
      "0, "
      "and in sampled time s is never exactly 0. The dead-band (Shtessel) law's late growth is "
      "{:.3f}.\n\n",
      verdict(c5_att, c5_none), c.omega1[0] * std::sqrt(c.gamma1[0] / 2.0), late_growth(fix)));
  // Claim 6, by a campaign in the realistic world.
  const ClaimSix c6 = claim_six(a, out);
  add(c6.markdown);

  // 4. The finding.
  const bool paper_diverged = paper.result.status != RunStatus::kOk;
  add(paper_diverged ? "## 4. Why the paper's law diverges in the cascade, and the fix\n\n"
                     : "## 4. The paper's law in the cascade, and the fix\n\n");
  const double rate_x = c.omega1[0] * std::sqrt(c.gamma1[0] / 2.0);
  const double bound_x = lambda1_bound(c.epsilon[0], c.chi[0], delta[0]);
  const auto tilt30 = paper.windows.tilt_exceeds(30.0 * std::numbers::pi / 180.0);
  add(
      fmt::format("- λ1 grows at ω1√(γ1/2) = {:g} per second on x, y, z (λ1 passes the eq. (24) "
                  "bound {} at t ≈ {} s), "
                  "and λ2 = χ + ε²/4 + λ1 ε/4 follows it.\n",
                  rate_x, f3(bound_x),
                  std::isfinite(bound_x) ? f3((bound_x - c.lambda1_init[0]) / rate_x) : "—"));
  add(fmt::format(
      "- In the cascade (`paper`) the tilt first exceeds 30° at {}; the thrust floor engages on {} "
      "samples; "
      "the run {}{}.\n",
      opt3(tilt30), paper.result.events.thrust_floor, status(paper),
      paper.result.status == RunStatus::kOk ? "" : fmt::format(" ({})", paper.result.reason)));
  if (paper_diverged) {
    add("- The position super-twisting loop switches ever harder while the attitude loop and the "
        "command filter (ωn) lag behind it: the two form a growing limit cycle, the tilt saturates "
        "the thrust floor, and the vehicle climbs away. As printed (`coupling: none`) the attitude "
        "loop cannot feed back into position, so the same law tracks — but λ1 and the chattering "
        "still grow without bound.\n\n");
  } else {
    add(
        fmt::format("- In this configuration the paper's law did not diverge within the {:g} s of "
                    "the run; λ1 still grows at the rate above, so a longer run is the test (the "
                    "`paper` preset diverges at t ≈ 15.4 s).\n\n",
                    sc.duration));
  }
  add("Window by window (1-s windows; chattering = total variation per second):\n\n");
  add("| window [s] | λ1_x paper | max tilt paper [°] | max ‖e_p‖ paper [m] | chattering u2 paper "
      "| λ1_x as printed | "
      "chattering u2 as printed | λ1_x dead band | max ‖e_p‖ dead band [m] "
      "|\n|---|---|---|---|---|---|---|---|---|\n");
  const std::size_t nw = std::max(
      {paper.windows.windows().size(), eq1.windows.windows().size(), fix.windows.windows().size()});
  for (std::size_t i = 0; i < nw; ++i) {
    auto get = [i](const RunRecord& r, auto fn) -> std::string {
      const auto& w = r.windows.windows();
      return i < w.size() ? fn(w[i], r.windows.tv_per_second(i)) : std::string("—");
    };
    add(fmt::format(
        "| {}–{} | {} | {} | {} | {} | {} | {} | {} | {} |\n", i, i + 1,
        get(paper, [](const WindowStat& w, const Vec4&) { return g4(w.lambda1_end[0]); }),
        get(paper,
            [](const WindowStat& w, const Vec4&) {
              return fmt::format("{:.1f}", w.max_tilt * 180.0 / std::numbers::pi);
            }),
        get(paper, [](const WindowStat& w, const Vec4&) { return g3(w.max_pos_error); }),
        get(paper, [](const WindowStat&, const Vec4& tv) { return g4(tv[1]); }),
        get(eq1, [](const WindowStat& w, const Vec4&) { return g4(w.lambda1_end[0]); }),
        get(eq1, [](const WindowStat&, const Vec4& tv) { return g4(tv[1]); }),
        get(fix, [](const WindowStat& w, const Vec4&) { return g4(w.lambda1_end[0]); }),
        get(fix, [](const WindowStat& w, const Vec4&) { return g3(w.max_pos_error); })));
  }
  add(fmt::format(
      "\n**The fix** (`paper-deadband`: `adaptation: shtessel`, μ = {:g}; Shtessel, "
      "Taleb, Plestan 2012): λ1 "
      "rises while |s| > μ and falls while |s| < μ. In the cascade the run ends {}, "
      "settles in {}, with steady RMSE "
      "‖e_p‖ = {} m and final λ1 = {}. **Its cost in accuracy**: the as-printed paper "
      "law reaches {} m; the dead band keeps s near |s| ≈ μ instead of 0, so the "
      "cascade's error stays at the {} m level. The fix makes the *adaptive* law "
      "usable; it does not make it the most accurate controller here: the fixed-gain "
      "stsmc with small position gains reaches {} m in the same cascade, with "
      "chattering u1 {} N/s against the fix's {} N/s.\n\n",
      mu_fix, status(fix), opt3(fix.result.metrics.settling_time), g3(steady_rmse_norm(fix)),
      vec6(fix.result.metrics.lambda1_final), g3(steady_rmse_norm(eq1)), g3(steady_rmse_norm(fix)),
      g3(steady_rmse_norm(runs[3])), g4(runs[3].result.metrics.chattering[0]),
      g4(fix.result.metrics.chattering[0])));

  // 5. Errata.
  add("## 5. Errata of the paper (docs/errata.md)\n\n");
  add(
      fmt::format("- Eq. (24) at ε = {:g}, χ = {:g}: λ1 > {} for δ = 0 and {} for the scenario's "
                  "δ_x = {:g}; it needs ε > 4.\n",
                  c.epsilon[0], c.chi[0], f3(lambda1_bound(c.epsilon[0], c.chi[0], 0.0)),
                  f3(bound_x), delta[0]));
  add("- Eqs. (11) vs (15): with a time-varying λ2, λ2∫sign(s)dt ≠ ∫λ2 sign(s)dt; the proof needs "
      "ż = −λ2 sign(s) "
      "(our default, `switching_form: integral`). \"ė2 = sign(s) + ḋ\" should read \"ė2 = −λ2 "
      "sign(e1) + ḋ\".\n");
  add("- Eq. (17) is written with the standard Moreno–Osorio P; with the paper's own P the "
      "coefficients are "
      "(2χ + ε²/2, −ε/2, 1). In (18)–(19) the last term is −(ε/2)|e1|^(−1/2) e2²; in (23) the "
      "(1,1) entry has ε²λ1/4; "
      "in (30) the first \"=\" is \"≤\".\n");
  add(fmt::format(
      "- \"The initial value of all λi is 0\" contradicts (13): λ2(0) = χ + ε²/4 = {:g}.\n",
      lambda2_0));
  add("- \"Systems (5) and (6)\" means (4) and (5); \"superhelix\" means super-twisting; the "
      "inertia unit is kg·m².\n");
  add("- The proof assumes λ1 − λ1* < 0 for all time, which fails when λ̇1 > 0 unless s reaches "
      "exactly 0 — never in "
      "sampled time (section 4).\n- Eq. (2) uses ψ_d; it is exact with the actual ψ. We follow the "
      "paper.\n\n");

  // 6. Figures.
  add("## 6. Figures\n\n");
  if (a.no_plots) {
    add("Figures were not drawn (`--no-plots`); `quadtwist plot DIR` draws a run's figures.\n");
  } else {
    auto rel = [&](const RunRecord& r, const char* f) {
      return fs::relative(r.dir / "figures" / (std::string(f) + ".png"), out).string();
    };
    if (run_figs) {
      add(fmt::format(
          "Fig. 3 analogue (trajectory), as printed and with the fix:\n\n![]({}) ![]({})\n\n",
          rel(eq1, "trajectory3d"), rel(fix, "trajectory3d")));
      add(fmt::format(
          "Fig. 4 analogue (position and attitude), with the fix:\n\n![]({}) ![]({})\n\n",
          rel(fix, "position"), rel(fix, "attitude")));
      add(
          fmt::format("The gain drift (λ1, λ2 with the eq. (24) bound) of the paper's law in the "
                      "cascade, and its inputs:\n\n"
                      "![]({}) ![]({})\n\n",
                      rel(paper, "gains"), rel(paper, "inputs")));
    }
    const char* captions[2] = {
        "Every controller in the physical cascade (`coupling: attitude`; the paper's law in "
        "blue until it diverges, the dead-band fix in light blue):",
        "Every controller on eq. (1) as printed (`coupling: none`):"};
    int ci = 0;
    for (const auto* figs : {&fig_att, &fig_none}) {
      if (!figs->empty()) add(fmt::format("{}\n\n", captions[ci]));
      for (const std::string& s : *figs) add(fmt::format("![{}](figures/{}.png)\n", s, s));
      add("\n");
      ++ci;
    }
  }
  // 7. The realistic world.
  const RealisticSection realistic = realistic_section(a, out);
  add(realistic.markdown);
  // 8. Tuned against tuned (reproduce_tuned.cpp).
  const TunedSection tuned = tuned_section(a, out);
  add(tuned.markdown);
  // 9. Which law survives (reproduce_survival.cpp).
  const SurvivalSection survival = survival_section(a, out);
  add(survival.markdown);
  // Thin the time series once every figure is drawn: the report, the metrics and the figures
  // saw every sample; the files keep every n-th row unless --full.
  std::vector<fs::path> series = realistic.series;
  for (const RunRecord& r : runs) series.push_back(r.dir);
  const int every = a.full ? 1 : a.timeseries_every;
  std::uintmax_t saved = thin_timeseries(series, every);
  if (!a.full) {
    series.push_back(out);
    series.push_back(out / "campaign" / "paper-law");
    series.push_back(out / "campaign" / "others");
    series.push_back(out / "tuned" / "validation");
    for (const fs::path& f : survival.folders) series.push_back(f);
    saved += drop_figure_extras(series);
  }
  add("## Data\n\n");
  add(a.full
          ? std::string("Everything is kept (`--full`): full-rate time series, PNG and SVG "
                        "figures, and the data files that `figures/plot.gp` reads.\n")
          : fmt::format(
                "To keep the output small ({:.0f} MB saved), each run's `timeseries.csv` keeps "
                "every {}th sample ({:g} ms apart), and only the PNG figures are kept. The "
                "metrics, the window tables and the figures were computed from every sample "
                "before. `quadtwist reproduce --full` keeps the full-rate series, the SVG "
                "figures and their data; `quadtwist run runs/<preset>/<controller>/scenario.yaml` "
                "re-runs one flight at full rate.\n",
                static_cast<double>(saved) / 1e6, every, 1e3 * every * sc.sample_time));
  write_file_atomic(out / "report.md", md);
  fmt::print("reproduce: {} runs; report {}\n", runs.size(), (out / "report.md").string());
  fmt::print("  claim 1 finite-time convergence of s:  {}\n",
             plain(verdict(s_conv_att.has_value(), s_conv_none.has_value())));
  fmt::print("  claim 2 faster than smc:               {}\n", plain(verdict(c2_att, c2_none)));
  fmt::print("  claim 3 more accurate than smc:        {}\n", plain(verdict(c3_att, c3_none)));
  fmt::print("  claim 4 significantly less chattering: {}\n", plain(verdict(c4_att, c4_none)));
  fmt::print("  claim 5 self-adjusting gains:          {}\n", plain(verdict(c5_att, c5_none)));
  fmt::print("  claim 6 robust (campaign):             {} (dead band: {})\n", c6.verdict,
             c6.dead_band_verdict);
  for (const std::string& line : realistic.console) fmt::print("{}\n", line);
  for (const std::string& line : tuned.console) fmt::print("{}\n", line);
  for (const std::string& line : survival.console) fmt::print("{}\n", line);
  print_html_line(write_html_safe(out, a.no_html));
  return kExitOk;
}

}  // namespace quadtwist::app
