// quadtwist — claim 6 of `reproduce`, "robust to disturbances and model uncertainty", tested by
// a Monte Carlo campaign of paper-realistic (docs/campaigns.md,
// docs/metrics.md#how-reproduce-reads-the-papers-claims): mass and inertia ±20 %, the real drag,
// the turbulence intensity and the start position drawn per flight, every controller on the same
// draws (the paper's law and the dead band are two campaigns with one seed and one `vary`, so their
// draws are identical too). The campaign's files and the Markdown are written by
// report/reproduce_paper.hpp.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"
#include "quadtwist/study/reproduce_options.hpp"
#include "quadtwist/study/stats.hpp"

namespace quadtwist::study {

/// The claim holds when the paper's law succeeds on at least this share of the flights with
/// 95 % confidence (Wilson lower end ≥ it), does not hold when even the upper end is below.
inline constexpr double kClaim6Required = 0.9;

enum class Claim6Verdict { kHolds, kDoesNotHold, kInconclusive };

/// "holds" | "does not hold" | "inconclusive".
[[nodiscard]] std::string_view to_string(Claim6Verdict v) noexcept;

/// The verdict on one controller's flights (its Wilson interval against kClaim6Required).
[[nodiscard]] Claim6Verdict claim6_verdict(const FlightStats& s) noexcept;

/// The realistic uncertainty: the `vary` block of campaigns/realistic.yaml (mass and inertia
/// ±20 %, drag, turbulence intensity, start position; the file is compiled in), as YAML lines
/// with `vary:` indented by `indent` spaces and its keys by two more, comments dropped. Claim 6
/// and section 8 draw it, so the file and the report cannot drift.
[[nodiscard]] std::string realistic_uncertainty_yaml(int indent);

/// The campaign file of claim 6: `flights` of paper-realistic, seed 2026, the controllers
/// (comma separated), the draws (realistic_uncertainty_yaml) and the success criterion.
[[nodiscard]] std::string claim6_campaign_text(std::int64_t flights,
                                               const std::string& controllers);

struct Claim6Study {
  std::int64_t flights = 0;  ///< per controller
  /// The paper's law (adaptation: paper, μ = 0) alone, and the dead band with the baselines.
  campaign::Campaign law, others;
  std::vector<campaign::FlightRecord> law_records, others_records;  ///< sorted
  /// The paper's law first ("astsmc, the paper's law"), then the others' controllers in order
  /// (astsmc as "astsmc, dead band").
  std::vector<FlightStats> stats;
  Claim6Verdict verdict = Claim6Verdict::kInconclusive;            ///< the paper's law
  Claim6Verdict dead_band_verdict = Claim6Verdict::kInconclusive;  ///< the same rule, the fix
};

/// The statistics and verdicts of two finished campaigns (law, others).
[[nodiscard]] Claim6Study claim6_study(campaign::Campaign law,
                                       std::vector<campaign::FlightRecord> law_records,
                                       campaign::Campaign others,
                                       std::vector<campaign::FlightRecord> others_records);

/// Flies both campaigns (o.flights each, o.sets applied, on o.jobs threads) in memory; one
/// line on `log` before.
[[nodiscard]] Claim6Study reproduce_claim6(const ReproduceOptions& o, const LogFn& log);

}  // namespace quadtwist::study
