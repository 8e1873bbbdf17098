// quadtwist — "which law survives" (docs/campaigns.md#which-law-survives): the margins of a
// campaign with sweeps and named criteria, per contender, and the plain verdicts read off
// them. Pure: tallies of records in, tables and verdicts out; no I/O.
//
// Margins (docs/campaigns.md#envelopes): along a sweep's list of values, the margin is the
// last index k such that at k and at every value before it the Wilson 95 % lower end of the
// success rate is ≥ target (−1: none); the point margin is the last index whose point
// estimate is ≥ target (−1: none).
//
// Verdicts:
// - widest on an axis: the contenders whose (margin, point margin) is the greatest, compared
//   lexicographically (margins first; the point margin breaks ties);
// - a contender beats another on an axis when its (margin, point margin) is strictly greater;
//   "an adaptive law beats every fixed-gain law on every axis" needs that on every sweep
//   against every fixed-gain contender;
// - claim 6, relative (the `flies` criterion): law L is more robust than smc on an axis when
//   margin(L) ≥ margin(smc) (none reaches nowhere) and L's success rate at smc's margin is
//   not lower — lower only when the Wilson intervals do not overlap (high(L) < low(smc)).
//   When smc's margin is none the rates are compared at the first value (two nones: that
//   comparison alone decides);
// - claim 6, absolute: at the base point, Wilson low ≥ 0.9 holds, Wilson high < 0.9 does not
//   hold, otherwise inconclusive.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"

namespace quadtwist::study {

/// One contender's curve along one sweep under one criterion.
struct SurvivalCurve {
  std::vector<std::int64_t> flights, successes;  ///< per value of the sweep
  std::vector<double> rate, low, high;           ///< point estimate and 95 % Wilson interval
  campaign::Margins m;
};

/// The curve of tallies (flights, successes per value) against `target`.
[[nodiscard]] SurvivalCurve survival_curve(const std::vector<std::int64_t>& flights,
                                           const std::vector<std::int64_t>& successes,
                                           double target);

struct SurvivalTable {
  std::vector<std::string> contenders;           ///< in the campaign's order
  std::vector<bool> adaptive;                    ///< per contender: an adaptive (astsmc) law
  std::vector<std::string> criteria;             ///< the campaign's named criteria, in order
  std::vector<std::string> sweeps;               ///< sweep labels, in order
  std::vector<std::vector<std::string>> values;  ///< per sweep: each value as text
  double target = 0.9;
  /// curves[criterion][sweep][contender]
  std::vector<std::vector<std::vector<SurvivalCurve>>> curves;
  [[nodiscard]] const SurvivalCurve& at(std::size_t criterion, std::size_t sweep,
                                        std::size_t contender) const {
    return curves[criterion][sweep][contender];
  }
  /// Index of a criterion or contender by name (size() when absent).
  [[nodiscard]] std::size_t criterion(const std::string& name) const;
  [[nodiscard]] std::size_t contender(const std::string& name) const;
};

/// Tallies the records of a campaign with sweeps (and named criteria, or the one criterion
/// `success`). `adaptive[i]` says whether contender i is an adaptive law.
[[nodiscard]] SurvivalTable survival_table(const campaign::Campaign& c,
                                           const std::vector<campaign::FlightRecord>& records,
                                           const std::vector<bool>& adaptive);

/// The contenders with the widest (margin, point margin) on a sweep under a criterion.
[[nodiscard]] std::vector<std::size_t> widest(const SurvivalTable& t, std::size_t criterion,
                                              std::size_t sweep);

/// (margin, point margin) of a strictly greater than b's.
[[nodiscard]] bool beats(const SurvivalCurve& a, const SurvivalCurve& b) noexcept;

/// The adaptive contenders that beat every fixed-gain contender on every sweep under the
/// criterion (empty when none; also empty when there is no fixed-gain contender).
[[nodiscard]] std::vector<std::size_t> adaptive_winners(const SurvivalTable& t,
                                                        std::size_t criterion);

/// Claim 6, relative: `law` is more robust than `smc` on this axis (see the header).
[[nodiscard]] bool more_robust_than(const SurvivalCurve& law, const SurvivalCurve& smc) noexcept;

/// Claim 6, absolute: "holds" | "does not hold" | "inconclusive" for `successes` of
/// `flights` against the required rate (Wilson 95 %).
[[nodiscard]] std::string absolute_verdict(std::int64_t successes, std::int64_t flights,
                                           double required = 0.9);

/// The sweep value at an index as text, `none` for −1.
[[nodiscard]] std::string margin_text(const SurvivalTable& t, std::size_t sweep, int index);

}  // namespace quadtwist::study
