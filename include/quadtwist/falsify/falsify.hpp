// quadtwist — falsification (docs/falsify.md): the falsification file, the box of searched
// values, one evaluation (a deterministic run of the base scenario with the searched values
// set), and the searches that minimize a requirement's robustness over the box. The files are
// report/falsify.hpp; progress, --jobs and --resume app/falsify.cpp.
//
// The box. Searched value i takes x_i ∈ [lo_i, hi_i]; the searches work on y ∈ [0, 1]^d,
//   x_i = lo_i + y_i·(hi_i − lo_i),
// then a key that must be a whole number of samples (a sensor delay) is rounded to the nearest
// multiple of Ts, x_i = round(x_i/Ts)·Ts: the rounded value is what is flown and recorded.
// A searched value sets every key listed for it (`{keys: [...], range: [lo, hi]}`).
//
// The objective of an evaluation is f = clamp(ρ, −P, P), P = 10⁶ (docs/tuning.md's penalty),
// ρ the robustness of the minimized requirement (docs/requirements.md); a NaN ρ, or a point
// whose scenario fails validation, gets f = P. A falsification is ρ < 0 (a diverged run has
// ρ = −∞).
//
// Run r (1 … runs) of a controller draws from the counter-based stream of seed
// s_r = optimizer.seed + r − 1 (Philox4x32-10, docs/realistic-world.md#random-numbers):
// uniform u(e, j, tag) = (r0 + 0.5)·2⁻³² of counter (e, j, tag, 0) —
//   random:  y_e = (u(e, j, 1))_j, e = 0, 1, …
//   lhs:     n = max_evaluations points; per dimension j a permutation π_j of 0 … n − 1
//            (the order of the keys r0 of counter (e, j, 2, 0), ties by e);
//            y_e,j = (π_j(e) + u(e, j, 3))/n
//   local (bobyqa, neldermead, cobyla, sbplx): NLopt from the centre y = ½, initial step
//            0.25, converged at |Δy| < 1e-4; restarted from y = (u(k, j, 4))_j, k = 1, 2, …
//            until the budget ends
//   global (crs2, isres, esch, direct_l): NLopt with nlopt::srand(s_r + 7919·k) for its
//            k-th start (k = 0 first), restarted while budget remains
//   auto:    a Latin hypercube of n₀ = max(min(B, 2d + 2), ⌈B/4⌉) points (B the budget,
//            the design of `lhs` with n = n₀), then sbplx (initial step 0.1, |Δy| < 1e-4)
//            from the design's points in increasing f (ties by evaluation), then from
//            uniform points (tag 4), until the budget ends.
// Evaluations are numbered from 1 in the order the algorithm proposes them; the points of a
// design (random, lhs, auto's design) are evaluated in parallel, an NLopt search one point
// at a time, and every output is the same whatever the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::falsify {

/// The penalty scale P (the objective is clamped to [−P, P]).
inline constexpr double kPenalty = tune::kPenalty;

/// One searched value: one number in [lower, upper] set into every target key.
struct SearchValue {
  std::string name;                      ///< as written in `search` (the key, or the entry's name)
  std::vector<tune::Parameter> targets;  ///< the keys (or vector elements) it sets
  double lower = 0.0, upper = 1.0;
  bool whole_samples = false;  ///< a multiple of Ts (rounded to the nearest)
  /// An element of the searched wind profile (`wind.profile: {times, low, high}`,
  /// docs/falsify.md#an-input-signal): knot i, component j; −1 otherwise (then targets is used).
  int knot = -1, component = -1;
};

struct Problem {
  std::string file;  ///< the falsification file as given
  /// The base: its text holds the file's requirements; sets are the file's `set` then --set;
  /// labelled contenders' lines (the tuning's objective and flight sets are unused).
  tune::Tuning base;
  std::vector<std::string> controllers;        ///< law names or labels, in file order
  std::vector<std::string> requirement_names;  ///< every requirement of the base, in order
  std::string requirement;                     ///< the minimized one
  std::string formula;                         ///< its formula
  std::size_t requirement_index = 0;           ///< into requirement_names
  std::vector<SearchValue> search;             ///< in file order
  std::vector<double> profile_times;           ///< the searched wind profile's knots (or none)
  std::string algorithm = "auto";
  std::int64_t max_evaluations = 200;
  std::uint64_t seed = 1;
  std::int64_t runs = 1;
  bool stop_first = true;    ///< `stop: first` (else `worst`: the whole budget)
  double sample_time = 0.0;  ///< of the base [s]
  /// Canonical JSON of everything that decides the results (--resume compares it).
  std::string manifest;
};

