#!/usr/bin/env python3
"""The pieces of the reference's world (spec_reference.py): reference trajectories, the
disturbance, Philox4x32-10 streams, wind (docs/realistic-world.md#wind), rotors and motors
(docs/realistic-world.md#rotors-and-motors), sensors (docs/realistic-world.md#sensors) and the
plant they make up (docs/model.md)."""
import math

from ref_scenario import _get

# ----------------------------------------------------------------------------------------
# Reference trajectories (docs/scenario-reference.md#trajectories): returns (Pd, dPd, ddPd, psi, dpsi, ddpsi)
# ----------------------------------------------------------------------------------------

def make_reference(sc):
    r = sc.ref
    A, W, P0 = sc.yaw_amp, sc.yaw_omega, sc.yaw_offset

    def yaw(t):
        if sc.yaw_type == 'constant':
            return P0, 0.0, 0.0
        s, c = math.sin(W * t), math.cos(W * t)
        return P0 + A * s, A * W * c, -A * W * W * s

    if sc.ref_type == 'helix':
        cx, cy = [float(a) for a in _get(r, 'center', [0, 0])]
        rad = float(_get(r, 'radius', 1.0))
        w = float(_get(r, 'omega', 0.5))
        z0 = float(_get(r, 'z0', 1.0))
        vz = float(_get(r, 'climb_rate', 0.1))

        def ref(t):
            c, s = math.cos(w * t), math.sin(w * t)
            return ((cx + rad * c, cy + rad * s, z0 + vz * t),
                    (-rad * w * s, rad * w * c, vz),
                    (-rad * w * w * c, -rad * w * w * s, 0.0)) + yaw(t)
    elif sc.ref_type == 'lemniscate':
        cx, cy = [float(a) for a in _get(r, 'center', [0, 0])]
        a = float(_get(r, 'amplitude', 1.0))
        w = float(_get(r, 'omega', 0.5))
        z0 = float(_get(r, 'z0', 1.0))

        def ref(t):
            s1, c1 = math.sin(w * t), math.cos(w * t)
            s2, c2 = math.sin(2 * w * t), math.cos(2 * w * t)
            return ((cx + a * s1, cy + 0.5 * a * s2, z0),
                    (a * w * c1, a * w * c2, 0.0),
                    (-a * w * w * s1, -2.0 * a * w * w * s2, 0.0)) + yaw(t)
    else:
        pos = tuple(float(v) for v in _get(r, 'position', [0, 0, 1]))

        def ref(t):
            return (pos, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)) + yaw(t)
    return ref


# ----------------------------------------------------------------------------------------
# Disturbance (docs/model.md#disturbances) and plant (docs/model.md#equations-of-motion)
# ----------------------------------------------------------------------------------------

def make_disturbance(sc):
    sines, steps = sc.sines, sc.steps
    sin = math.sin

    def dist(t):
        d = [0.0] * 6
        for a, w, p, b in sines:
            for i in range(6):
                d[i] += a[i] * sin(w[i] * t + p[i]) + b[i]
        for off, ton, toff in steps:
            for i in range(6):
                if ton[i] <= t < toff[i]:
                    d[i] += off[i]
        return d
    return dist


# ----------------------------------------------------------------------------------------
# Randomness (docs/realistic-world.md#random-numbers): Philox4x32-10 (Random123), the project's Box–Muller
# ----------------------------------------------------------------------------------------

_PH_M0, _PH_M1 = 0xD2511F53, 0xCD9E8D57
_PH_W0, _PH_W1 = 0x9E3779B9, 0xBB67AE85
_M32 = 0xFFFFFFFF

# Random123 known-answer vectors (tests/kat_vectors: "philox4x32 10 CTR KEY EXPECTED")
PHILOX_KAT = (((0, 0, 0, 0), (0, 0), (0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8)),
              ((_M32,) * 4, (_M32, _M32), (0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd)),
              ((0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344), (0xa4093822, 0x299f31d0),
               (0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1)))


def philox4x32_10(ctr, key):
    """Philox4x32 with 10 rounds: ctr 4 uint32, key 2 uint32 -> 4 uint32."""
    c0, c1, c2, c3 = ctr
    k0, k1 = key
    for r in range(10):
        if r:
            k0 = (k0 + _PH_W0) & _M32
            k1 = (k1 + _PH_W1) & _M32
        p0 = _PH_M0 * c0
        p1 = _PH_M1 * c2
        c0, c1, c2, c3 = (p1 >> 32) ^ c1 ^ k0, p1 & _M32, (p0 >> 32) ^ c3 ^ k1, p0 & _M32
    return c0, c1, c2, c3


