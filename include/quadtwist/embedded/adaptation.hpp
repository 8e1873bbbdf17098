// quadtwist — the two adaptive laws of the embeddable law that adapt the super-twisting
// integral gain L per axis (docs/controller.md#dual-layer, docs/controller.md#barrier):
//
//   λ2 = L,  λ1 = a0 √L  (Levant's scaling: the super-twisting algorithm stays homogeneous
//   as L changes), with u_sw/M = −λ1 sig(s)^½ + z and ż = −λ2 sign(s).
//
// dual_layer (Edwards & Shtessel, Automatica 2016; with γ = 0 the single-layer
// equivalent-control law of Utkin & Poznyak, Automatica 2013). Forward Euler with every
// right-hand side at sample k (ū(0) = 0, r(0) = 0):
//   δ  = L − |ū|/α − margin
//   ū ← ū + (Ts/τ)(L sign(s) − ū)
//   L ← clamp(L − Ts (r0 + r) sign(δ), l_min, l_max)
//   r ← min(r + Ts γ |δ|, r_max)
//
// barrier (Obeid, Fridman, Laghrouche, Harmouche, Automatica 2018). In the reaching phase
// L_k is the state L, and L ← min(L + Ts k_reach |s_k|, l_max); the phase is left for good
// once |s_k| ≤ w/2. After that L_k = min(F w/(w − |s_k|), l_max) while |s_k| < w, and l_max
// when |s_k| ≥ w (sampled time can cross the barrier).
//
// Header-only, no heap, no exceptions, no C++ standard library (docs/embedded.md).
#pragma once

#include "quadtwist/embedded/scalar.hpp"

namespace quadtwist::embedded {

/// Parameters of the dual-layer law (docs/controller.md#dual-layer); per-axis arrays in
/// the order (x, y, z, φ, θ, ψ), α and τ one scalar each.
template <class T>
struct DualLayerParams {
  T a0[kNumAxes] = {T(2), T(2), T(2), T(2), T(2), T(2)};  ///< λ1 = a0 √L
  T l_init[kNumAxes] = {T(1), T(1), T(1), T(20), T(20), T(20)};
  T alpha = T(0.9);  ///< 0 < α < 1: L → |ū|/α + margin
  T margin[kNumAxes] = {T(0.05), T(0.05), T(0.05), T(1), T(1), T(1)};
  T tau = T(0.1);  ///< [s] equivalent-control filter
  T r0[kNumAxes] = {T(0.5), T(0.5), T(0.5), T(10), T(10), T(10)};
  T gamma[kNumAxes] = {T(1), T(1), T(1), T(20), T(20), T(20)};  ///< 0 = single layer
  T l_min[kNumAxes] = {T(0.05), T(0.05), T(0.05), T(1), T(1), T(1)};
  T l_max[kNumAxes] = {T(20), T(20), T(20), T(400), T(400), T(400)};
  T r_max[kNumAxes] = {T(5), T(5), T(5), T(100), T(100), T(100)};
};

/// Parameters of the barrier law (docs/controller.md#barrier); per-axis arrays.
template <class T>
struct BarrierParams {
  T a0[kNumAxes] = {T(2), T(2), T(2), T(2), T(2), T(2)};
  T l_init[kNumAxes] = {T(1), T(1), T(1), T(20), T(20), T(20)};          ///< L(0), reaching phase
  T width[kNumAxes] = {T(0.1), T(0.1), T(0.1), T(0.5), T(0.5), T(0.5)};  ///< w [units of s]
  T l_floor[kNumAxes] = {T(1), T(1), T(1), T(20), T(20), T(20)};         ///< F: the value at s = 0
  T k_reach[kNumAxes] = {T(10), T(10), T(10), T(200), T(200), T(200)};   ///< L̇ = k_reach |s|
  T l_max[kNumAxes] = {T(20), T(20), T(20), T(400), T(400), T(400)};
};

/// The state of one axis of the dual-layer law.
template <class T>
struct DualLayerState {
  T l = T(0);     ///< L
  T ubar = T(0);  ///< ū, the filtered L sign(s)
  T r = T(0);     ///< second-layer rate
};

/// One forward-Euler step of the dual-layer adaptation of axis i with s = s_k (the
/// super-twisting z is the caller's). Every right-hand side uses the values at k. T may be a
/// lane type of the scalar P (docs/embedded.md#lanes).
template <class T, class P = T>
inline void dual_layer_advance(const DualLayerParams<P>& p, int i, T s, P ts,
                               DualLayerState<T>& st) noexcept {
  const T l = st.l, ubar = st.ubar, r = st.r;
  const T delta = l - math::abs(ubar) / p.alpha - p.margin[i];
  st.ubar = ubar + (ts / p.tau) * (l * embedded::sign(s) - ubar);
  T next = l - ts * (p.r0[i] + r) * embedded::sign(delta);
  const T lo = p.l_min[i], hi = p.l_max[i];
  next = pick(next < lo, lo, pick(next > hi, hi, next));
  st.l = next;
  const T rn = r + ts * p.gamma[i] * math::abs(delta);
  const T r_max = p.r_max[i];
  st.r = pick(rn > r_max, r_max, rn);
}

/// The state of one axis of the barrier law.
template <class T>
struct BarrierState {
  T l = T(0);                        ///< L of the reaching phase
  Mask<T> entered = Mask<T>(false);  ///< the barrier phase has begun
};

/// L_k of axis i at sample k with s = s_k: the state L in the reaching phase; after it
/// min(F w/(w − |s|), l_max) while |s| < w, else l_max.
template <class T, class P = T>
[[nodiscard]] inline T barrier_gain(const BarrierParams<P>& p, int i, T s,
                                    const BarrierState<T>& st) noexcept {
  const T w = p.width[i], a = math::abs(s), l_max = p.l_max[i];
  const T l = p.l_floor[i] * w / (w - a);
  return pick(st.entered, pick(a < w, pick(l < l_max, l, l_max), l_max), st.l);
}

/// Step 7 of axis i: the reaching-phase growth (skipped where `grow` is false, the
/// anti-windup freeze), then the phase test on s_k; nothing once the barrier phase has begun.
template <class T, class P = T, class M = bool>
inline void barrier_advance(const BarrierParams<P>& p, int i, T s, P ts, const M& grow,
                            BarrierState<T>& st) noexcept {
  const Mask<T> reaching = !st.entered;
  const T a = math::abs(s);
  const T l = st.l + ts * p.k_reach[i] * a;
  const T l_max = p.l_max[i];
  assign_if(reaching && grow, st.l, pick(l < l_max, l, l_max));
  st.entered = st.entered || (reaching && a <= T(p.width[i] / P(2)));
}

}  // namespace quadtwist::embedded