/// The algorithm names (`auto` first).
[[nodiscard]] const std::vector<std::string>& algorithm_names();

/// Reads and validates a falsification file (docs/falsify.md). Throws InputError naming the
/// file, the key and the reason.
[[nodiscard]] Problem parse_problem(const std::string& text, const std::string& source,
                                    const std::vector<std::string>& sets);
[[nodiscard]] Problem load_problem(const std::string& path, const std::vector<std::string>& sets);

/// The searched values as flown for a point y ∈ [0, 1]^d (rounded where whole samples).
[[nodiscard]] std::vector<double> flown_values(const Problem& p, const std::vector<double>& y);

/// The scenario of controller `c` (index into p.controllers) at searched values x (as
/// flown). Throws InputError when the values fail the scenario's validation.
[[nodiscard]] Scenario point_scenario(const Problem& p, std::size_t c,
                                      const std::vector<double>& x);

enum class Status { kOk, kDiverged, kInvalid };
[[nodiscard]] const char* to_string(Status s) noexcept;

/// One evaluation of a run.
struct Evaluation {
  std::int64_t number = 0;     ///< 1, 2, … in the order proposed
  std::vector<double> values;  ///< the searched values as flown
  std::vector<double> rho;     ///< per requirement (p.requirement_names); NaN when invalid
  Status status = Status::kOk;
  std::string reason;  ///< kInvalid: the validation failure
  /// clamp(ρ, −P, P) of the minimized requirement; P for NaN or an invalid point.
  [[nodiscard]] double objective(std::size_t requirement) const noexcept;
};

/// Flies controller c at values x (as flown) and records every requirement's robustness.
[[nodiscard]] Evaluation evaluate(const Problem& p, std::size_t c, const std::vector<double>& x);

/// One search: a controller's run r.
struct RunRecord {
  std::size_t controller = 0;
  std::int64_t run = 1;
  std::vector<Evaluation>
      evaluations;       ///< in order; ends at the first falsification with stop first
  std::size_t best = 0;  ///< the first minimum of the objective
  /// The number of the first evaluation with ρ < 0, if any.
  [[nodiscard]] std::optional<std::int64_t> first_falsification(std::size_t requirement) const;
};

/// Runs search `run` of controller c. `parallel(n, task)` evaluates the n points of a design
/// (it may run them in any order or at once); `on_eval(done)` after each evaluation kept.
using Parallel = std::function<void(std::size_t n, const std::function<void(std::size_t)>& task)>;
[[nodiscard]] RunRecord search(const Problem& p, std::size_t c, std::int64_t run,
                               const Parallel& parallel,
                               const std::function<void(std::size_t)>& on_eval = {});

/// Every (controller, run) pair of p on `jobs` threads (0 = every core): the pairs at once, the
/// points of a design in parallel within a pair. Pairs already in `done` (from --resume) are
/// kept as they are. `on_run` is called, one call at a time, as each pair ends; `on_eval` after
/// every evaluation (any thread). Returns every pair in (controller, run) order: the same
/// whatever `jobs`.
[[nodiscard]] std::vector<RunRecord> run_all(
    const Problem& p, int jobs, std::vector<RunRecord> done = {},
    const std::function<void(const RunRecord&)>& on_run = {},
    const std::function<void()>& on_eval = {});

/// The unit points of the designs (exposed for tests): point e of `random` and of a Latin
/// hypercube of n points, under stream seed s.
[[nodiscard]] std::vector<double> random_point(std::uint64_t s, std::int64_t e, std::size_t d);
[[nodiscard]] std::vector<std::vector<double>> latin_hypercube(std::uint64_t s, std::int64_t n,
                                                               std::size_t d);

/// The `auto` design size n₀ for budget B and d searched values.
[[nodiscard]] std::int64_t auto_design_size(std::int64_t budget, std::size_t d) noexcept;

}  // namespace quadtwist::falsify
