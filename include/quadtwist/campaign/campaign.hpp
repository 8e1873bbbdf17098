// quadtwist — Monte Carlo campaigns (docs/campaigns.md): the campaign file, the draws of each
// flight, the flight's scenario, and the statistics of the outcome. The runner on threads is
// study/campaign_run.hpp, the files report/campaign.hpp, MPI and resume app/campaign.cpp;
// everything here is deterministic and pure.
//
// Draws. Flight i's value of a varied key (element j of a vector key, j = 0 for a scalar)
// comes from Philox4x32-10 under the campaign seed with counter
//   (i mod 2³², ⌊i/2³²⌋, FNV-1a-32(path), j)
// — never from the thread, the process, the order of completion or the other keys.
// u = (r0 + 0.5)·2⁻³², n = Box–Muller of (r0, r1):
//   uniform [a, b]:      a + (b − a)·u
//   normal [μ, σ]:       μ + σ·n          (optional min/max clamp, for any distribution)
//   lognormal [μ, σ]:    exp(μ + σ·n)
//   choice [v0, …]:      v_⌊u·count⌋
//   scale: {dist}        the base scenario's value × the draw (per element)
// The flight's scenario `seed` is r0 + 2³²·r1 of counter (i lo, i hi, FNV-1a-32("seed"), 0).
// Every controller flies flight i with the same draws (common random numbers).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/io/schema.hpp"

