// quadtwist — the embeddable control law: one source for the simulator (double) and a
// flight computer (float). docs/embedded.md.
//
// Everything the cascade of the paper's Fig. 2 computes lives in this header and the ones it
// includes, templated on the scalar type T: the sliding surface (eqs. 8–9), the equivalent control
// (eq. 10), the switching laws of astsmc / stsmc / smc and the cascade PID (docs/controller.md),
// the gain adaptation (eq. 13, the Shtessel law, and the dual-layer and barrier laws of
// adaptation.hpp), the anti-windup freeze (docs/controller.md#anti-windup), eq. (2) with its floor,
// clamp, tilt limit and event counts (docs/controller.md#attitude-command), and the second-order
// command filter (docs/controller.md#attitude-command). The host-side `quadtwist::Controller`
// (control/controller.hpp) is a thin adapter that copies Eigen vectors in and out of the plain
// arrays used here.
//
// This header includes the whole law; its parts can be included alone: params.hpp (Params,
// convert), attitude_command.hpp (eq. 2, CommandFilter), axis_laws.hpp (AxisLaws),
// cascade.hpp (Cascade, Reference, Output), adaptation.hpp (the L laws), scalar.hpp (math,
// sign, sig, sat, surface_accel, lambda2_of).
//
// Constraints (docs/embedded.md): header-only; no heap, no exceptions, no RTTI, no I/O; no
// dependency but <stdint.h> and the compiler's math builtins (they lower to libm: sqrt,
// pow, cbrt, sin, cos, asin, atan), so it builds with arm-none-eabi-g++ and newlib without a C++
// standard library; every array has a size known at compile time. The transcendental functions
// are a policy of the templates (scalar.hpp BuiltinMath, docs/embedded.md#math): the target's
// libm by default; the host passes SLEEF's deterministic functions (quadtwist/math/math.hpp).
//
// Floating point: the double instantiation with the host's math policy is the simulator's law,
// bit for bit (quadtwist::HostCascade, control/controller.hpp). Compile with -ffp-contract=off (GCC
// contracts a·b + c into an FMA by default in C++ where the target has one, e.g. Cortex-M4F) to get
// the same float results on every target, up to the last-ulp differences of the libm transcendental
// functions.
//
// Use (one sample, docs/model.md#discrete-time-execution steps 2–4 and 7):
//   quadtwist::embedded::Cascade<float> law(params);   // once
//   law.compute(x, ref, out);                          // every Ts: x, setpoint → out
//   apply(out.input.u1, out.input.torque);             // thrust [N], torques [N·m]
//   law.advance(ts, allocator_saturated);              // forward-Euler state update
#pragma once

#include "quadtwist/embedded/adaptation.hpp"
#include "quadtwist/embedded/attitude_command.hpp"
#include "quadtwist/embedded/axis_laws.hpp"
#include "quadtwist/embedded/cascade.hpp"
#include "quadtwist/embedded/params.hpp"
#include "quadtwist/embedded/scalar.hpp"
