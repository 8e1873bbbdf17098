// quadtwist test firmware — one recorded sample of the law's inputs (docs/embedded.md) and its
// conversion to the law's scalar. The samples themselves are generated on the host
// (record.cpp → trajectory_data.hpp) from a double simulation of paper-deadband.
#pragma once

#include "quadtwist/embedded/law.hpp"

namespace quadtwist::fw {

/// Inputs of the law at sample k: t_k, the state X_k and the reference
/// (docs/scenario-reference.md#trajectories, docs/model.md#discrete-time-execution step 1).
struct Sample {
  double t;
  double x[embedded::kStateSize];
  double pos[3], vel[3], acc[3];
  double psi, dpsi, ddpsi;
};

/// The sample in the law's scalar type T (a rounding cast for float).
template <class T>
inline void to_law_inputs(const Sample& s, T (&x)[embedded::kStateSize],
                          embedded::Reference<T>& r) noexcept {
  for (int i = 0; i < embedded::kStateSize; ++i) x[i] = static_cast<T>(s.x[i]);
  for (int j = 0; j < 3; ++j) {
    r.pos[j] = static_cast<T>(s.pos[j]);
    r.vel[j] = static_cast<T>(s.vel[j]);
    r.acc[j] = static_cast<T>(s.acc[j]);
  }
  r.psi = static_cast<T>(s.psi);
  r.dpsi = static_cast<T>(s.dpsi);
  r.ddpsi = static_cast<T>(s.ddpsi);
}

}  // namespace quadtwist::fw
