#!/usr/bin/env python3
"""Independent reference implementation of quadtwist's documented behaviour, Python stdlib only.

Written from the definitions in docs/ alone (not from the C++ sources), to cross-check
the C++ implementation sample by sample (see crosscheck.py next to this file).

Input: a *resolved* scenario YAML as written by `quadtwist run ... --out DIR` to
DIR/scenario.yaml (or printed by `quadtwist show`).  A tiny parser for the YAML subset
used there (block maps, block sequences of flow items, flow maps / lists, plain and
double-quoted scalars, comments) is included; defaults of docs/scenario-reference.md are re-applied for any
key that is absent, so a sparse scenario (or JSON) works too.

Readings taken where the definitions are silent, checked against docs/decisions.md only after
the first comparison with the C++: divergence is tested on X_k at step 1 of every sample
(the failing sample is neither logged nor counted, the controller is not advanced) and
also on the final X_N; N = round(duration/Ts) rounds half away from zero (my first
version used Python's round(), half to even); settling time = t_k of the first sample
from which the error stays in band to sample N-1 (0 if always, null if the last sample
is out); max_tilt clamps the raw eq. (2) angles before the command filter.

The layers of docs/realistic-world.md#wind (wind), docs/realistic-world.md#rotors-and-motors (actuators), docs/realistic-world.md#sensors (sensors) and docs/realistic-world.md#random-numbers (randomness) were
added from the definitions in docs/ and the project's random-number conventions alone (not from the C++):
Philox4x32-10 (checked against Random123's known-answer vectors), key = the 64-bit seed
(low word first), counter = (k low, k high, stream id, 0), uniforms (r + 0.5)·2^-32,
Box–Muller n0..n3 from (u0, u1) and (u2, u3); streams 1-3 turbulence u, v, w, 4-7 sensor
noise of position, velocity, attitude, rates, 8-11 their turn-on biases (counter 0).
Turbulence: x_0 / xi_0 drawn from the stationary law at k = 0, then the exact
discretization at Ts with counter k; h_ft = max(altitude/0.3048, 10); V = airspeed or
max(|mean| (3-D), 1); heading = given or atan2(mean_y, mean_x) (0 without a horizontal
mean).  w_k (mean + gusts at t_k + turbulence k) is held over the sample.  Rotors: the
allocation of U_k (clip | px4 sequential desaturation as the documented pseudo-code), the
motor lag on omega before each RK4 substep, U_act = B k_eta omega^2 held over it, omega
starting at the first sample's allocated thrusts; the logged f1..f4 / u*_act are the actual
values at t_k (before that sample's substeps).  Sensors: Y_k = X_j + b + sigma n_j with
j = n_s floor(max(k - n_d, 0)/n_s) (n_s, n_d rounded to the nearest integer), used by the
controller's steps 2-4 everywhere (errors and model compensation); metrics on X_k.
selftest_layers.py checks these pieces on their own.

Usage as a script:
    python3 spec_reference.py SCENARIO.yaml [--csv OUT.csv] [--summary OUT.json]

Section references point into docs/.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
# The reference lives in four files (ref_yaml, ref_scenario, ref_layers and this one, the
# simulation); every public name stays reachable as spec_reference.NAME.
from ref_yaml import *  # noqa: E402,F401,F403
from ref_scenario import *  # noqa: E402,F401,F403
from ref_layers import *  # noqa: E402,F401,F403

# ----------------------------------------------------------------------------------------
# Simulation (docs/controller.md, docs/model.md#discrete-time-execution)
# ----------------------------------------------------------------------------------------

COLUMNS = (['t', 'x', 'y', 'z', 'phi', 'theta', 'psi', 'vx', 'vy', 'vz',
            'dphi', 'dtheta', 'dpsi', 'x_d', 'y_d', 'z_d', 'phi_d', 'theta_d', 'psi_d',
            'e_p', 'tilt_deg', 'u1', 'u2', 'u3', 'u4'] +
           ['s_' + a for a in ('x', 'y', 'z', 'phi', 'theta', 'psi')] +
           ['lambda1_' + a for a in ('x', 'y', 'z', 'phi', 'theta', 'psi')] +
           ['lambda2_' + a for a in ('x', 'y', 'z', 'phi', 'theta', 'psi')] +
           ['phi_cmd', 'theta_cmd', 'u_x', 'u_y', 'u_z'])
AXES = ('x', 'y', 'z', 'phi', 'theta', 'psi')
STATE_NAMES = ('x', 'y', 'z', 'phi', 'theta', 'psi', 'vx', 'vy', 'vz', 'dphi', 'dtheta',
               'dpsi')
WIND_COLUMNS = ['wind_x', 'wind_y', 'wind_z']
ROTOR_COLUMNS = (['f1', 'f2', 'f3', 'f4'] + ['u%d_alloc' % i for i in range(1, 5)] +
                 ['u%d_act' % i for i in range(1, 5)])
SENSOR_COLUMNS = ['y_' + n for n in STATE_NAMES]


def columns_for(sc):
    """Logged columns: docs/metrics.md#outputs-of-a-run's, the raw-command extras, then those of the layers that are on."""
    cols = list(COLUMNS)
    if sc.has_wind:
        cols += WIND_COLUMNS
    if sc.act_model == 'rotors':
        cols += ROTOR_COLUMNS
    if sc.sens_model == 'noisy':
        cols += SENSOR_COLUMNS
    return cols


