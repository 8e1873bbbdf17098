#include "quadtwist/sensors/sensors.hpp"

#include <algorithm>
#include <cmath>

#include "quadtwist/random/streams.hpp"

namespace quadtwist {

std::int64_t hold_samples(const SensorChannel& c, double ts) noexcept {
  return std::max<std::int64_t>(1, std::llround(1.0 / (c.rate * ts)));
}

std::int64_t delay_samples(const SensorChannel& c, double ts) noexcept {
  return std::max<std::int64_t>(0, std::llround(c.delay / ts));
}

Sensors::Sensors(const SensorParams& p, double ts, std::uint64_t seed) {
  using random::Stream;
  struct Def {
    const SensorChannel* c;
    int index;
    Stream noise, bias;
  };
  const Def defs[4] = {{&p.position, 0, Stream::kNoisePosition, Stream::kBiasPosition},
                       {&p.attitude, 3, Stream::kNoiseAttitude, Stream::kBiasAttitude},
                       {&p.velocity, 6, Stream::kNoiseVelocity, Stream::kBiasVelocity},
                       {&p.rates, 9, Stream::kNoiseRates, Stream::kBiasRates}};
  std::int64_t depth = 1;
  for (int i = 0; i < 4; ++i) {
    Channel& c = ch_[static_cast<std::size_t>(i)];
    const Def& d = defs[i];
    c.state_index = d.index;
    c.noise_stream = static_cast<std::uint32_t>(d.noise);
    c.std = d.c->std;
    c.n_s = hold_samples(*d.c, ts);
    c.n_d = delay_samples(*d.c, ts);
    // The measurements are taken at j = 0, n_s, 2 n_s, …: their blocks, four ahead.
    c.draws = random::PhiloxBlocks(seed, d.noise, static_cast<std::uint64_t>(c.n_s));
    if (d.c->bias > 0.0) {  // b ~ N(0, bias²), once per run (counter 0 of the bias stream)
      const auto n = random::normals4(seed, 0, d.bias);
      c.bias = d.c->bias * Vec3(n[0], n[1], n[2]);
    }
    // x_j with j ≥ k − n_d − (n_s − 1) must still be in the history.
    depth = std::max(depth, c.n_d + c.n_s);
  }
  history_.assign(static_cast<std::size_t>(depth), Vec12::Zero());
}

void Sensors::measure(std::int64_t k, const Vec12& x, Vec12& y) noexcept {
  const auto depth = static_cast<std::int64_t>(history_.size());
  history_[static_cast<std::size_t>(k % depth)] = x;
  for (Channel& c : ch_) {
    const std::int64_t j = measured_sample(k, c.n_s, c.n_d);
    if (j != c.held_j) {  // a new measurement: taken at sample j, drawn at counter j
      const Vec12& xj = history_[static_cast<std::size_t>(j % depth)];
      Vec3 m = xj.segment<3>(c.state_index) + c.bias;
      if (c.std > 0.0) {
        // n0, n1, n2 of normals4(seed, j, noise stream)
        const auto n = random::normals3_of(c.draws.at(static_cast<std::uint64_t>(j)));
        m += c.std * Vec3(n[0], n[1], n[2]);
      }
      c.held = m;
      c.held_j = j;
    }
    y.segment<3>(c.state_index) = c.held;
  }
}

}  // namespace quadtwist
