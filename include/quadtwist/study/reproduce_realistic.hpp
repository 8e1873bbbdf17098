// quadtwist — `reproduce`, section 7: the realistic world (docs/realistic-world.md#wind,
// docs/realistic-world.md#rotors-and-motors, docs/realistic-world.md#sensors,
// docs/scenario-reference.md#presets). Every controller flies `paper-wind` and
// `paper-realistic`; then, to say *why* a controller fails (measured, not guessed), each layer is
// removed from paper-realistic one at a time, and added alone to the ideal paper-deadband world.
// The runs and their outcomes as data; the Markdown and the figures are
// report/reproduce_realistic.hpp's.
#pragma once

#include <string>
#include <vector>

#include "quadtwist/study/compare.hpp"
#include "quadtwist/study/reproduce_options.hpp"

namespace quadtwist::study {

/// One controller of the section: its folder name, its label in the tables, its --set lines.
struct RealisticController {
  std::string key, label;
  std::vector<std::string> sets;
};

/// One ablation: a layer removed from paper-realistic, or added alone to paper-deadband.
struct RealisticVariant {
  std::string key, label, preset;
  std::vector<std::string> sets;
};

/// The paper's law, the dead band, stsmc, smc, pid.
[[nodiscard]] const std::vector<RealisticController>& realistic_controllers();
/// One layer removed from paper-realistic; the first removes nothing.
[[nodiscard]] const std::vector<RealisticVariant>& realistic_removals();
/// One layer added alone to the ideal paper-deadband world; the first adds nothing.
[[nodiscard]] const std::vector<RealisticVariant>& realistic_additions();

enum class RealisticOutcome { kTracks, kLoses, kDiverges };

// Tracking as the campaign criterion reads it: ok, steady ‖e_p‖ RMSE ≤ 5 cm, tilt ≤ 60°.
inline constexpr double kRealisticRmseBound = 0.05;
inline constexpr double kRealisticTiltBound = 60.0;

/// What a run did: tracks (ok, steady ‖e_p‖ RMSE ≤ 5 cm, tilt ≤ 60°), loses tracking, or
/// diverges.
[[nodiscard]] RealisticOutcome realistic_outcome(const RunRecord& r);

/// The section's runs, finished. With c = controllers.size():
/// main[p·c + i] is controller i on preset p (0: paper-wind, 1: paper-realistic, with time
/// series); removed[v·c + i] and added[v·c + i] controller i on variant v (summaries only).
struct RealisticRuns {
  std::vector<RealisticController> controllers;
  std::vector<RealisticVariant> removals, additions;
  std::vector<RunRecord> main, removed, added;
};

/// The records of the section (not yet run): runs into o.out/runs/{paper-wind,paper-realistic,
/// realistic-without/VARIANT,ideal-plus/VARIANT}/CONTROLLER, with o.sets before each variant's
/// and controller's own --set lines.
[[nodiscard]] RealisticRuns realistic_plan(const ReproduceOptions& o);

/// Plans and flies the section on o.jobs threads; one line on `log` per finished run.
[[nodiscard]] RealisticRuns run_realistic(const ReproduceOptions& o, const LogFn& log);

}  // namespace quadtwist::study
