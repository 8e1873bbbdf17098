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
  // The new noisy measurements' normals first, all in one batched Box–Muller: n0, n1, n2 of
  // normals4(seed, j, noise stream) are box_muller of the block's (u0, u1) and the cosine half
  // of its (u2, u3) (random/streams.hpp normals3_of, the same bits).
  std::int64_t js[4];
  double u0[8], u1[8], n0[8], n1[8];
  int pairs = 0;
  for (std::size_t i = 0; i < ch_.size(); ++i) {
    Channel& c = ch_[i];
    js[i] = measured_sample(k, c.n_s, c.n_d);
    if (js[i] != c.held_j && c.std > 0.0) {
      const random::Words& w = c.draws.at(static_cast<std::uint64_t>(js[i]));
      for (int h = 0; h < 2; ++h) {
        u0[pairs] = random::uniform(w[2 * h]);
        u1[pairs] = random::uniform(w[2 * h + 1]);
        ++pairs;
      }
    }
  }
  random::box_muller_n(u0, u1, n0, n1, pairs);
  int next = 0;
  for (std::size_t i = 0; i < ch_.size(); ++i) {
    Channel& c = ch_[i];
    const std::int64_t j = js[i];
    if (j != c.held_j) {  // a new measurement: taken at sample j, drawn at counter j
      const Vec12& xj = history_[static_cast<std::size_t>(j % depth)];
      Vec3 m = xj.segment<3>(c.state_index) + c.bias;
      if (c.std > 0.0) {
        m += c.std * Vec3(n0[next], n1[next], n0[next + 1]);
        next += 2;
      }
      c.held = m;
      c.held_j = j;
    }
    y.segment<3>(c.state_index) = c.held;
  }
}

}  // namespace quadtwist
