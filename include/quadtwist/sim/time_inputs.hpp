// quadtwist — the inputs of a run that depend on t only, tabulated
// (docs/performance.md#time-inputs): the reference at every sample t_k = k·Ts
// (docs/scenario-reference.md#trajectories) and the disturbance at every RK4 stage time t_j, t_j +
// h/2, t_j + h of every substep j (docs/model.md#disturbances). Many flights of a campaign or a
// tuning run share them (their draws vary the vehicle, the law and the start, not the reference or
// the disturbance): the sample loop then reads the table instead of evaluating sines. The table
// holds the values the loop computes itself, evaluated by the same code at the same time doubles,
// so a run gives the same bits with or without it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "quadtwist/reference/reference.hpp"
#include "quadtwist/sim/scenario.hpp"

namespace quadtwist {

/// What the time inputs of a run depend on.
struct TimeInputsKey {
  ReferenceParams reference;
  std::vector<DisturbanceTerm> disturbance;
  double sample_time = 0.0;
  std::int64_t substeps = 1, samples = 0;
  [[nodiscard]] static TimeInputsKey of(const Scenario& sc);
  /// Every field bit for bit the same (+0 and −0 differ, so do NaNs of other bits).
  [[nodiscard]] bool same(const TimeInputsKey& o) const noexcept;
};

class TimeInputs {
 public:
  /// The table of `sc` (N + 1 reference samples, N·substeps·3 disturbance values).
  explicit TimeInputs(const Scenario& sc);
  /// Whether a run of `sc` has these inputs: the same reference, disturbance, sample time,
  /// substeps and sample count, bit for bit.
  [[nodiscard]] bool matches(const Scenario& sc) const;
  /// The reference at t_k, k = 0 … N.
  [[nodiscard]] const ReferenceSample& reference(std::int64_t k) const noexcept {
    return ref_[static_cast<std::size_t>(k)];
  }
  /// d(t_j), d(t_j + h/2), d(t_j + h) of substep j of sample k: three consecutive Vec6.
  [[nodiscard]] const Vec6* disturbance(std::int64_t k, std::int64_t j) const noexcept {
    return &dist_[static_cast<std::size_t>((k * key_.substeps + j) * 3)];
  }
  /// Bytes a table of `sc` takes.
  [[nodiscard]] static std::size_t bytes(const Scenario& sc) noexcept;

 private:
  TimeInputsKey key_;
  std::vector<ReferenceSample> ref_;
  std::vector<Vec6> dist_;
};

/// The tables of the last few distinct time inputs asked for, shared by the flights of a
/// campaign or a tuning run (thread-safe). A table is made on the second request for the same
/// inputs (a run flown once gains nothing from it) and only up to `max_bytes`; memory stays
/// within `entries` × `max_bytes` whatever the number of flights.
class TimeInputsCache {
 public:
  explicit TimeInputsCache(std::size_t entries = 2, std::size_t max_bytes = 16u << 20)
      : entries_(entries), max_bytes_(max_bytes) {}
  /// The table for `sc`, or null (first request, too large).
  [[nodiscard]] std::shared_ptr<const TimeInputs> get(const Scenario& sc);

 private:
  struct Seen {
    TimeInputsKey key;
    std::shared_ptr<const TimeInputs> table;
    std::uint64_t used = 0;
  };
  std::mutex mutex_;
  std::vector<Seen> seen_;
  std::size_t entries_, max_bytes_;
  std::uint64_t clock_ = 0;
};

}  // namespace quadtwist
