// quadtwist — tuning (docs/tuning.md): the tuning file, the mapping from the optimizer's variables
// to scenario keys, the objective over a fixed set of flights, and the NLopt driver. The
// tuning driver (one controller's optimization and the comparisons after it) is
// study/tuning.hpp, the files report/tuning.hpp, progress and Ctrl-C app/tune.cpp; everything
// here is
// deterministic: the same file and optimizer seed give the same evaluations, bit for bit,
// whatever the executor's thread count.
//
// Parameters. Parameter k is a scenario key (`controller.mu`), one element of a vector key
// (`controller.beta1[2]`) or a slice (`controller.beta1[0:3]`: elements 0, 1, 2, end
// exclusive, all set to one shared value), with bounds [lo, hi], lo < hi. The optimizer
// works on y ∈ [0, 1]ⁿ:
//   linear:  x = lo + y·(hi − lo)
//   log:     x = lo·(hi/lo)^y            (lo > 0; equal steps in y are equal ratios in x)
//
// Objective of one flight f (docs/tuning.md metric names, +∞ when the run diverged):
//   J_f = m₀ + Σᵢ wᵢ·mᵢ                   when the run is ok and J_f is finite,
//         capped at P = 10⁶ (a flight that is not diverged never scores worse than one that is);
//   J_f = P·(1 + (T − t_d)/T)            when it diverged at t_d of a T-second run
//                                         (earlier divergence → larger, at most 2P);
//   J_f = 2P                              when the flight cannot run (its scenario fails
//                                         validation) or J_f would be NaN.
// The evaluation's objective aggregates J_f over the evaluation set in flight order:
//   mean = Σ J_f / N,  p95 = percentile 0.95 (linear, h = (N − 1)·0.95),  max = max_f J_f.
// It is always finite: NLopt never sees NaN or ∞.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist::tune {

/// The penalty scale P of the header comment.
inline constexpr double kPenalty = 1e6;

/// One tuned parameter: a scenario key, an element or a slice of a vector key.
struct Parameter {
  std::string path;        ///< as written: `controller.beta1[0:3]`
  std::string key;         ///< the scenario key: `controller.beta1`
  int begin = -1;          ///< first element, −1 for a scalar key
  int end = -1;            ///< one past the last element (end exclusive)
  bool is_vector = false;  ///< the scenario key holds a list
  double lower = 0.0, upper = 1.0;
  bool log = false;               ///< optimize in log space
  double base = 0.0;              ///< the base scenario's value (element `begin`); NaN when null
  std::vector<double> full_base;  ///< the whole base vector (vector keys)
};

/// x from y ∈ [0, 1] (see the header comment) and back.
[[nodiscard]] double to_value(const Parameter& p, double y) noexcept;
[[nodiscard]] double to_unit(const Parameter& p, double x) noexcept;

enum class Aggregate { kMean, kP95, kMax };
[[nodiscard]] const char* to_string(Aggregate a) noexcept;
/// Aggregate of values in flight order (N ≥ 1).
[[nodiscard]] double aggregate(Aggregate a, const std::vector<double>& v);

struct Objective {
  std::string metric;                                ///< m₀ (`rho_NAME` when maximizing ρ)
  std::vector<std::pair<std::string, double>> plus;  ///< (mᵢ, wᵢ)
  /// `{maximize: rho_NAME}` (docs/requirements.md#outputs) sets metric to `rho_NAME`: NAME
  /// here; J_f = clamp(−ρ, −P, P), and P for a diverged flight or a NaN ρ. Empty: the metric
  /// objective (no metric name starts with `rho_`).
  [[nodiscard]] std::string requirement() const {
    return metric.starts_with("rho_") ? metric.substr(4) : std::string();
  }
  /// m₀ then each mᵢ: the parts recorded in history.csv.
  [[nodiscard]] std::vector<std::string> part_names() const;
};

/// A fixed set of flights: the base scenario alone (`nominal`) or the flights of a campaign
/// (docs/campaigns.md draws: every evaluation flies the identical flights).
struct FlightSet {
  bool nominal = true;
  campaign::Campaign campaign;  ///< when not nominal: flights, seed, vary (controllers unused)
  [[nodiscard]] std::int64_t size() const noexcept { return nominal ? 1 : campaign.flights; }
};

struct Optimizer {
  std::string algorithm = "bobyqa";  ///< bobyqa | neldermead | cobyla | sbplx | crs2 | isres
  std::int64_t max_evaluations = 100;
  std::uint64_t seed = 1;  ///< nlopt::srand before each optimization
};

/// The algorithm names, and whether a name is global.
[[nodiscard]] const std::vector<std::string>& algorithm_names();
[[nodiscard]] bool is_global(const std::string& algorithm);

/// What one controller tunes.
struct ControllerTuning {
  std::string controller;             ///< astsmc | stsmc | smc | pid
  std::vector<Parameter> parameters;  ///< in file order
  std::string parameters_from;  ///< "tune.parameters", "tune.parameters_for.pid" or "built-in"
};

struct Tuning {
  std::string file;         ///< as given
  std::string base;         ///< preset name or scenario file as written
  std::string base_source;  ///< as errors name it
  std::string base_text;    ///< the base scenario's own YAML text
  /// Applied to the base, in order: the file's `tune.set` lines
  /// (docs/campaigns.md#base-overrides), then the command line's --set.
  std::vector<std::string> sets;
  std::vector<std::string> file_sets;  ///< the `tune.set` lines alone
  std::string controller;              ///< the file's controller (a law name or a label)
  /// The base's requirements (with the file's `requirements`), in order.
  std::vector<std::string> requirements;
  /// Labelled contenders of the file (`tune.controller` or `tune.controllers` entries
  /// `{name: LABEL, set: {...}}`, docs/tuning.md#contenders): LABEL → the --set lines it
  /// stands for, applied after `sets` and before the tuned values.
  std::map<std::string, std::vector<std::string>> contender_sets;
  std::vector<std::string> file_controllers;  ///< `tune.controllers`, in file order
  std::vector<ControllerTuning> tunings;  ///< the file's controller first, then the others asked
  Objective objective;
  Aggregate aggregate_by = Aggregate::kMean;
  FlightSet evaluation, validation;
  Optimizer optimizer;
};

