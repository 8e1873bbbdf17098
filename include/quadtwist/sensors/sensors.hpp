// quadtwist — what the controller sees (docs/realistic-world.md#sensors).
//
// `ideal`: the true state X_k. `noisy`: per channel and axis, the measurement taken at
// sample j is
//   y_j = x_j + b + σ n_j,   n_j unit white noise, b ~ N(0, bias²) drawn once per run,
// sampled every n_s = 1/(rate·Ts) samples, held, and delayed by n_d = delay/Ts samples: at
// sample k the controller sees the measurement taken at
//   j = n_s·⌊max(k − n_d, 0)/n_s⌋
// (before the first delayed sample exists, sample 0's). Channels: position → (x, y, z),
// attitude → (φ, θ, ψ), velocity → (ẋ, ẏ, ż), rates → (φ̇, θ̇, ψ̇). Random numbers:
// random/streams.hpp (noise streams 4–7 at counter j, bias streams 8–11 at counter 0).
// Metrics always use the true state.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "quadtwist/random/streams.hpp"
#include "quadtwist/types.hpp"

namespace quadtwist {

enum class SensorModel { kIdeal, kNoisy };

struct SensorChannel {
  double std = 0.0;    ///< σ per measurement [unit of the channel]
  double bias = 0.0;   ///< std of the turn-on bias [unit]
  double rate = 1000;  ///< [Hz]; 1/(rate·Ts) must be an integer ≥ 1
  double delay = 0.0;  ///< [s]; a multiple of Ts
};

struct SensorParams {
  SensorModel model = SensorModel::kIdeal;
  SensorChannel position{0.001, 0.0, 200.0, 0.005};   ///< m; motion capture
  SensorChannel velocity{0.01, 0.0, 200.0, 0.005};    ///< m/s; an estimator's output
  SensorChannel attitude{0.0035, 0.0, 200.0, 0.005};  ///< rad
  SensorChannel rates{0.0022, 0.001, 1000.0, 0.0};    ///< rad/s; ICM-20602 at 1 kHz
};

/// Samples per measurement n_s and delay in samples n_d of a channel at sample time ts
/// (rounded; validation checks they are exact).
[[nodiscard]] std::int64_t hold_samples(const SensorChannel& c, double ts) noexcept;
[[nodiscard]] std::int64_t delay_samples(const SensorChannel& c, double ts) noexcept;

/// j = n_s·⌊max(k − n_d, 0)/n_s⌋ (docs/realistic-world.md#sensors).
[[nodiscard]] inline std::int64_t measured_sample(std::int64_t k, std::int64_t n_s,
                                                  std::int64_t n_d) noexcept {
  const std::int64_t kd = k > n_d ? k - n_d : 0;
  return n_s * (kd / n_s);
}

/// The sensor suite of a run. `measure` is called once per sample, k = 0, 1, 2, …; the
/// history it keeps is sized at construction (no allocation in the loop).
class Sensors {
 public:
  Sensors(const SensorParams& p, double ts, std::uint64_t seed);
  /// Y_k from the true X_k (and the stored history).
  void measure(std::int64_t k, const Vec12& x, Vec12& y) noexcept;

 private:
  struct Channel {
    int state_index = 0;  // first index in X (0 position, 3 attitude, 6 velocity, 9 rates)
    std::uint32_t noise_stream = 0;
    double std = 0.0;
    Vec3 bias = Vec3::Zero();
    std::int64_t n_s = 1, n_d = 0;
    std::int64_t held_j = -1;
    Vec3 held = Vec3::Zero();
    random::PhiloxBlocks draws{0, random::Stream::kNoisePosition};  // counters j, j + n_s, …
  };
  std::array<Channel, 4> ch_;
  std::vector<Vec12> history_;  // ring buffer of true states, indexed k mod size
};

}  // namespace quadtwist