# stream ids (the project's convention)
STREAM_TURB = {'u': 1, 'v': 2, 'w': 3}
STREAM_NOISE = {'position': 4, 'velocity': 5, 'attitude': 6, 'rates': 7}
STREAM_BIAS = {'position': 8, 'velocity': 9, 'attitude': 10, 'rates': 11}
_TWO_M32 = 2.0 ** -32
_TWO_PI = 2.0 * math.pi


def normals(seed, k, stream):
    """Four standard normals of counter (k, stream) under key = seed."""
    r = philox4x32_10((k & _M32, (k >> 32) & _M32, stream, 0), (seed & _M32, seed >> 32))
    u0, u1, u2, u3 = [(v + 0.5) * _TWO_M32 for v in r]
    a = math.sqrt(-2.0 * math.log(u0))
    b = math.sqrt(-2.0 * math.log(u2))
    return (a * math.cos(_TWO_PI * u1), a * math.sin(_TWO_PI * u1),
            b * math.cos(_TWO_PI * u3), b * math.sin(_TWO_PI * u3))


# ----------------------------------------------------------------------------------------
# Wind (docs/realistic-world.md#wind): mean + 1-cosine gusts + Dryden turbulence, w_k at t_k
# ----------------------------------------------------------------------------------------

def gust_shape(tau, rise, hold, fall):
    if tau < 0.0:
        return 0.0
    if tau < rise:
        return (1.0 - math.cos(math.pi * tau / rise)) / 2.0
    if tau < rise + hold:
        return 1.0
    if tau < rise + hold + fall:
        return (1.0 + math.cos(math.pi * (tau - rise - hold) / fall)) / 2.0
    return 0.0


def _series_tail(x, n0):
    """sum_{n >= n0} x^n / n! (x >= 0, small)."""
    term = 1.0
    for n in range(1, n0 + 1):
        term *= x / n
    tot = 0.0
    n = n0
    while True:
        tot += term
        n += 1
        term *= x / n
        if term <= 1e-18 * tot:
            return tot


def dryden_qd_brackets(y):
    """The brackets of the closed-form Q_d (docs/realistic-world.md#wind), y = beta*Ts, x = 2y:
    b1 = 1 - e^(-x)(1 + x + x^2/2) = e^(-x) sum_{n>=3} x^n/n!   (the series for x < 1:
         no cancellation; Q11 = b1/(4 beta^3) is ~ (2/3) y^3 / beta^3 at 1 ms)
    b2 = 1 - e^(-x)(1 - x + x^2/2) = -expm1(-x) + e^(-x)(x - x^2/2)   (leading term 2x; the
         remaining cancellation is benign).  Q22 = b2/(4 beta)."""
    x = 2.0 * y
    ex = math.exp(-x)
    if x < 1.0:
        b1 = ex * _series_tail(x, 3)
    else:
        b1 = 1.0 - ex * (1.0 + x + 0.5 * x * x)
    b2 = -math.expm1(-x) + ex * (x - 0.5 * x * x)
    return b1, b2