class Result:
    pass


def simulate(sc, log_all=False, variant=0, noise=0.0, noise_pattern=0, check_final=True):
    """Run the scenario; returns a Result with .rows (logged rows, None = empty cell),
    .status, .divergence_time, .divergence_reason, .events, .metrics.
    variant=1 rounds the RK4 update differently (same maths): the difference between
    variant 0 and 1 measures the scenario's sensitivity to floating-point rounding.
    noise > 0 multiplies every state entry after each sample's integration by
    (1 + noise*c), c cycling through -1, 0, 1 (noise_pattern 0) or through -1, -0.5,
    0, 0.5, 1 in another order (noise_pattern 1): a deterministic rounding-level
    perturbation (noise ~1e-13) used to tell rounding sensitivity from real differences.
    check_final: also apply the divergence test to X_N against P_d(t_N) (the docs are
    silent; the C++ does it, docs/decisions.md #1; adopted after the first comparison)."""
    Ts = sc.Ts
    # round half away from zero (C round(); Python's round() would round half to even)
    N = int(math.floor(sc.duration / Ts + 0.5))
    nsub = sc.substeps
    h = Ts / nsub
    ref = make_reference(sc)
    rk4 = make_plant(sc, variant)
    ctype = sc.ctype
    m = sc.cm
    kf, kr, g = sc.ckf, sc.ckr, sc.cg
    Jx, Jy, Jz = sc.cJ
    M = [m, m, m, Jx, Jy, Jz]
    a1 = sc.alpha1
    a2 = 2.0 * a1 / (1.0 + a1)
    b1, b2, b3 = sc.beta1, sc.beta2, sc.beta3
    wn, zeta = sc.wn, sc.zeta
    floor = sc.thrust_floor
    max_tilt = sc.max_tilt

    # controller state
    I = [0.0] * 6          # surface integrals (eq. 8)
    zst = [0.0] * 6        # super-twisting integral z (integral form) or w (literal)
    lam1 = list(sc.lambda1_init) if ctype == 'astsmc' else list(sc.st_lambda1)
    ie = [0.0] * 6         # PID integral of e
    fp = [0.0, 0.0]        # command filter p (phi, theta)
    fq = [0.0, 0.0]
    lam1_rate_base = [sc.omega1[i] * math.sqrt(sc.gamma1[i] / 2.0) for i in range(6)]
    literal = sc.switching_form == 'literal'
    shtessel = sc.adaptation == 'shtessel'
    has_s = ctype in ('astsmc', 'stsmc', 'smc')
    has_lam = ctype in ('astsmc', 'stsmc')
    # docs/controller.md#adaptive-integral-gain: dual_layer / barrier adapt one gain L per axis, lambda1 = a0 sqrt(L), lambda2 = L
    adapt = sc.adaptation if ctype == 'astsmc' else None
    dual = adapt == 'dual_layer'
    barrier = adapt == 'barrier'
    if dual or barrier:
        a0 = sc.dl_a0 if dual else sc.br_a0
        Lst = list(sc.dl_l_init if dual else sc.br_l_init)   # the state L
        ubar = [0.0] * 6
        rr = [0.0] * 6
        reaching = [True] * 6
        Lk = list(Lst)                                       # L in use at sample k
        lam1 = [a0[i] * math.sqrt(Lst[i]) for i in range(6)]
    freeze_on = sc.anti_windup == 'freeze'
    n_limited = 0
    # docs/realistic-world.md#faults faults
    faults = sc.faults
    fault_on = [None] * len(faults)    # t_k it became active
    fault_off = [None] * len(faults)   # t_k it became inactive (after being active)
    fault_prev = [False] * len(faults)
    hold = {}                          # sensor dropout: channel -> held 3 values
    prev_seen = None

    wind = Wind(sc) if sc.has_wind else None
    rotors = Rotors(sc) if sc.act_model == 'rotors' else None
    sensors = Sensors(sc) if sc.sens_model == 'noisy' else None
    n_sat = 0
    f_hist = [[] for _ in range(4)]
    tilt_max = None

    X = list(sc.X0)
    rows = []
    events = {'thrust_floor': 0, 'asin_clamp': 0, 'max_tilt_phi': 0, 'max_tilt_theta': 0}
    status = 'ok'
    div_t = None
    div_reason = None
    ep_norm = []           # ‖e_p‖ at every sample run
    e_abs = [[] for _ in range(6)]
    u_hist = [[] for _ in range(4)]
    lam1_max = list(lam1)
    lam2_max = None
    isfinite = math.isfinite
    for k in range(N):
        t = k * Ts
        # 1. state, reference
        Pd, dPd, ddPd, psid, dpsid, ddpsid = ref(t)
        ep = [X[i] - Pd[i] for i in range(3)]
        epn = math.sqrt(ep[0] ** 2 + ep[1] ** 2 + ep[2] ** 2)
        if not all(isfinite(v) for v in X):
            status, div_t, div_reason = 'diverged', t, 'non-finite state'
            break
        if epn > 1e3:
            status, div_t, div_reason = 'diverged', t, 'position error > 1e3 m'
            break
        if any(abs(X[i]) > 10.0 for i in (3, 4, 5)):
            status, div_t, div_reason = 'diverged', t, '|angle| > 10 rad'
            break
        # the layers of step 1: w_k, Y_k (the controller's steps 2-4 use Y_k)
        w = wind.at_sample(t) if wind is not None else None
        Y = sensors.measure(k, X) if sensors is not None else X
        # docs/realistic-world.md#faults: which faults are active at t_k
        eff = [1.0] * 4
        scale = None
        drop = set()
        for fi, fl in enumerate(faults):
            act = fl['t_start'] <= t < fl['t_end']
            if act and not fault_prev[fi] and fault_on[fi] is None:
                fault_on[fi] = t
            if not act and fault_prev[fi] and fault_off[fi] is None:
                fault_off[fi] = t
            fault_prev[fi] = act
            if not act:
                continue
            if fl['type'] == 'rotor':
                r_ = int(fl['rotor']) - 1
                eff[r_] = min(eff[r_], float(fl['effectiveness']))
            elif fl['type'] == 'thrust_limit':
                sv = float(fl['scale'])
                scale = sv if scale is None else min(scale, sv)
            else:
                drop.add(fl['channel'])
        if drop or hold:
            Y = list(Y)
            for ch in list(hold):
                if ch not in drop:
                    del hold[ch]
            for ch in drop:
                i0 = SENSOR_SLICES[ch]
                if ch not in hold:
                    src = prev_seen if prev_seen is not None else Y
                    hold[ch] = list(src[i0:i0 + 3])
                Y[i0:i0 + 3] = hold[ch]
        prev_seen = list(Y)
        ev_before = sum(events.values())
        rot_sat = False
        ey = [Y[i] - Pd[i] for i in range(3)]
        s = [0.0] * 6
        A = [0.0] * 6
        lam2 = [0.0] * 6
        if ctype == 'astsmc':
            for i in range(6):
                lam2[i] = sc.chi[i] + sc.epsilon[i] ** 2 / 4.0 + lam1[i] * sc.epsilon[i] / 4.0
        elif ctype == 'stsmc':
            lam2 = list(sc.st_lambda2)

        def sw(i):
            si = s[i]
            if dual or barrier:
                # docs/controller.md#adaptive-integral-gain: L_k (barrier: from s_k once entered), lambda1 = a0 sqrt(L_k)
                if barrier and not reaching[i]:
                    wdt = sc.br_width[i]
                    if abs(si) < wdt:
                        Lk[i] = min(sc.br_l_floor[i] * wdt / (wdt - abs(si)), sc.br_l_max[i])
                    else:
                        Lk[i] = sc.br_l_max[i]
                else:
                    Lk[i] = Lst[i]
                lam1[i] = a0[i] * math.sqrt(Lk[i])
                lam2[i] = Lk[i]
            if ctype in ('astsmc', 'stsmc'):
                if literal and ctype == 'astsmc':
                    return M[i] * (-lam1[i] * sig(si, 0.5) - lam2[i] * zst[i])
                return M[i] * (-lam1[i] * sig(si, 0.5) + zst[i])
            # smc
            phi_b = sc.smc_phi[i]
            if phi_b > 0:
                v = si / phi_b
                v = 1.0 if v > 1.0 else (-1.0 if v < -1.0 else v)
                return M[i] * (-sc.smc_k[i] * v)
            return M[i] * (-sc.smc_k[i] * sign(si))

        # 2. position loop
        up = [0.0, 0.0, 0.0]
        G = (0.0, 0.0, -g)
        for i in range(3):
            e = ey[i]
            de = Y[6 + i] - dPd[i]
            if ctype == 'pid':
                acc = ddPd[i] - sc.kp[i] * e - sc.kd[i] * de - sc.ki[i] * ie[i]
                up[i] = m * (acc + (kf / m) * Y[6 + i] - G[i])
                A[i] = e   # stored for the integral update
            else:
                A[i] = b1[i] * sig(e, a1) + b2[i] * sig(de, a2) + b3[i] * e
                s[i] = de + I[i]
                ueq = m * (ddPd[i] + (kf / m) * Y[6 + i] - G[i] - A[i])
                up[i] = ueq + sw(i)
        # 3. eq. (2) with the thrust floor, max tilt, command filter
        ux, uy, uz = up
        if uz < floor:
            uz = floor
            events['thrust_floor'] += 1
        u1 = math.sqrt(ux * ux + uy * uy + uz * uz)
        sps, cps = math.sin(psid), math.cos(psid)
        arg = (ux * sps - uy * cps) / u1
        if arg > 1.0 or arg < -1.0:
            events['asin_clamp'] += 1
            arg = 1.0 if arg > 1.0 else -1.0
        phr = math.asin(arg)
        thr = math.atan((ux * cps + uy * sps) / uz)
        if max_tilt is not None:
            if abs(phr) > max_tilt:
                phr = math.copysign(max_tilt, phr)
                events['max_tilt_phi'] += 1
            if abs(thr) > max_tilt:
                thr = math.copysign(max_tilt, thr)
                events['max_tilt_theta'] += 1
        raw = (phr, thr)
        if k == 0:
            fp = [phr, thr]
            fq = [0.0, 0.0]
        fdd = [wn * wn * (raw[j] - fp[j]) - 2.0 * zeta * wn * fq[j] for j in range(2)]
        Thd = (fp[0], fp[1], psid)
        dThd = (fq[0], fq[1], dpsid)
        ddThd = (fdd[0], fdd[1], ddpsid)
        # 4. attitude loop
        Om = Y[9:12]
        p_, q_, r_ = Om
        cross = (q_ * r_ * (Jz - Jy), p_ * r_ * (Jx - Jz), p_ * q_ * (Jy - Jx))  # Ω × JΩ
        J3 = (Jx, Jy, Jz)
        ua = [0.0, 0.0, 0.0]
        for j in range(3):
            i = 3 + j
            e = Y[i] - Thd[j]
            de = Om[j] - dThd[j]
            if ctype == 'pid':
                acc = ddThd[j] - sc.kp[i] * e - sc.kd[i] * de - sc.ki[i] * ie[i]
                ua[j] = J3[j] * acc + cross[j] + kr * Om[j]
                A[i] = e
            else:
                A[i] = b1[i] * sig(e, a1) + b2[i] * sig(de, a2) + b3[i] * e
                s[i] = de + I[i]
                ueq = J3[j] * ddThd[j] + cross[j] + kr * Om[j] - J3[j] * A[i]
                ua[j] = ueq + sw(i)
        U = (u1, ua[0], ua[1], ua[2])
        if not all(isfinite(v) for v in U):
            status, div_t, div_reason = 'diverged', t, 'non-finite input'
            break
        # 4b. allocation (docs/realistic-world.md#rotors-and-motors): rotor thrust commands; actual thrusts at t_k
        if rotors is not None:
            if rotors.saturated(U):
                n_sat += 1
                rot_sat = True
            fcmd = rotors.allocate(U)
            falloc = fcmd
            if scale is not None:   # docs/realistic-world.md#faults thrust_limit: the motors' ceiling after the allocation
                fcmd = [min(v, scale * rotors.fmax) for v in fcmd]
            if k == 0:
                rotors.start(fcmd)
            fk = [eff[j] * v for j, v in enumerate(rotors.thrusts())]
            for j in range(4):
                f_hist[j].append(fk[j])
        # metrics bookkeeping (every sample)
        tilt = math.degrees(math.acos(max(-1.0, min(1.0, math.cos(X[3]) * math.cos(X[4])))))
        tilt_max = tilt if tilt_max is None else max(tilt_max, tilt)
        ep_norm.append(epn)
        for i in range(3):
            e_abs[i].append(ep[i])
        for j in range(3):
            e_abs[3 + j].append(X[3 + j] - Thd[j])
        for j in range(4):
            u_hist[j].append(U[j])
        # 5. log row k
        if k % sc.decimation == 0 or log_all:
            row = [t] + list(X) + list(Pd) + [Thd[0], Thd[1], psid, epn, tilt] + list(U)
            row += list(s) if has_s else [None] * 6
            row += (list(lam1) + list(lam2)) if has_lam else [None] * 12
            row += [phr, thr, ux, uy, uz]
            if wind is not None:
                row += list(w)
            if rotors is not None:
                row += fk + list(rotors.wrench(falloc)) + list(rotors.wrench(fk))
            if sensors is not None:
                row += list(Y)
            rows.append(row)
        # 6. integrate the plant with U held
        upos = (ux, uy, uz)
        for j in range(nsub):
            Uj = rotors.substep(fcmd, h, eff) if rotors is not None else U
            X = rk4(t + j * h, X, Uj, upos, h, w)
        if noise:
            if noise_pattern == 0:
                X = [X[i] * (1.0 + noise * ((k + i) % 3 - 1)) for i in range(12)]
            else:
                X = [X[i] * (1.0 + noise * 0.5 * ((7 * k + 3 * i) % 5 - 2))
                     for i in range(12)]
        # 7. controller state updates (forward Euler); docs/controller.md#anti-windup: a saturated sample
        limited = sum(events.values()) > ev_before or rot_sat
        if limited:
            n_limited += 1
        frozen = freeze_on and limited
        if ctype == 'pid':
            if not frozen:
                for i in range(6):
                    ie[i] += Ts * A[i]
        else:
            for i in range(6):
                I[i] += Ts * A[i]
            if ctype in ('astsmc', 'stsmc') and not frozen:
                for i in range(6):
                    if literal and ctype == 'astsmc':
                        zst[i] += Ts * sign(s[i])
                    else:
                        zst[i] += -Ts * lam2[i] * sign(s[i])
            if ctype == 'astsmc':
                if lam2_max is None:
                    lam2_max = list(lam2)
                for i in range(6):
                    lam2_max[i] = max(lam2_max[i], lam2[i])
                    if dual or barrier:
                        lam1_max[i] = max(lam1_max[i], lam1[i])
                    if dual:
                        if not frozen:
                            sg = sign(s[i])
                            delta = Lst[i] - abs(ubar[i]) / sc.dl_alpha - sc.dl_margin[i]
                            ubar[i] = ubar[i] + (Ts / sc.dl_tau) * (Lst[i] * sg - ubar[i])
                            Ln = Lst[i] - Ts * (sc.dl_r0[i] + rr[i]) * sign(delta)
                            Lst[i] = min(max(Ln, sc.dl_l_min[i]), sc.dl_l_max[i])
                            rr[i] = min(rr[i] + Ts * sc.dl_gamma[i] * abs(delta), sc.dl_r_max[i])
                        continue
                    if barrier:
                        if reaching[i]:
                            if not frozen:
                                Lst[i] = min(Lst[i] + Ts * sc.br_k_reach[i] * abs(s[i]),
                                             sc.br_l_max[i])
                            if abs(s[i]) <= sc.br_width[i] / 2.0:
                                reaching[i] = False
                        continue
                    if frozen:
                        continue
                    if shtessel:
                        if lam1[i] > sc.lambda1_min[i]:
                            rate = lam1_rate_base[i] * sign(abs(s[i]) - sc.mu[i])
                        else:
                            rate = sc.eta[i]
                    else:
                        rate = lam1_rate_base[i] if abs(s[i]) > sc.mu[i] else 0.0
                    lam1[i] += Ts * rate
                    lam1_max[i] = max(lam1_max[i], lam1[i])
        for j in range(2):
            fp[j], fq[j] = fp[j] + Ts * fq[j], fq[j] + Ts * fdd[j]

    if status == 'ok' and check_final:
        # X_N (after the last sample) against P_d(t_N); rows / metrics are unaffected
        t = N * Ts
        Pd = ref(t)[0]
        epn = math.sqrt(sum((X[i] - Pd[i]) ** 2 for i in range(3)))
        if not all(isfinite(v) for v in X):
            status, div_t, div_reason = 'diverged', t, 'non-finite state'
        elif epn > 1e3:
            status, div_t, div_reason = 'diverged', t, 'position error > 1e3 m'
        elif any(abs(X[i]) > 10.0 for i in (3, 4, 5)):
            status, div_t, div_reason = 'diverged', t, '|angle| > 10 rad'
    res = Result()
    res.columns = columns_for(sc)
    res.rows = rows
    res.status = status
    res.divergence_time = div_t
    res.divergence_reason = div_reason
    res.events = events
    res.samples = N
    res.samples_run = len(ep_norm)
    res.final_state = X
    # metrics (docs/metrics.md#outputs-of-a-run)
    band = sc.settle_band
    n = len(ep_norm)

    def settle(vals):
        last_bad = -1
        for k in range(n - 1, -1, -1):
            if vals[k] > band:
                last_bad = k
                break
        if last_bad == n - 1:
            return None
        return (last_bad + 1) * Ts

    met = {'settling_time': settle(ep_norm) if n else None, 'axes': {}}
    k0 = next((k for k in range(n) if k * Ts >= sc.steady_after), None)
    for i, a in enumerate(AXES):
        ea = [abs(v) for v in e_abs[i]]
        st = ea[k0:] if k0 is not None else []
        met['axes'][a] = {
            'settling_time': settle(ea) if n else None,
            'rmse': math.sqrt(sum(v * v for v in ea) / n) if n else None,
            'iae': sum(ea) * Ts,
            'itae': sum(k * Ts * v for k, v in enumerate(ea)) * Ts,
            'rmse_steady': math.sqrt(sum(v * v for v in st) / len(st)) if st else None,
            'max_abs_steady': max(st) if st else None,
        }
    simt = n * Ts
    met['chattering'] = {}
    met['energy'] = {}
    for j in range(4):
        u = u_hist[j]
        tv = sum(abs(u[k + 1] - u[k]) for k in range(len(u) - 1))
        met['chattering']['u%d' % (j + 1)] = tv / simt if simt > 0 else None
        met['energy']['u%d' % (j + 1)] = sum(v * v for v in u) * Ts
    met['max_tilt_deg'] = tilt_max
    if rotors is not None:
        met['saturation_share'] = n_sat / n if n else None
        met['rotor_chattering'] = {}
        for j in range(4):
            fh = f_hist[j]
            tv = sum(abs(fh[k + 1] - fh[k]) for k in range(len(fh) - 1))
            met['rotor_chattering']['f%d' % (j + 1)] = tv / simt if simt > 0 else None
    met['limited_share'] = n_limited / n if n else None
    res.faults = [{'type': fl['type'], 'active_from': fault_on[i], 'active_until': fault_off[i]}
                  for i, fl in enumerate(faults)]
    if ctype == 'astsmc' and (dual or barrier):
        # docs/controller.md#adaptive-integral-gain final gains: a0 sqrt(L_N), L_N; an entered barrier axis: those of sample N-1
        l1f, l2f = [], []
        for i in range(6):
            if barrier and not reaching[i] and n:
                l1f.append(lam1[i])
                l2f.append(Lk[i])
            else:
                l1f.append(a0[i] * math.sqrt(Lst[i]))
                l2f.append(Lst[i])
        met['lambda1_final'] = dict(zip(AXES, l1f))
        met['lambda2_final'] = dict(zip(AXES, l2f))
        met['lambda1_max'] = dict(zip(AXES, [max(a, b) for a, b in zip(lam1_max, l1f)]))
        met['lambda2_max'] = dict(zip(AXES, [max(a, b) for a, b in
                                             zip(lam2_max or l2f, l2f)]))
    elif ctype == 'astsmc':
        met['lambda1_final'] = dict(zip(AXES, lam1))
        met['lambda1_max'] = dict(zip(AXES, lam1_max))
        lam2_fin = [sc.chi[i] + sc.epsilon[i] ** 2 / 4.0 + lam1[i] * sc.epsilon[i] / 4.0
                    for i in range(6)]
        met['lambda2_final'] = dict(zip(AXES, lam2_fin))
        met['lambda2_max'] = dict(zip(AXES, [max(a, b) for a, b in
                                             zip(lam2_max or lam2_fin, lam2_fin)]))
    res.metrics = met
    return res


def write_csv(res, path):
    with open(path, 'w') as f:
        f.write(','.join(res.columns) + '\n')
        for row in res.rows:
            f.write(','.join('' if v is None else repr(v) for v in row) + '\n')


def main(argv):
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('scenario')
    ap.add_argument('--csv')
    ap.add_argument('--summary')
    a = ap.parse_args(argv)
    sc = load_scenario(a.scenario)
    res = simulate(sc)
    if a.csv:
        write_csv(res, a.csv)
    summ = {'status': res.status, 'divergence_time': res.divergence_time,
            'divergence_reason': res.divergence_reason, 'events': res.events,
            'samples': res.samples, 'samples_run': res.samples_run,
            'metrics': res.metrics}
    txt = json.dumps(summ, indent=2)
    if a.summary:
        with open(a.summary, 'w') as f:
            f.write(txt + '\n')
    else:
        print(txt)
    return 0 if res.status == 'ok' else 3


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
