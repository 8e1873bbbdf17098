// quadtwist — sections 1–6 of `reproduce` (report.md,
// docs/metrics.md#how-reproduce-reads-the-papers-claims): the paper's scenario under both readings
// of the model, the dead-band fix and the baselines (nine runs), and every number the sections
// print, as data: the claim verdicts of claims 1–5, the tables' rows and the window table of
// section 4. The Markdown is written by report/reproduce_paper.hpp; the helpers below are pure
// functions of finished runs.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "quadtwist/study/compare.hpp"
#include "quadtwist/study/reproduce_options.hpp"
#include "quadtwist/types.hpp"

namespace quadtwist::study {

/// The nine runs, in the order of `PaperStudy::runs` (preset · controller).
enum PaperRun : std::size_t {
  kEq1Astsmc = 0,   ///< paper-eq1 · astsmc: eq. (1) as printed
  kPaperAstsmc,     ///< paper · astsmc: the physical cascade
  kDeadbandAstsmc,  ///< paper-deadband · astsmc: the fix
  kPaperStsmc,
  kPaperSmc,
  kPaperPid,
  kEq1Stsmc,
  kEq1Smc,
  kEq1Pid,
  kPaperRunCount
};

/// The records of the nine runs (preset, controller, label, out/runs/PRESET/CONTROLLER), not
/// yet run; `sets` apply to each before its `controller.type`. Bad input throws InputError.
[[nodiscard]] std::vector<RunRecord> paper_runs(const std::vector<std::string>& sets,
                                                const std::filesystem::path& out);

// --- The numbers of the claims (docs/metrics.md#how-reproduce-reads-the-papers-claims) ---

/// λ1 on `axis` at the last sample of the 1-s window containing t; NaN when the run did not
/// get there.
[[nodiscard]] double lambda1_at(const RunRecord& r, double t, int axis = 0);

/// Growth of λ1 between the third and the last quarter of the run: the difference of the
/// mean λ1 (window ends) over each quarter, divided by the maximum λ1; the worst position
/// axis. ≈ 0.25 for a gain that grows linearly, ≈ 0 for one that settles (oscillation around
/// a level averages out). NaN with fewer than four windows.
[[nodiscard]] double late_growth(const RunRecord& r);

/// "Faster": `a` does not diverge, settles, and at least 5 % earlier than `b`
/// (t_a < 0.95 t_b: one sample is no difference); `b` never settling counts as later.
[[nodiscard]] bool settles_faster(const RunRecord& a, const RunRecord& b);

/// max |s| over x, y, z in the last 1-s window; +∞ without windows.
[[nodiscard]] double max_abs_s_last_second(const RunRecord& r);

/// `a` chatters at least `factor` times less than `b` on every input (u1..u4):
/// factor · chattering_a[u] ≤ chattering_b[u] (docs/metrics.md#response-speed-and-chattering);
/// false when any is NaN.
[[nodiscard]] bool less_chattering(const RunRecord& a, const RunRecord& b, double factor);

/// The chattering of `b` divided by that of `a`, per input (smc ÷ astsmc in claim 4's table).
[[nodiscard]] Vec4 chattering_ratio(const RunRecord& a, const RunRecord& b);

/// A claim judged in the physical cascade (`coupling: attitude`) and in eq. (1) as printed
/// (`coupling: none`).
struct ClaimVerdict {
  bool attitude = false;
  bool none = false;
};

/// One row of claim 1's table: when the sliding variables stay small.
struct SlidingRow {
  PaperRun run = kEq1Astsmc;
  bool diverged = false;
  /// First time from which max |s| ≤ s_tol; nullopt when never.
  std::optional<double> within_tol;
  /// A diverged run reads "never (diverged)" in the s_tol column (the cascade's row, whose
  /// verdict counts a diverged run as never converged).
  bool divergence_is_never = false;
  /// First time from which max |s| ≤ s_tol_fine; nullopt when never or diverged.
  std::optional<double> within_fine;
  double max_abs_s_last_second = 0.0;
};

/// One row of claim 5's table: λ1_x at 1, 5, 10 s (the windows containing 0.5, 4.5, 9.5 s) and
/// at the end, and the late growth.
struct GainRow {
  PaperRun run = kPaperAstsmc;
  double at_1s = 0.0, at_5s = 0.0, at_10s = 0.0, end = 0.0, late_growth = 0.0;
};

/// One row of section 4's window table; nullopt where the run did not reach the window.
struct WindowRow {
  std::optional<double> paper_lambda1, paper_tilt_deg, paper_max_ep, paper_tv_u2;
  std::optional<double> eq1_lambda1, eq1_tv_u2;
  std::optional<double> fix_lambda1, fix_max_ep;
};

/// Everything sections 1–6 print.
struct PaperStudy {
  std::filesystem::path out;      ///< the reproduction's folder (figures link relative to it)
  std::vector<std::string> sets;  ///< the `--set` overrides, as given
  std::vector<RunRecord> runs;    ///< kPaperRunCount runs, finished, indexed by PaperRun

  // Section 1.
  double lambda2_0 = 0.0;     ///< χ + ε²/4 + λ1(0)ε/4 on x
  Vec6 delta = Vec6::Zero();  ///< the disturbance's bound on |ḋ| per axis

  // Claim 1.
  double s_tol = 1e-2, s_tol_fine = 1e-3;
  std::array<SlidingRow, 3> sliding;      ///< as printed, the cascade, the fix
  double mu_fix = 0.0;                    ///< the fix's dead band μ (largest axis)
  std::optional<double> fix_within_band;  ///< the fix: max |s| ≤ 2μ from
  ClaimVerdict claim1;

  ClaimVerdict claim2;  ///< settles_faster, astsmc vs smc
  ClaimVerdict claim3;  ///< lower steady RMSE ‖e_p‖ than smc

  // Claim 4.
  double chattering_factor = 2.0;
  ClaimVerdict claim4;
  bool fix_less_chattering = false;  ///< the fix against smc in the cascade

  // Claim 5.
  double adapt_limit = 0.05;     ///< "adapts": late growth ≤ this
  std::array<GainRow, 3> gains;  ///< the cascade, as printed, the fix
  double adapt_rate = 0.0;       ///< ω1√(γ1/2) on x: λ1's rate while s ≠ 0 [1/s]
  ClaimVerdict claim5;

  // Section 4.
  double bound_x = 0.0;               ///< the eq. (24) bound on λ1 for δ_x (NaN/∞ when none)
  double bound_no_disturbance = 0.0;  ///< the eq. (24) bound for δ = 0 (section 5)
  double bound_time = 0.0;       ///< when λ1_x passes it at adapt_rate [s]; NaN when not finite
  std::optional<double> tilt30;  ///< the cascade: the tilt first exceeds 30°
  std::vector<WindowRow> windows;

  [[nodiscard]] const RunRecord& run(PaperRun i) const { return runs[i]; }
  /// The scenario of the cascade run (the paper's setup).
  [[nodiscard]] const Scenario& scenario() const { return runs[kPaperAstsmc].loaded.scenario; }
};

/// The numbers of `runs` (kPaperRunCount finished runs in PaperRun order).
[[nodiscard]] PaperStudy paper_study(std::vector<RunRecord> runs, const std::filesystem::path& out,
                                     const std::vector<std::string>& sets);

/// The nine runs into o.out/runs (created; InputError when it cannot be), on o.jobs threads,
/// one progress line per finished run on `log`, then their numbers.
[[nodiscard]] PaperStudy reproduce_paper(const ReproduceOptions& o, const LogFn& log);

}  // namespace quadtwist::study