namespace quadtwist::campaign {

enum class DistKind { kUniform, kNormal, kLognormal, kChoice };

struct Distribution {
  DistKind kind = DistKind::kUniform;
  double a = 0.0, b = 0.0;      ///< uniform [a, b]; normal/lognormal [μ, σ]
  std::vector<double> choices;  ///< choice
  std::optional<double> min, max;
  bool scale = false;  ///< multiplies the base value
};

/// One varied scenario key (or one element of a vector key: `path[j]`).
struct VaryKey {
  std::string path;               ///< as written, e.g. `vehicle.inertia` or `controller.beta1[2]`
  std::string base_path;          ///< the scenario key, e.g. `controller.beta1`
  int element = -1;               ///< j for `key[j]`, −1 for the whole key
  int size = 1;                   ///< values drawn: 1 for a scalar or one element, else the length
  std::vector<double> base;       ///< the base scenario's value(s); NaN for a null scalar
  std::vector<double> full_base;  ///< the whole base vector (for `key[j]`)
  bool is_vector = false;         ///< the scenario key holds a list
  Distribution dist;
};

/// One sweep of `sweep` (docs/campaigns.md#envelopes): one or more keys that all take each
/// value of the grid in turn, listed from the easiest to the hardest.
struct Sweep {
  std::string label;                        ///< the key, or the keys joined by `+`
  std::vector<VaryKey> keys;                ///< resolved like `vary` keys (no distribution)
  std::vector<std::vector<double>> values;  ///< per grid value: one number, or one per element
  bool scale = false;                       ///< values multiply each key's base value
};

/// A named success criterion: status ok and each metric ≤ its bound.
struct Criterion {
  std::string name;
  std::vector<std::pair<std::string, double>> bounds;
  /// Requirements that must hold too (`requirement: NAME` or `requirement: [A, B]`,
  /// docs/requirements.md): robustness ≥ 0 and the flight not diverged.
  std::vector<std::string> requirements;
};

struct Campaign {
  std::string file;         ///< the campaign file as given
  std::string base;         ///< preset name or scenario file
  std::string base_source;  ///< as error messages name it
  std::string base_text;    ///< the base scenario's own YAML text (sparse)
  /// What is applied to the base, in order: the file's `campaign.set` map
  /// (docs/campaigns.md#base-overrides) as `KEY=VALUE` lines, then the command line's --set.
  std::vector<std::string> sets;
  std::vector<std::string> file_sets;  ///< the `campaign.set` lines alone (the head of `sets`)
  /// Further --set per controller, after `sets` and before the draws (set by `tune` to fly
  /// tuned controllers on one campaign; empty from a campaign file).
  std::map<std::string, std::vector<std::string>> controller_sets;
  std::string base_resolved;  ///< to_yaml of the base with the sets
  double duration = 0.0;      ///< of the base scenario [s]
  std::int64_t flights = 0;
  std::uint64_t seed = 1;
  /// Names of the contenders, in file order: law names, or labels
  /// (docs/campaigns.md#contenders).
  std::vector<std::string> controllers;
  /// Labelled contenders (`{name: LABEL, set: {controller.KEY: VALUE}}`): LABEL → the --set
  /// lines it stands for (the label's own law-name overrides when it is a law name, then its
  /// `set`), applied after `sets` and before controller_sets, the draws and the sweep value.
  /// A contender without an entry is a law name, applied after everything else.
  std::map<std::string, std::vector<std::string>> contender_sets;
  std::vector<VaryKey> vary;                            ///< in file order
  std::vector<std::pair<std::string, double>> success;  ///< metric ≤ bound, and status ok
  std::vector<std::string> success_requirements;        ///< and these requirements hold
  /// The base's requirements (with the file's `requirements`), in order: each flight's
  /// robustness is recorded (flights.csv `rho_NAME`, docs/requirements.md#outputs).
  std::vector<std::string> requirements;
  /// Named criteria (`success: {NAME: {metric: bound}}`), empty for a single criterion; the
  /// first is also `success`.
  std::vector<Criterion> criteria;
  std::vector<Sweep> sweeps;  ///< in file order; empty: one point, the base itself
  double target = 0.9;        ///< a margin needs the Wilson lower end ≥ target
  /// A canonical JSON text of everything that decides the results (resume compares it).
  std::string manifest;
};

/// Reads and validates a campaign file (docs/campaigns.md). `sets` apply to the base scenario.
/// Every flight's scenario is validated too, before any flight starts. Throws InputError.
[[nodiscard]] Campaign load_campaign(const std::string& path, const std::vector<std::string>& sets);

/// The same from YAML text (`source` names it in errors).
[[nodiscard]] Campaign parse_campaign(const std::string& text, const std::string& source,
                                      const std::vector<std::string>& sets,
                                      bool validate_flights = true);

/// The drawn values of flight i: one per column of `drawn_columns`, and the flight's seed.
struct FlightDraw {
  std::int64_t flight = 0;
  int sweep = -1;        ///< index into Campaign::sweeps, −1 without sweeps
  int sweep_index = -1;  ///< index into that sweep's values
  std::uint64_t seed = 0;
  std::vector<double> values;
};
[[nodiscard]] FlightDraw draw_flight(const Campaign& c, std::int64_t i);

/// `key` for scalars and single elements, `key[0]`, `key[1]`, … for vectors.
[[nodiscard]] std::vector<std::string> drawn_columns(const Campaign& c);

/// Flight i's scenario flown by `controller` (a controller type name). Throws InputError
/// naming the flight and the key when a drawn value fails validation.
[[nodiscard]] Scenario flight_scenario(const Campaign& c, const FlightDraw& d,
                                       const std::string& controller);

/// A point of the sweeps: (sweep, value index), or (−1, −1) for a campaign without sweeps.
struct SweepPoint {
  int sweep = -1, index = -1;
};
/// Every point in order (sweep by sweep, value by value); {(−1, −1)} without sweeps. The work
/// of a campaign is (point, flight, controller), sorted in that order.
[[nodiscard]] std::vector<SweepPoint> sweep_points(const Campaign& c);
/// The --set lines that put the point's value on a flight's scenario (none at (−1, −1)).
[[nodiscard]] std::vector<std::string> sweep_sets(const Campaign& c, SweepPoint p);
/// The listed value as text: `0.02`, or `[1 2 3]` for a vector value.
[[nodiscard]] std::string sweep_value_text(const Sweep& s, int index);
/// Flight i at point p: the draws do not depend on the point (common random numbers).
[[nodiscard]] FlightDraw draw_flight(const Campaign& c, std::int64_t i, SweepPoint p);

/// Margin along a curve of (Wilson low, point estimate) per grid value: the last index k such
/// that at k and every index before it the Wilson low is ≥ target (−1: none), and the last
/// index whose point estimate is ≥ target (−1: none).
struct Margins {
  int margin = -1, point_margin = -1;
};
[[nodiscard]] Margins margins(const std::vector<double>& wilson_low,
                              const std::vector<double>& rate, double target) noexcept;

/// FNV-1a, 32 bits: the stream of a key path.
[[nodiscard]] std::uint32_t path_stream(const std::string& path) noexcept;

// Statistics --------------------------------------------------------------------------

/// 95 % Wilson score interval of `successes` out of `n` (z = 1.959963984540054).
struct Interval {
  double low = 0.0, high = 0.0;
};
[[nodiscard]] Interval wilson_interval(std::int64_t successes, std::int64_t n) noexcept;

/// Percentile p ∈ [0, 1] of sorted values, linear interpolation between order statistics
/// (h = (n − 1)·p). NaN when empty.
[[nodiscard]] double percentile_sorted(const std::vector<double>& sorted, double p) noexcept;

/// The closest of `candidates` to `word` by edit distance ("" when none is close); the
/// schema's (quadtwist/io/schema.hpp), which also suggests scenario keys (nearest_key).
using quadtwist::nearest;

}  // namespace quadtwist::campaign
