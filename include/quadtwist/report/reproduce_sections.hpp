// quadtwist — the writers of `reproduce` sections 7, 8 and 9 (README.md, docs/architecture.md):
// the realistic world (docs/realistic-world.md), tuned against tuned (docs/tuning.md) and which
// law survives (docs/campaigns.md#which-law-survives). Each section's runs are study/'s
// (study/reproduce_realistic.hpp, study/reproduce_tuned.hpp, study/reproduce_survival.hpp); here
// their files and figures are written, and the Markdown of report.md and the console lines are
// made from that data. A missing gnuplot is one warning line on `log` (when not null), never a
// lost result.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "quadtwist/plot/plot.hpp"
#include "quadtwist/report/falsify.hpp"
#include "quadtwist/study/reproduce_realistic.hpp"
#include "quadtwist/study/reproduce_survival.hpp"
#include "quadtwist/study/reproduce_tuned.hpp"
#include "quadtwist/study/reproduce_worst.hpp"

namespace quadtwist::report {

/// A section of report.md and its plain lines for the console.
struct SectionText {
  std::string markdown;
  std::vector<std::string> console;
};

// ---- Section 7, the realistic world ----

/// The figures of section 7 that the Markdown shows.
struct RealisticFigures {
  bool plots = false;                        ///< drawing was asked for (false: `--no-plots`)
  std::vector<std::string> wind, realistic;  ///< comparison figure stems (figures/STEM.png)
  bool dead_band_drawn = false;              ///< the dead band's run figures were drawn
  /// The dead band's figures on paper-realistic that exist, relative to the output folder.
  std::vector<std::string> dead_band;
};

/// Draws every controller's comparison on paper-wind and on paper-realistic into
/// out/figures/{wind,realistic}_*, and the dead band's run figures on both presets (on up to
/// `jobs` threads). Returns what was drawn (`plots` true). Not called with `--no-plots`: a
/// default RealisticFigures says the figures were not drawn. Runs that kept their series are
/// drawn from memory; `options` says whether the SVGs and the figures' data files are kept.
[[nodiscard]] RealisticFigures realistic_figures(const study::RealisticRuns& runs,
                                                 const std::filesystem::path& out, int jobs,
                                                 std::ostream* log,
                                                 const PlotOptions& options = {});

/// Section 7 of report.md: the tables of both presets, the one-layer-at-a-time tables, what
/// the runs say per controller (and its console line), the figures.
[[nodiscard]] SectionText realistic_text(const study::RealisticRuns& runs,
                                         const RealisticFigures& figures);

// ---- Section 8, tuned against tuned ----

/// Writes out/tuned/CONTROLLER/ (tuned.yaml, history.csv, summary.json, report.md, the
/// comparisons, no figures) for every tuned controller and the comparison of all of them in
/// out/tuned/ (figures when `plots`); nothing when none was tuned. Returns the validation
/// figures (cdf_steady_rmse, box_steady_rmse) that exist, relative to `out`.
[[nodiscard]] std::vector<std::string> write_tuned_section(const study::TunedRuns& runs,
                                                           const std::filesystem::path& out,
                                                           bool plots, int jobs, std::ostream* log);

/// Section 8 of report.md from its data; `figures` as write_tuned_section returns them (shown
/// only when `plots`).
[[nodiscard]] SectionText tuned_text(const study::TunedSectionData& d,
                                     const std::vector<std::string>& figures, bool plots);

// ---- Section 9, which law survives ----

/// Writes the campaign into out/survival (flights.csv, envelope.csv, summary.json, report.md,
/// worst/, figures/ when `plots`) and each tuned contender into out/survival/tuned/CONTENDER/
/// (no figures); nothing when skipped. Returns, when `plots`, for each sweep s whether
/// survival/figures/envelope_success_s.png exists (empty otherwise).
[[nodiscard]] std::vector<bool> write_survival_section(const study::SurvivalRuns& runs,
                                                       const std::filesystem::path& out, bool plots,
                                                       int jobs, std::ostream* log,
                                                       const std::string& folder = "survival");

/// The name of a sweep in the section's tables (the key when it is none of the study's; a
/// two-sided question, two sweeps of one key, says which way each goes).
[[nodiscard]] std::string survival_axis_name(const study::SurvivalTable& t, std::size_t sweep);

/// The margin table of a study's section: per contender and sweep `T margin (point margin) · F
/// margin (point margin)`, the widest in bold, and the base point's median steady RMSE and
/// chattering of u2.
[[nodiscard]] std::string survival_margin_table(const study::SurvivalSectionData& d);

/// The verdict bullets shared by the studies: the widest margin per axis, and whether an
/// adaptive law beats every fixed-gain law on every axis.
[[nodiscard]] std::string survival_widest_lines(const study::SurvivalSectionData& d);

/// Section 9.2 of report.md, which law survives on a Crazyflie (study/reproduce_crazyflie.hpp):
/// its files in out/crazyflie; `envelopes` as write_survival_section returns them.
[[nodiscard]] SectionText crazyflie_text(const study::SurvivalSectionData& d,
                                         const std::vector<bool>& envelopes, bool plots);

/// Section 9 of report.md from its data; `envelopes` as write_survival_section returns them
/// (shown only when `plots`).
[[nodiscard]] SectionText survival_text(const study::SurvivalSectionData& d,
                                        const std::vector<bool>& envelopes, bool plots);

// ---- Section 10, the worst world for each law ----

/// Writes each searched contender's falsification into out/worst-world/CONTENDER/ (the files
/// of `quadtwist falsify`, report/falsify.hpp; the worst flight's series thinned and its
/// figures as `options` say); nothing when skipped.
void write_worst_section(const study::WorstRuns& runs, const std::filesystem::path& out, bool plots,
                         std::ostream* log, const FalsifyOutputOptions& options = {});

/// Section 10 of report.md: per contender its box, ρ at the base point and with each axis
/// alone at its margin, what the search found, and the verdict.
[[nodiscard]] SectionText worst_text(const study::WorstRuns& runs);

}  // namespace quadtwist::report