class Dryden:
    """MIL-F-8785C low-altitude Dryden, exact discretization at Ts (docs/realistic-world.md#wind), streams 1-3."""

    def __init__(self, sc):
        Ts = sc.Ts
        self.seed = sc.seed
        h = max(sc.turb_altitude / 0.3048, 10.0)
        base = 0.177 + 0.000823 * h
        Lu = h / base ** 1.2 * 0.3048
        Lw = h * 0.3048
        sw = 0.1 * sc.w20
        su = sw / base ** 0.4
        mean = sc.wind_mean
        if sc.turb_airspeed is not None:
            V = sc.turb_airspeed
        else:
            V = max(math.sqrt(mean[0] ** 2 + mean[1] ** 2 + mean[2] ** 2), 1.0)
        if sc.turb_heading is not None:
            H = sc.turb_heading
        elif mean[0] == 0.0 and mean[1] == 0.0:
            H = 0.0
        else:
            H = math.atan2(mean[1], mean[0])
        self.V, self.heading, self.h_ft = V, H, h
        self.cH, self.sH = math.cos(H), math.sin(H)
        self.sigma = {'u': su, 'v': su, 'w': sw}
        self.tau = {'u': Lu / V, 'v': Lu / V, 'w': Lw / V}
        # u: first order
        tu = self.tau['u']
        self.a_u = math.exp(-Ts / tu)
        self.g_u = su * math.sqrt(-math.expm1(-2.0 * Ts / tu))
        # v, w: second order
        self.v2 = {}
        for c in ('v', 'w'):
            tau = self.tau[c]
            beta = 1.0 / tau
            y = beta * Ts
            E = math.exp(-y)
            Phi = (E * (1.0 + y), E * Ts, -E * beta * y, E * (1.0 - y))
            b1, b2 = dryden_qd_brackets(y)
            q11 = b1 / (4.0 * beta ** 3)
            q12 = math.exp(-2.0 * y) * Ts * Ts / 2.0
            q22 = b2 / (4.0 * beta)
            l11 = math.sqrt(q11)
            l21 = q12 / l11
            l22 = math.sqrt(q22 - l21 * l21)
            sig = self.sigma[c]
            self.v2[c] = {'Phi': Phi, 'L': (l11, l21, l22),
                          'P0': (math.sqrt(1.0 / (4.0 * beta ** 3)),
                                 math.sqrt(1.0 / (4.0 * beta))),
                          'C': (sig * math.sqrt(tau) * beta * beta,
                                sig * math.sqrt(tau) * math.sqrt(3.0) * beta),
                          'Q': (q11, q12, q22)}
        self.k = -1
        self.xu = 0.0
        self.xi = {'v': [0.0, 0.0], 'w': [0.0, 0.0]}

    def next(self):
        """Advance to the next sample index k (0, 1, ...); returns (u, v, w) at k."""
        self.k += 1
        k = self.k
        n = normals(self.seed, k, STREAM_TURB['u'])
        if k == 0:
            self.xu = self.sigma['u'] * n[0]
        else:
            self.xu = self.a_u * self.xu + self.g_u * n[0]
        out = [self.xu]
        for c in ('v', 'w'):
            d = self.v2[c]
            n = normals(self.seed, k, STREAM_TURB[c])
            xi = self.xi[c]
            if k == 0:
                xi[0] = d['P0'][0] * n[0]
                xi[1] = d['P0'][1] * n[1]
            else:
                P = d['Phi']
                l11, l21, l22 = d['L']
                x1 = P[0] * xi[0] + P[1] * xi[1] + l11 * n[0]
                x2 = P[2] * xi[0] + P[3] * xi[1] + l21 * n[0] + l22 * n[1]
                xi[0], xi[1] = x1, x2
            out.append(d['C'][0] * xi[0] + d['C'][1] * xi[1])
        return out

    def world(self, uvw):
        u, v, w = uvw
        return (u * self.cH - v * self.sH, u * self.sH + v * self.cH, w)


class Wind:
    def __init__(self, sc):
        self.mean = list(sc.wind_mean)
        self.profile_times = sc.profile_times
        self.profile_values = sc.profile_values
        self.gusts = sc.gusts
        self.dryden = Dryden(sc) if sc.turb_model == 'dryden' else None

    def profile(self, t):
        """The profile at t: held outside [t_0, t_n], linear between the knots."""
        ts, vs = self.profile_times, self.profile_values
        if t <= ts[0]:
            return list(vs[0])
        if t >= ts[-1]:
            return list(vs[-1])
        i = max(j for j in range(len(ts)) if ts[j] <= t)
        return [vs[i][c] + ((vs[i + 1][c] - vs[i][c]) / (ts[i + 1] - ts[i])) * (t - ts[i])
                for c in range(3)]

    def at_sample(self, t):
        """w_k at t_k = t; must be called once per sample, in order."""
        w = list(self.mean)
        if self.profile_times:
            p = self.profile(t)
            for i in range(3):
                w[i] += p[i]
        for t0, rise, hold, fall, amp in self.gusts:
            gs = gust_shape(t - t0, rise, hold, fall)
            for i in range(3):
                w[i] += amp[i] * gs
        if self.dryden is not None:
            tw = self.dryden.world(self.dryden.next())
            for i in range(3):
                w[i] += tw[i]
        return w


# ----------------------------------------------------------------------------------------
# Actuators (docs/realistic-world.md#rotors-and-motors): allocation (clip | px4 sequential desaturation) and motor lag
# ----------------------------------------------------------------------------------------

