#include "quadtwist/random/streams.hpp"

#include <Random123/philox.h>

#include <cmath>
#include <numbers>

namespace quadtwist::random {

Words philox(std::uint64_t seed, std::uint64_t k, Stream stream) noexcept {
  // docs/realistic-world.md#random-numbers: key = the 64-bit seed, counter = (sample index k,
  // stream id).
  const r123::Philox4x32::ctr_type ctr = {{static_cast<std::uint32_t>(k & 0xffffffffu),
                                           static_cast<std::uint32_t>(k >> 32),
                                           static_cast<std::uint32_t>(stream), 0u}};
  const r123::Philox4x32::key_type key = {
      {static_cast<std::uint32_t>(seed & 0xffffffffu), static_cast<std::uint32_t>(seed >> 32)}};
  const r123::Philox4x32 gen;
  const r123::Philox4x32::ctr_type r = gen(ctr, key);
  return {r[0], r[1], r[2], r[3]};
}

Words philox_counter(std::uint64_t seed, const Words& c) noexcept {
  const r123::Philox4x32::ctr_type ctr = {{c[0], c[1], c[2], c[3]}};
  const r123::Philox4x32::key_type key = {
      {static_cast<std::uint32_t>(seed & 0xffffffffu), static_cast<std::uint32_t>(seed >> 32)}};
  const r123::Philox4x32 gen;
  const r123::Philox4x32::ctr_type r = gen(ctr, key);
  return {r[0], r[1], r[2], r[3]};
}

std::array<double, 2> box_muller(double u0, double u1) noexcept {
  const double radius = std::sqrt(-2.0 * std::log(u0));
  const double angle = 2.0 * std::numbers::pi * u1;
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

std::array<double, 2> normals2(std::uint64_t seed, std::uint64_t k, Stream stream) noexcept {
  const Words r = philox(seed, k, stream);
  return box_muller(uniform(r[0]), uniform(r[1]));
}

std::array<double, 4> normals4(std::uint64_t seed, std::uint64_t k, Stream stream) noexcept {
  const Words r = philox(seed, k, stream);
  const auto a = box_muller(uniform(r[0]), uniform(r[1]));
  const auto b = box_muller(uniform(r[2]), uniform(r[3]));
  return {a[0], a[1], b[0], b[1]};
}

}  // namespace quadtwist::random
