// quadtwist — a prototype batched flight kernel (docs/performance.md#a-batched-kernel-measured):
// the plain-types boundary between the scenario side (batch_flights.cpp, project flags, the
// library) and the ISA translation units (batch_sse2.cpp, batch_avx2.cpp, batch_avx512.cpp, each
// compiled with its -m flags and -ffp-contract=off). Nothing here is Eigen or library code, so no
// inline function of the library is compiled for two instruction sets.
//
// Scope: the ideal world (no wind, rotors, sensors, faults) of docs/model.md with coupling
// attitude and the stsmc cascade of docs/controller.md#stsmc (anti-windup none). Each lane is one
// flight with its own vehicle mass, controller model mass, thrust floor and X_0; the reference
// and the disturbance depend on t only and come once per sample for the whole batch (SampleFn).
// The loop is docs/model.md#discrete-time-execution steps 1–7 with the divergence test of
// docs/metrics.md#outputs-of-a-run as a lane mask.
#pragma once

#include <cstdint>

namespace quadtwist::batch {

/// Flights per call of an ISA entry (larger batches are split by the scenario side).
inline constexpr int kMaxLanes = 64;

/// How a lane evaluates sin, cos, pow, asin, atan: the project's scalar functions lane by lane
/// (quadtwist/math/math.hpp, the bits of `simulate`) or xsimd's vector approximations.
enum class Math { kScalar, kXsimd };

/// What every lane shares: the vehicle and controller parameters but the per-lane ones, and the
/// loop constants. Units as in docs/scenario-reference.md.
struct SharedParams {
  std::int64_t samples = 0;   ///< N = round(duration / Ts)
  std::int64_t substeps = 1;  ///< RK4 steps per sample
  double ts = 0.001;          ///< Ts [s]
  // The plant (docs/model.md#equations-of-motion) but its mass.
  double drag = 0.0, rot_drag = 0.0, gravity = 9.81;
  double inertia[3] = {};
  // The controller's nominal model (docs/controller.md#sliding-surface) but its mass.
  double c_drag = 0.0, c_rot_drag = 0.0, c_gravity = 9.81;
  double c_inertia[3] = {};
  // The surface (eqs. 8–9) and the stsmc gains (docs/controller.md#stsmc), per axis.
  double alpha1 = 0.5, alpha2 = 2.0 / 3.0;
  double beta1[6] = {}, beta2[6] = {}, beta3[6] = {};
  double lambda1[6] = {}, lambda2[6] = {};
  // The command filter and the tilt limit (docs/controller.md#attitude-command).
  double omega_n = 0.0, zeta = 0.0;
  double max_tilt = 0.0;
};

/// What differs per flight.
struct LaneInit {
  double mass = 1.0;          ///< vehicle m [kg]
  double c_mass = 1.0;        ///< the controller's model mass [kg]
  double thrust_floor = 0.0;  ///< [N]
  double x0[12] = {};         ///< X_0 (docs/conventions.md)
};

/// The t-only inputs of sample k, the same for every lane: the reference at t_k
/// (docs/scenario-reference.md#trajectories), sin/cos ψ_d, and per substep j the disturbance at
/// the RK4 stage times t_j, t_j + h/2, t_j + h (docs/model.md#disturbances).
struct SampleInputs {
  double pos[3] = {}, vel[3] = {}, acc[3] = {};
  double psi = 0.0, dpsi = 0.0, ddpsi = 0.0;
  double sin_psi = 0.0, cos_psi = 1.0;
  const double* dist = nullptr;  ///< substeps × 3 stages × 6 axes
};

/// Fills the inputs of sample k (k = N too: the final divergence test reads pos).
using SampleFn = const SampleInputs* (*)(void* ctx, std::int64_t k);

/// One flight's outcome.
struct LaneResult {
  double final_state[12] = {};   ///< X at the end (X_k of a failing sample k)
  std::int64_t samples_run = 0;  ///< = RunResult::samples_run
  double sq_pos_error = 0.0;     ///< Σ_k ‖P_k − P_d(t_k)‖² over the samples run
  bool diverged = false;         ///< a failing sample, or X_N failing the test
};

struct KernelArgs {
  const SharedParams* shared = nullptr;
  const LaneInit* lanes = nullptr;
  int n_lanes = 0;  ///< ≤ kMaxLanes, any count (the last group is padded with dead lanes)
  SampleFn sample = nullptr;
  void* ctx = nullptr;
  LaneResult* out = nullptr;  ///< n_lanes entries
};

// The ISA entries; call one only where __builtin_cpu_supports says its ISA is there.
void run_sse2(const KernelArgs& a, Math m);    ///< 2 doubles per vector
void run_avx2(const KernelArgs& a, Math m);    ///< 4
void run_avx512(const KernelArgs& a, Math m);  ///< 8 (AVX-512F)

}  // namespace quadtwist::batch