class Rotors:
    def __init__(self, sc):
        self.k_eta = sc.k_eta
        c = sc.c_tau
        self.c = c
        self.layout = sc.layout
        self.fmin = sc.k_eta * sc.speed_min ** 2
        self.fmax = sc.k_eta * sc.speed_max ** 2
        self.tau = sc.motor_tau
        self.px4 = sc.allocation == 'px4'
        if sc.layout == 'x':
            a = sc.arm / math.sqrt(2.0)
            self.a = a
            # rows of B (u1..u4 as functions of f1..f4)
            self.B = ((1.0, 1.0, 1.0, 1.0), (a, -a, -a, a), (-a, -a, a, a), (c, -c, c, -c))
            # columns of B^-1
            self.vT = (0.25, 0.25, 0.25, 0.25)
            self.vR = tuple(s / (4.0 * a) for s in (1, -1, -1, 1))
            self.vP = tuple(s / (4.0 * a) for s in (-1, -1, 1, 1))
        else:
            l = sc.arm
            self.a = l
            self.B = ((1.0, 1.0, 1.0, 1.0), (0.0, l, 0.0, -l), (-l, 0.0, l, 0.0),
                      (c, -c, c, -c))
            self.vT = (0.25, 0.25, 0.25, 0.25)
            self.vR = (0.0, 1.0 / (2.0 * l), 0.0, -1.0 / (2.0 * l))
            self.vP = (-1.0 / (2.0 * l), 0.0, 1.0 / (2.0 * l), 0.0)
        self.vY = tuple(s / (4.0 * c) for s in (1, -1, 1, -1))
        self.omega = None

    def binv(self, U):
        u1, u2, u3, u4 = U
        return [self.vT[i] * u1 + self.vR[i] * u2 + self.vP[i] * u3 + self.vY[i] * u4
                for i in range(4)]

    def wrench(self, f):
        return tuple(sum(self.B[r][i] * f[i] for i in range(4)) for r in range(4))

    def saturated(self, U):
        return any(v < self.fmin or v > self.fmax for v in self.binv(U))

    def gain(self, f, v, fmax):
        vmax = max(abs(x) for x in v)
        kmin = kmax = 0.0
        for i in range(4):
            if abs(v[i]) < 0.2 * vmax:
                continue
            if f[i] < self.fmin:
                k = (self.fmin - f[i]) / v[i]
            elif f[i] > fmax:
                k = (fmax - f[i]) / v[i]
            else:
                continue
            kmin = min(kmin, k)
            kmax = max(kmax, k)
        return kmin + kmax

    def desat(self, f, v, reduce_only=False, fmax=None):
        fmax = self.fmax if fmax is None else fmax
        k = self.gain(f, v, fmax)
        if reduce_only and k > 0:
            return
        for i in range(4):
            f[i] += k * v[i]
        k = 0.5 * self.gain(f, v, fmax)
        for i in range(4):
            f[i] += k * v[i]

    def allocate(self, U):
        """Rotor thrust commands f (after the limits) for the wrench U."""
        if not self.px4:
            f = self.binv(U)
        else:
            u1, u2, u3, u4 = U
            f = self.binv((u1, u2, u3, 0.0))
            self.desat(f, self.vT, True)
            self.desat(f, self.vR)
            self.desat(f, self.vP)
            for i in range(4):
                f[i] += self.vY[i] * u4
            self.desat(f, self.vY, fmax=self.fmax + 0.15 * (self.fmax - self.fmin))
            self.desat(f, self.vT, True)
        return [min(max(v, self.fmin), self.fmax) for v in f]

    def thrusts(self):
        return [self.k_eta * w * w for w in self.omega]

    def start(self, fcmd):
        self.omega = [math.sqrt(v / self.k_eta) for v in fcmd]

    def substep(self, fcmd, h, eff=(1.0, 1.0, 1.0, 1.0)):
        """Advance the motors over a substep of length h; returns U_act for it (a rotor
        fault of docs/realistic-world.md#faults scales the delivered thrust by its effectiveness)."""
        wc = [math.sqrt(v / self.k_eta) for v in fcmd]
        if self.tau > 0:
            e = math.exp(-h / self.tau)
            self.omega = [wc[i] + (self.omega[i] - wc[i]) * e for i in range(4)]
        else:
            self.omega = wc
        return self.wrench([eff[i] * v for i, v in enumerate(self.thrusts())])


# ----------------------------------------------------------------------------------------
# Sensors (docs/realistic-world.md#sensors)
# ----------------------------------------------------------------------------------------

SENSOR_SLICES = {'position': 0, 'attitude': 3, 'velocity': 6, 'rates': 9}