/// Reads and validates a tuning file (docs/tuning.md). `sets` apply to the base scenario;
/// `controllers` (may be empty: the file's controller) are the controllers to tune. Throws
/// InputError naming the file, the key and the reason.
[[nodiscard]] Tuning parse_tuning(const std::string& text, const std::string& source,
                                  const std::vector<std::string>& sets,
                                  const std::vector<std::string>& controllers = {});
[[nodiscard]] Tuning load_tuning(const std::string& path, const std::vector<std::string>& sets,
                                 const std::vector<std::string>& controllers = {});

/// The built-in parameters of a controller type (docs/tuning.md), as `path: [lo, hi]` with
/// log scale: surface and switching gains on x, y, z for astsmc, stsmc and smc; kp, ki, kd
/// on x, y, z for pid.
[[nodiscard]] std::vector<std::pair<std::string, std::pair<double, double>>> default_parameters(
    const std::string& controller);
/// The same for an astsmc adaptation (docs/tuning.md#built-in-parameters): dual_layer tunes
/// alpha, margin, r0, gamma (x, y, z shared) and tau; barrier width, l_floor, k_reach (x, y, z
/// shared); paper and shtessel the astsmc set.
[[nodiscard]] std::vector<std::pair<std::string, std::pair<double, double>>> default_parameters(
    const std::string& controller, const std::string& adaptation);

/// The --set lines controller `name` (a law name or a label of t) stands for.
[[nodiscard]] std::vector<std::string> contender_overrides(const Tuning& t,
                                                           const std::string& name);

/// The `--set` overrides that put values x (one per parameter) into the scenario; a vector
/// key is set whole (its other elements keep the base value). Values print round-trip exact.
[[nodiscard]] std::vector<std::string> parameter_sets(const Tuning& t, const ControllerTuning& ct,
                                                      const std::vector<double>& x);

/// The base values of the parameters (a null base value: the middle of the range in y).
[[nodiscard]] std::vector<double> base_values(const ControllerTuning& ct);

/// The base scenario with values x for controller ct (the scenario tuned.yaml holds).
[[nodiscard]] Scenario tuned_scenario(const Tuning& t, const ControllerTuning& ct,
                                      const std::vector<double>& x);

/// Flight i of a set with values x (throws InputError when the values fail validation).
[[nodiscard]] Scenario flight_scenario(const Tuning& t, const FlightSet& set,
                                       const ControllerTuning& ct, const std::vector<double>& x,
                                       std::int64_t i);

/// One flight's outcome.
struct FlightOutcome {
  bool ok = false;            ///< ran to the end
  bool failed = false;        ///< could not run (validation)
  double diverged_at = 0.0;   ///< [s]
  double value = 0.0;         ///< J_f, penalized, finite
  std::vector<double> parts;  ///< raw metrics of the objective's parts (+∞ when diverged)
};

/// J_f of a finished run (the header's formula).
[[nodiscard]] FlightOutcome score(const Objective& o, const RunResult& r, double duration);
/// The same from a run's status and the values of the objective's parts (part_names order).
[[nodiscard]] FlightOutcome score(const Objective& o, bool ok, double diverged_at, double duration,
                                  std::vector<double> parts);

/// One objective value.
struct Evaluation {
  double objective = 0.0;  ///< aggregate of J_f, finite
  std::vector<double>
      parts;  ///< per part: the aggregate over the flights that ran ok (NaN if none)
  std::int64_t diverged = 0, failed = 0;
  std::vector<FlightOutcome> flights;  ///< in flight order
};

/// Runs `n` independent tasks: task(i) for i = 0 … n − 1, in any order or in parallel.
using Executor = std::function<void(std::size_t n, const std::function<void(std::size_t)>& task)>;
/// Runs them one after the other.
[[nodiscard]] Executor sequential();

/// Evaluates values x on a flight set; flights run on `ex`, results reduce in flight order.
[[nodiscard]] Evaluation evaluate(const Tuning& t, const FlightSet& set, const ControllerTuning& ct,
                                  const std::vector<double>& x, const Executor& ex);

/// The record of an optimization: every evaluation in the order NLopt asked for it.
struct OptimizationResult {
  std::vector<std::vector<double>> x;  ///< values (not y)
  std::vector<double> f;
  std::size_t best = 0;      ///< index of the lowest f (first on ties)
  bool stopped = false;      ///< `stop` returned true
  std::string nlopt_status;  ///< NLopt's result code, as text
};

/// Minimizes f over the parameters' box with the optimizer's algorithm, starting from x0
/// (clamped into the box), at most max_evaluations calls of f. `stop` is asked before each
/// evaluation; when it returns true the optimization ends (the record is kept). `on_eval` is
/// called after each evaluation with its index.
[[nodiscard]] OptimizationResult minimize(
    const std::vector<Parameter>& params, const std::vector<double>& x0, const Optimizer& opt,
    const std::function<double(const std::vector<double>& x)>& f,
    const std::function<bool()>& stop = {}, const std::function<void(std::size_t)>& on_eval = {});

}  // namespace quadtwist::tune
