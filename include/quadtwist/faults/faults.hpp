// quadtwist — faults the world injects (docs/realistic-world.md#faults): a weakened or dead
// rotor, a sagging battery, a sensor dropout. Deterministic, as PX4's `failure` command and
// Gazebo's motor-failure plugin inject them. Each fault is active at the samples with
// t_start ≤ t_k < t_end (t_end absent: never ends).
//   rotor          rotor i (1–4) delivers effectiveness·k_η ω² on every substep of an active
//                  sample; the motor spins as commanded, the controller is not told. Two
//                  overlapping faults of one rotor: the smaller effectiveness wins.
//   thrust_limit   each rotor's command after the allocation is min(f_i, scale·f_max) before
//                  ω_cmd = √(f/k_η) and the motor lag; the allocation and its saturation
//                  test keep the nominal f_max. Several active: the smallest scale wins.
//   sensor_dropout while active the controller keeps seeing that channel's three values as
//                  it saw them at the sample before the dropout began (active at sample 0:
//                  sample 0's); overlapping dropouts of one channel act as one.
// The simulation loop asks `FaultSchedule::begin_sample` once per sample; with no faults
// it never does (faults off cost nothing and change no bit).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "quadtwist/types.hpp"

namespace quadtwist {

enum class FaultType { kRotor, kThrustLimit, kSensorDropout };
/// The sensor channels (docs/realistic-world.md#sensors), in the order of the state X:
/// position (x, y, z), attitude (φ, θ, ψ), velocity, rates.
enum class FaultChannel { kPosition = 0, kAttitude = 1, kVelocity = 2, kRates = 3 };

struct FaultParams {
  FaultType type = FaultType::kRotor;
  int rotor = 1;               ///< rotor: 1–4, numbered as the layout
  double effectiveness = 1.0;  ///< rotor: share of k_η ω² delivered, [0, 1]
  double scale = 1.0;          ///< thrust_limit: the cap is scale·f_max, (0, 1]
  FaultChannel channel = FaultChannel::kPosition;  ///< sensor_dropout
  double t_start = 0.0;                            ///< [s]
  std::optional<double> t_end;                     ///< [s]; absent = never ends
  [[nodiscard]] bool active_at(double t) const noexcept {
    return t_start <= t && (!t_end || t < *t_end);
  }
};

[[nodiscard]] const char* to_string(FaultType t) noexcept;
[[nodiscard]] const char* to_string(FaultChannel c) noexcept;

/// What the active faults change at one sample.
struct FaultEffect {
  Vec4 effectiveness = Vec4::Ones();  ///< per rotor
  bool rotors_degraded = false;       ///< some effectiveness < 1 (or a rotor fault active)
  double thrust_scale = 1.0;          ///< the smallest active scale (1 = none)
  bool thrust_limited = false;        ///< some thrust_limit active
  std::array<bool, 4> dropout{};      ///< per FaultChannel
  bool any_dropout = false;
};

/// When a fault was first active and when it then stopped (t_k of those samples).
struct FaultSpan {
  std::optional<double> active_from;
  std::optional<double> active_until;
};

/// The faults of one run. Sized at construction; no allocation in the loop.
class FaultSchedule {
 public:
  explicit FaultSchedule(std::vector<FaultParams> faults);
  [[nodiscard]] bool empty() const noexcept { return faults_.empty(); }
  [[nodiscard]] bool has_dropouts() const noexcept { return has_dropouts_; }
  /// The sample at t_k (called for k = 0, 1, 2, … in order): which faults are active;
  /// records the spans.
  const FaultEffect& begin_sample(double t) noexcept;
  /// The dropouts of the current sample on what the controller sees: an active channel
  /// keeps the values seen at the previous sample (at sample 0, its own). Call once per
  /// sample after begin_sample, with Y_k; `seen` becomes what the controller sees.
  void hold_dropouts(Vec12& seen) noexcept;
  [[nodiscard]] const std::vector<FaultParams>& faults() const noexcept { return faults_; }
  [[nodiscard]] const std::vector<FaultSpan>& spans() const noexcept { return spans_; }

 private:
  std::vector<FaultParams> faults_;
  std::vector<FaultSpan> spans_;
  bool has_dropouts_ = false;
  FaultEffect effect_;
  bool have_last_ = false;
  Vec12 last_seen_ = Vec12::Zero();
};

}  // namespace quadtwist