def sensor_index(k, ns, nd):
    """Index j of the measurement the controller sees at sample k (docs/realistic-world.md#sensors)."""
    return ns * (max(k - nd, 0) // ns)


class Sensors:
    def __init__(self, sc):
        self.seed = sc.seed
        self.ch = []
        for name, (std, bias, rate, delay) in sc.sens.items():
            ns_f = 1.0 / (rate * sc.Ts)
            ns = int(round(ns_f))
            nd_f = delay / sc.Ts
            nd = int(round(nd_f))
            if ns < 1 or abs(ns_f - ns) > 1e-9 * ns or nd < 0 or abs(nd_f - nd) > 1e-9 * max(nd, 1):
                raise ValueError('sensors.%s: rate/delay not a whole number of samples' % name)
            nb = normals(self.seed, 0, STREAM_BIAS[name])
            b = [bias * nb[i] for i in range(3)]
            self.ch.append((name, SENSOR_SLICES[name], std, b, ns, nd))
        self.hist = []
        self.cache = {}

    def measure(self, k, X):
        """Y_k; X = X_k; must be called for k = 0, 1, ... in order."""
        self.hist.append(list(X))
        Y = [0.0] * 12
        for name, i0, std, b, ns, nd in self.ch:
            j = sensor_index(k, ns, nd)
            key = (name, j)
            if key not in self.cache:
                n = normals(self.seed, j, STREAM_NOISE[name])
                Xj = self.hist[j]
                self.cache[key] = [Xj[i0 + i] + b[i] + std * n[i] for i in range(3)]
            Y[i0:i0 + 3] = self.cache[key]
        return Y


def make_plant(sc, variant=0):
    m, kf, kr, g = sc.m, sc.kf, sc.kr, sc.g
    Ix, Iy, Iz = sc.J
    dist = make_disturbance(sc)
    attitude = sc.coupling == 'attitude'
    cos, sin = math.cos, math.sin

    def f(t, X, U, upos, w):
        x, y, z, ph, th, ps, vx, vy, vz, p, q, r = X
        u1, u2, u3, u4 = U
        d = dist(t)
        if attitude:
            cph, sph = cos(ph), sin(ph)
            cth, sth = cos(th), sin(th)
            cps, sps = cos(ps), sin(ps)
            ux = u1 * (cph * sth * cps + sph * sps)
            uy = u1 * (cph * sth * sps - sph * cps)
            uz = u1 * cph * cth
        else:
            ux, uy, uz = upos
        if w is not None:
            # docs/realistic-world.md#wind: drag on the air-relative velocity, m v' = -k_f (v - w) + u + m d
            return (vx, vy, vz, p, q, r,
                    -kf * (vx - w[0]) / m + ux / m + d[0],
                    -kf * (vy - w[1]) / m + uy / m + d[1],
                    -kf * (vz - w[2]) / m + uz / m - g + d[2],
                    (u2 + q * r * (Iy - Iz) - kr * p) / Ix + d[3],
                    (u3 + p * r * (Iz - Ix) - kr * q) / Iy + d[4],
                    (u4 + p * q * (Ix - Iy) - kr * r) / Iz + d[5])
        return (vx, vy, vz, p, q, r,
                -kf * vx / m + ux / m + d[0],
                -kf * vy / m + uy / m + d[1],
                -kf * vz / m + uz / m - g + d[2],
                (u2 + q * r * (Iy - Iz) - kr * p) / Ix + d[3],
                (u3 + p * r * (Iz - Ix) - kr * q) / Iy + d[4],
                (u4 + p * q * (Ix - Iy) - kr * r) / Iz + d[5])

    def rk4(t, X, U, upos, h, w=None):
        k1 = f(t, X, U, upos, w)
        X2 = [X[i] + 0.5 * h * k1[i] for i in range(12)]
        k2 = f(t + 0.5 * h, X2, U, upos, w)
        X3 = [X[i] + 0.5 * h * k2[i] for i in range(12)]
        k3 = f(t + 0.5 * h, X3, U, upos, w)
        X4 = [X[i] + h * k3[i] for i in range(12)]
        k4 = f(t + h, X4, U, upos, w)
        if variant:
            # the same RK4 with the final combination rounded differently (used only to
            # measure how sensitive a scenario is to rounding, see crosscheck.py)
            h6, h3 = h / 6.0, h / 3.0
            return [((X[i] + h6 * k1[i]) + h3 * k2[i]) + (h3 * k3[i] + h6 * k4[i])
                    for i in range(12)]
        return [X[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                for i in range(12)]
    return rk4
