// quadtwist — a scenario's requirements over its run (docs/requirements.md): which signals a
// requirement may read, checking the key `requirements` when a scenario is read, and the
// recorder that the simulator attaches to a run so that every run — `run`, campaign flights,
// tuning, Python — has its requirements' robustness without writing the time series.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "quadtwist/requirements/formula.hpp"
#include "quadtwist/sim/simulator.hpp"

namespace quadtwist::requirements {

/// The signals of a run of `sc`: every column of its timeseries.csv (with the layers' that are
/// on; e_p = ‖e_p‖ and tilt_deg = acos(cos φ cos θ) in degrees among them) and e_x, e_y, e_z
/// (x − x_d, …).
struct SignalCatalog {
  std::vector<std::string> names;
  /// Empty for this run: s_* of pid, λ of a law without gains (their cells are empty).
  std::vector<bool> empty;
  /// Every column any scenario's timeseries.csv may have (for "a layer that is off").
  std::vector<std::string> all_names;
};
[[nodiscard]] SignalCatalog signal_catalog(const Scenario& sc);

/// Bad input in a requirement: the key `requirements.NAME` and the reason (with the formula
/// and a caret under the fault where there is one).
struct CheckFailure {
  std::string key;
  std::string reason;
};

/// Checks every requirement of `sc` (names, syntax, intervals, signals). Empty: all good.
[[nodiscard]] std::vector<CheckFailure> check_requirements(const Scenario& sc);

/// A run observer: forwards every sample to `next` (may be null) and records the signals the
/// scenario's requirements read, at every sample k = 0 … N−1.
class Recorder final : public RowSink {
 public:
  Recorder(const Scenario& sc, RowSink* next);
  ~Recorder() override;
  void on_row(std::int64_t k, double t, const Vec12& x, const ControlOutput& c) override;
  void on_sample(std::int64_t k, double t, const Vec12& x, const ControlOutput& c,
                 const LayerRow& layers) override;
  /// Each requirement's robustness and verdict over the run `r` this recorder observed.
  [[nodiscard]] std::vector<RequirementResult> results(const RunResult& r) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RowSink* next_;
};

/// The derived signals of one sample: e_x, e_y, e_z, e_p, tilt_deg; timeseries.csv writes the
/// last two (docs/requirements.md#signals).
void derived_signals(const Vec12& x, const ControlOutput& c, double (&out)[5]) noexcept;

}  // namespace quadtwist::requirements
