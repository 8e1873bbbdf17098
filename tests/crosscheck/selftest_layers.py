#!/usr/bin/env python3
"""Unit checks of the layers of spec_reference.py (docs/realistic-world.md#wind wind, docs/realistic-world.md#rotors-and-motors actuators,
docs/realistic-world.md#sensors sensors, docs/realistic-world.md#random-numbers randomness) on their own, without the C++.

    python3 tests/crosscheck/selftest_layers.py [--long]

The fast checks (also run by crosscheck.py before any comparison): Philox4x32-10
known-answer vectors of Random123; Box–Muller on (r + 0.5)·2^-32; the Dryden
discretization (Φ against a series matrix exponential, Q_d against a 50-digit evaluation
of P∞ − Φ P∞ Φᵀ, stationarity P∞ = Φ P∞ Φᵀ + Q_d, the discrete output autocorrelation
against the continuous e^(−t/τ) and e^(−t/τ)(1 − t/(2τ)) at several lags, output
variance σ², MIL-F-8785C scale lengths); the 1-cosine gust; px4 sequential
desaturation hand cases (X and plus); the motor lag; the sensor index formula.
--long adds Monte Carlo checks of the whole generator: stationary variance σ² of u, v, w
over many seeds at k = 0 and along long records, the autocorrelation, and the one-sided
PSD against G_u(f), G_v(f) (averaged periodograms, in octave bands).
"""
import decimal
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import spec_reference as R  # noqa: E402

FAILS = []


def check(cond, what):
    if not cond:
        FAILS.append(what)
        print('  FAIL: ' + what)


def close(a, b, rel=1e-12, abs_=0.0):
    return abs(a - b) <= max(abs_, rel * max(abs(a), abs(b)))


def scenario(**over):
    d = {'duration': 1.0, 'disturbance': []}
    for k, v in over.items():
        cur = d
        parts = k.split('__')
        for p in parts[:-1]:
            cur = cur.setdefault(p, {})
        cur[parts[-1]] = v
    return R.Scenario(d)


# ----------------------------------------------------------------------------------------

def test_philox():
    for ctr, key, want in R.PHILOX_KAT:
        got = R.philox4x32_10(ctr, key)
        check(tuple(got) == tuple(want), 'philox KAT %s %s: %s != %s' % (
            ctr, key, ' '.join('%08x' % v for v in got), ' '.join('%08x' % v for v in want)))
    # Box–Muller by hand for one counter
    seed, k, st = 0x123456789abcdef0, 5, 7
    r = R.philox4x32_10((k, 0, st, 0), (seed & 0xffffffff, seed >> 32))
    u = [(v + 0.5) / 4294967296.0 for v in r]
    n = R.normals(seed, k, st)
    want = (math.sqrt(-2 * math.log(u[0])) * math.cos(2 * math.pi * u[1]),
            math.sqrt(-2 * math.log(u[0])) * math.sin(2 * math.pi * u[1]),
            math.sqrt(-2 * math.log(u[2])) * math.cos(2 * math.pi * u[3]),
            math.sqrt(-2 * math.log(u[2])) * math.sin(2 * math.pi * u[3]))
    check(all(close(a, b, 1e-15) for a, b in zip(n, want)), 'box-muller by hand')
    # counter layout: k >= 2^32 goes to the second word
    check(R.normals(1, 2 ** 32 + 3, 4) != R.normals(1, 3, 4), 'counter high word used')
    # uniforms are strictly inside (0, 1)
    check(0 < (0 + 0.5) * 2.0 ** -32 and (0xffffffff + 0.5) * 2.0 ** -32 < 1, 'uniform range')


def _expm_series(A, t, terms=60):
    """exp(A t) of a 2x2 matrix by its power series with scaling and squaring
    (independent of the closed form)."""
    nrm = max(abs(A[i][j]) for i in range(2) for j in range(2)) * t
    sq = max(0, int(math.ceil(math.log2(nrm))) + 1) if nrm > 0.5 else 0
    t = t / 2 ** sq
    res = [[1.0, 0.0], [0.0, 1.0]]
    term = [[1.0, 0.0], [0.0, 1.0]]
    for n in range(1, terms):
        term = [[sum(term[i][l] * A[l][j] * t / n for l in range(2)) for j in range(2)]
                for i in range(2)]
        res = [[res[i][j] + term[i][j] for j in range(2)] for i in range(2)]
    for _ in range(sq):
        res = [[sum(res[i][l] * res[l][j] for l in range(2)) for j in range(2)]
               for i in range(2)]
    return res


def _qd_exact(beta, Ts):
    """P∞ − Φ P∞ Φᵀ in 60-digit decimal arithmetic."""
    D = decimal.Decimal
    with decimal.localcontext() as ctx:
        ctx.prec = 60
        b, T = D(beta), D(Ts)
        y = b * T
        E = (-y).exp()
        P = [[E * (1 + y), E * T], [-E * b * y, E * (1 - y)]]
        P11, P22 = 1 / (4 * b ** 3), 1 / (4 * b)
        M = [[P[i][0] * P11 * P[j][0] + P[i][1] * P22 * P[j][1] for j in range(2)]
             for i in range(2)]
        return float(P11 - M[0][0]), float(-M[0][1]), float(P22 - M[1][1])


def test_dryden_discretization():
    for alt, V, Ts in ((3.0, 2.0, 0.001), (3.0, 1.0, 0.001), (20.0, 5.0, 0.001),
                       (100.0, 15.0, 0.002), (2.0, 40.0, 0.05), (10.0, 300.0, 0.5)):
        sc = scenario(sample_time=Ts, wind__mean=[V, 0, 0],
                      wind__turbulence={'model': 'dryden', 'w20': 15.43, 'altitude': alt})
        dr = R.Dryden(sc)
        h = max(alt / 0.3048, 10.0)
        check(close(dr.h_ft, h), 'h_ft')
        base = 0.177 + 0.000823 * h
        check(close(dr.tau['u'], h / base ** 1.2 * 0.3048 / V), 'tau_u')
        check(close(dr.tau['w'], h * 0.3048 / V), 'tau_w')
        check(close(dr.sigma['w'], 1.543) and close(dr.sigma['u'], 1.543 / base ** 0.4),
              'sigmas')
        # u: stationary variance preserved by x+ = a x + g n
        a, g = dr.a_u, dr.g_u
        su = dr.sigma['u']
        check(close(a * a * su * su + g * g, su * su, 1e-13), 'u stationarity')
        for c in ('v', 'w'):
            d = dr.v2[c]
            tau = dr.tau[c]
            beta = 1 / tau
            Ph = d['Phi']
            Ps = _expm_series([[0.0, 1.0], [-beta * beta, -2 * beta]], Ts)
            check(all(close(Ph[2 * i + j], Ps[i][j], 1e-11, 1e-15) for i in range(2)
                      for j in range(2)), 'Phi vs series expm (%s, %s)' % (c, (alt, V, Ts)))
            q = d['Q']
            qe = _qd_exact(beta, Ts)
            check(all(close(x, y, 1e-13) for x, y in zip(q, qe)),
                  'Q_d vs 60-digit evaluation %s: %r vs %r' % ((alt, V, Ts, c), q, qe))
            l11, l21, l22 = d['L']
            check(close(l11 * l11, q[0], 1e-14) and close(l11 * l21, q[1], 1e-14) and
                  close(l21 * l21 + l22 * l22, q[2], 1e-13), 'chol(Q_d)')
            # output variance of the stationary distribution = σ²
            C1, C2 = d['C']
            P11, P22 = d['P0'][0] ** 2, d['P0'][1] ** 2
            check(close(C1 * C1 * P11 + C2 * C2 * P22, dr.sigma[c] ** 2, 1e-13), 'var v/w')
            # discrete autocorrelation at lag n: C Φ^n P∞ Cᵀ vs σ² e^(−t/τ)(1 − t/(2τ))
            M = [[1.0, 0.0], [0.0, 1.0]]
            for n in range(1, 4001):
                M = [[Ph[0] * M[0][0] + Ph[1] * M[1][0], Ph[0] * M[0][1] + Ph[1] * M[1][1]],
                     [Ph[2] * M[0][0] + Ph[3] * M[1][0], Ph[2] * M[0][1] + Ph[3] * M[1][1]]]
                if n in (1, 10, 100, 1000, 4000):
                    t = n * Ts
                    # C M P∞ Cᵀ with P∞ diagonal
                    r = (C1 * (M[0][0] * P11 * C1 + M[0][1] * P22 * C2) +
                         C2 * (M[1][0] * P11 * C1 + M[1][1] * P22 * C2))
                    want = dr.sigma[c] ** 2 * math.exp(-t / tau) * (1 - t / (2 * tau))
                    check(abs(r - want) <= 1e-9 * dr.sigma[c] ** 2,
                          'autocorrelation %s lag %d: %r vs %r' % (c, n, r, want))
        # u autocorrelation a^n = e^(-nTs/tau)
        check(close(a ** 100, math.exp(-100 * Ts / dr.tau['u']), 1e-11), 'u autocorrelation')
    # the brackets: series and direct agree where both are accurate
    for y in (0.3, 0.49, 0.51, 0.8):
        b1, b2 = R.dryden_qd_brackets(y)
        ex = math.exp(-2 * y)
        check(close(b1, 1 - ex * (1 + 2 * y + 2 * y * y), 1e-13), 'b1 at %g' % y)
        check(close(b2, 1 - ex * (1 - 2 * y + 2 * y * y), 1e-13), 'b2 at %g' % y)
    # defaults of airspeed/heading (brief): V = max(|mean|, 1), heading of the mean
    sc = scenario(wind__mean=[0.3, 0.4, 0.0], wind__turbulence={'model': 'dryden'})
    dr = R.Dryden(sc)
    check(dr.V == 1.0 and close(dr.heading, math.atan2(0.4, 0.3)), 'V floor, heading')
    sc = scenario(wind__mean=[0.0, 0.0, 3.0], wind__turbulence={'model': 'dryden'})
    dr = R.Dryden(sc)
    check(dr.V == 3.0 and dr.heading == 0.0, 'V = |mean| (3-D), heading 0 w/o xy mean')
    sc = scenario(wind__mean=[-3.0, 4.0, 0.0], wind__turbulence={
        'model': 'dryden', 'airspeed': 7.0, 'heading': 0.25})
    dr = R.Dryden(sc)
    check(dr.V == 7.0 and dr.heading == 0.25, 'given V, heading')
    uvw = (1.0, 2.0, 3.0)
    wx, wy, wz = dr.world(uvw)
    check(close(wx, math.cos(0.25) - 2 * math.sin(0.25)) and
          close(wy, math.sin(0.25) + 2 * math.cos(0.25)) and wz == 3.0, 'heading rotation')
    # turbulence numbers by hand for k = 0, 1 (streams 1, 2, 3)
    sc = scenario(seed=12345, wind__turbulence={'model': 'dryden', 'w20': 7.72})
    dr = R.Dryden(sc)
    u0, v0, w0 = dr.next()
    n1, n2, n3 = R.normals(12345, 0, 1), R.normals(12345, 0, 2), R.normals(12345, 0, 3)
    check(close(u0, dr.sigma['u'] * n1[0]), 'u_0')
    d = dr.v2['v']
    xi = (d['P0'][0] * n2[0], d['P0'][1] * n2[1])
    check(close(v0, d['C'][0] * xi[0] + d['C'][1] * xi[1]), 'v_0')
    u1, v1, w1 = dr.next()
    m1 = R.normals(12345, 1, 1)
    check(close(u1, dr.a_u * u0 + dr.g_u * m1[0]), 'u_1')
    m3 = R.normals(12345, 1, 3)
    dw = dr.v2['w']
    xw = (dw['P0'][0] * n3[0], dw['P0'][1] * n3[1])
    P, L = dw['Phi'], dw['L']
    x1 = P[0] * xw[0] + P[1] * xw[1] + L[0] * m3[0]
    x2 = P[2] * xw[0] + P[3] * xw[1] + L[1] * m3[0] + L[2] * m3[1]
    check(close(w1, dw['C'][0] * x1 + dw['C'][1] * x2), 'w_1')


def test_gust():
    G = R.gust_shape
    check(G(-0.1, 1, 2, 1) == 0.0 and G(0.0, 1, 2, 1) == 0.0, 'gust before/at start')
    check(close(G(0.5, 1, 2, 1), 0.5) and G(1.0, 1, 2, 1) == 1.0 and G(2.9, 1, 2, 1) == 1.0,
          'gust rise/hold')
    check(close(G(3.5, 1, 2, 1), 0.5) and G(4.0, 1, 2, 1) == 0.0 and G(9, 1, 2, 1) == 0.0,
          'gust fall/after')
    check(close(G(0.25, 2, 0, 0.5), (1 - math.cos(math.pi / 8)) / 2), 'gust no hold')
    check(close(G(2.25, 2, 0, 0.5), (1 + math.cos(math.pi / 2)) / 2, 0, 1e-15), 'fall w/o hold')
    # continuity at the joints
    for t in (1.0, 3.0, 4.0):
        check(abs(G(t - 1e-9, 1, 2, 1) - G(t + 1e-9, 1, 2, 1)) < 1e-8, 'gust continuity')
    sc = scenario(wind__mean=[1, 2, 3],
                  wind__gusts=[{'t_start': 1, 'rise': 1, 'hold': 0, 'fall': 2,
                                'amplitude': [0, 3, -1]},
                               {'t_start': 0, 'rise': 0.5, 'fall': 0.5, 'amplitude': [1, 0, 0]}])
    w = R.Wind(sc)
    check(w.at_sample(1.5) == [1.0, 2.0 + 1.5, 3.0 - 0.5], 'wind mean + gusts %r'
          % (w.at_sample(1.5),))


def _rot(layout='x', **kw):
    d = {'model': 'rotors', 'layout': layout}
    d.update(kw)
    return R.Rotors(scenario(actuators=d))


def test_allocation():
    r = _rot()   # fmin 0, fmax 5, a = 0.165/sqrt2, c = 0.02
    a, c = r.a, r.c
    check(close(r.fmax, 5.0) and r.fmin == 0.0, 'thrust limits')
    # B B^-1 = I on a few wrenches, both layouts
    for lay in ('x', 'plus'):
        rr = _rot(lay)
        for U in ((10, 0.1, -0.2, 0.03), (5, -0.3, 0.1, -0.02), (1, 0, 0, 0)):
            back = rr.wrench(rr.binv(U))
            check(all(close(x, y, 1e-12, 1e-14) for x, y in zip(back, U)),
                  'B B^-1 = I (%s) %r' % (lay, back))
    # the documented X-layout inverse formulas
    U = (10.0, 0.1, -0.2, 0.03)
    want = [(U[0] + U[1] / a - U[2] / a + U[3] / c) / 4, (U[0] - U[1] / a - U[2] / a - U[3] / c) / 4,
            (U[0] - U[1] / a + U[2] / a + U[3] / c) / 4, (U[0] + U[1] / a + U[2] / a - U[3] / c) / 4]
    check(all(close(x, y, 1e-13) for x, y in zip(r.binv(U), want)), 'X inverse formulas')
    rp = _rot('plus')
    f = [1.0, 2.0, 3.0, 4.5]
    l = 0.165
    check(all(close(x, y, 1e-14) for x, y in zip(rp.wrench(f), (
        10.5, l * (2.0 - 4.5), l * (3.0 - 1.0), 0.02 * (1 - 2 + 3 - 4.5)))), 'plus B')

    def px4(U, rr=r):
        return rr.allocate(U)

    def near(f, want, tol=1e-12):
        return all(abs(x - y) <= tol for x, y in zip(f, want))
    # 1. inside the limits: px4 = B^-1 U
    U = (10.0, 0.05, -0.05, 0.01)
    check(near(px4(U), r.binv(U)), 'px4 unsaturated = B^-1 U')
    # 2. too much thrust: reduced to f_max on every rotor
    check(near(px4((24.0, 0, 0, 0)), [5.0] * 4), 'px4 thrust only reduced')
    # 2b. too little thrust is never increased (reduce_only) -> final clip only
    check(near(px4((-2.0, 0, 0, 0)), [0.0] * 4), 'px4 negative thrust clipped')
    # 3. roll saturates both ends: roll reduced, thrust kept (f = 2.5 +- 3)
    w = 1 / (4 * a)
    check(near(px4((10.0, 3.0 / w, 0, 0)), [5.0, 0.0, 0.0, 5.0]), 'px4 roll reduced %r'
          % (px4((10.0, 3.0 / w, 0, 0)),))
    # 3b. roll saturating at the top only: thrust (reduce-only) goes first:
    # f = 4 +- 1.5 -> (5.5, 2.5, 2.5, 5.5): thrust gain = (5 - 5.5)/0.25 = -2 -> f -= 0.5,
    # then the half step sees nothing -> (5, 2, 2, 5); roll untouched
    check(near(px4((16.0, 1.5 / w, 0, 0)), [5.0, 2.0, 2.0, 5.0]), 'px4 thrust before roll')
    # 4. yaw within the raised limit, then thrust reduced: (5.5,3.5,5.5,3.5) -> (5,3,5,3)
    wy = 1 / (4 * c)
    check(near(px4((18.0, 0, 0, 1.0 / wy)), [5.0, 3.0, 5.0, 3.0]), 'px4 yaw then thrust')
    # 5. yaw beyond the raised limit 5.75: (6.5,2.5,6.5,2.5) -> (5.75,3.25,...) -> -0.75
    check(near(px4((18.0, 0, 0, 2.0 / wy)), [5.0, 2.5, 5.0, 2.5], 1e-9), 'px4 yaw limited %r'
          % (px4((18.0, 0, 0, 2.0 / wy)),))
    # 6. the half step: gain() mixes a min and a max violation: f = (6, 1, -1, 2) along
    # v = (1,1,1,1)/4 hand-computed: k: rotor1 (5-6)/.25=-4, rotor3 (0+1)/.25=4 -> 0
    check(r.gain([6.0, 1.0, -1.0, 2.0], r.vT, r.fmax) == 0.0, 'gain min+max')
    check(r.gain([6.0, 1.0, 1.0, 2.0], r.vT, r.fmax) == -4.0, 'gain max only')
    check(r.gain([1.0, -0.5, 1.0, -1.0], r.vT, r.fmax) == 4.0, 'gain min only (largest k)')
    # 7. plus layout: roll column has zeros (rotors 1, 3 ignored by gain())
    rp = _rot('plus')
    wr = 1 / (2 * 0.165)
    # u2/(2l) = 3: f = (2.5, 5.5, 2.5, -0.5) -> roll k: rotor2 (5-5.5)/wr, rotor4 (0+.5)/(-wr)
    # both = -0.5/wr -> f2 = 5, f4 = 0
    check(near(px4((10.0, 3.0 / wr, 0, 0), rp), [2.5, 5.0, 2.5, 0.0]), 'px4 plus roll %r'
          % (px4((10.0, 3.0 / wr, 0, 0), rp),))
    # 8. clip = clip(B^-1 U)
    rc = _rot(allocation='clip')
    check(near(rc.allocate((10.0, 3.0 / w, 0, 0)), [5.0, 0.0, 0.0, 5.0]) and
          near(rc.allocate((16.0, 1.5 / w, 0, 0)), [5.0, 2.5, 2.5, 5.0]), 'clip')
    # 9. speed_min > 0: f_min = k w^2
    r2 = _rot(speed_min=100.0, speed_max=900.0)
    check(close(r2.fmin, 0.05) and close(r2.fmax, 4.05), 'limits from speeds')
    check(r2.saturated((0.1, 0, 0, 0)) and not r2.saturated((8, 0, 0, 0)), 'saturated flag')
    check(near(r2.allocate((0.1, 0, 0, 0)), [0.05] * 4), 'clip at f_min')


def test_motor_lag():
    r = _rot(time_constant=0.05)
    r.start([2.0, 2.0, 2.0, 2.0])
    check(all(close(f, 2.0, 1e-14) for f in r.thrusts()), 'start at the first thrust')
    U = r.substep([3.0, 1.0, 2.0, 2.0], 0.001)
    w0, wc = math.sqrt(2.0 / 5e-6), math.sqrt(3.0 / 5e-6)
    wexp = wc + (w0 - wc) * math.exp(-0.001 / 0.05)
    check(close(r.omega[0], wexp, 1e-14), 'lag exact update')
    check(close(U[0], sum(r.thrusts()), 1e-14), 'U_act from the lagged speeds')
    r0 = _rot(time_constant=0.0)
    r0.start([1.0] * 4)
    U = r0.substep([3.0, 1.0, 2.0, 2.0], 0.001)
    check(close(U[0], 8.0, 1e-14), 'no lag')


def test_sensors():
    idx = R.sensor_index
    seq = [idx(k, 5, 5) for k in range(17)]
    check(seq == [0] * 10 + [5] * 5 + [10] * 2, 'index n_s=5 n_d=5 %r' % seq)
    seq = [idx(k, 1, 3) for k in range(7)]
    check(seq == [0, 0, 0, 0, 1, 2, 3], 'index n_s=1 n_d=3')
    seq = [idx(k, 4, 0) for k in range(9)]
    check(seq == [0, 0, 0, 0, 4, 4, 4, 4, 8], 'index n_s=4 n_d=0')
    seq = [idx(k, 2, 3) for k in range(9)]
    check(seq == [0, 0, 0, 0, 0, 2, 2, 4, 4], 'index n_s=2 n_d=3 %r' % seq)
    sc = scenario(seed=99, sensors={'model': 'noisy',
                                    'position': {'std': 0.1, 'bias': 0.5, 'rate': 500,
                                                 'delay': 0.003}})
    s = R.Sensors(sc)
    Xs = [[float(k * 100 + i) for i in range(12)] for k in range(12)]
    Ys = [s.measure(k, Xs[k]) for k in range(12)]
    b = [0.5 * v for v in R.normals(99, 0, 8)[:3]]
    for k in range(12):
        j = idx(k, 2, 3)
        n = R.normals(99, j, 4)
        want = [Xs[j][i] + b[i] + 0.1 * n[i] for i in range(3)]
        check(all(close(a, c, 1e-14) for a, c in zip(Ys[k][:3], want)), 'position Y_%d' % k)
        # rates: defaults std 0.0022, bias 0.001, 1000 Hz, no delay
        n = R.normals(99, k, 7)
        bb = R.normals(99, 0, 11)
        want = [Xs[k][9 + i] + 0.001 * bb[i] + 0.0022 * n[i] for i in range(3)]
        check(all(close(a, c, 1e-14) for a, c in zip(Ys[k][9:], want)), 'rates Y_%d' % k)
        # attitude: 200 Hz, 5 ms delay -> j = 5 floor(max(k-5,0)/5)
        j = idx(k, 5, 5)
        n = R.normals(99, j, 6)
        want = [Xs[j][3 + i] + 0.0035 * n[i] for i in range(3)]
        check(all(close(a, c, 1e-14) for a, c in zip(Ys[k][3:6], want)), 'attitude Y_%d' % k)


# ----------------------------------------------------------------------------------------
# Monte Carlo (--long)
# ----------------------------------------------------------------------------------------

def _fft(x):
    n = len(x)
    if n == 1:
        return [complex(x[0])]
    ev, od = _fft(x[0::2]), _fft(x[1::2])
    out = [0j] * n
    for k in range(n // 2):
        t = complex(math.cos(-2 * math.pi * k / n), math.sin(-2 * math.pi * k / n)) * od[k]
        out[k] = ev[k] + t
        out[k + n // 2] = ev[k] - t
    return out


def test_monte_carlo():
    # stationary draws at k = 0 over many seeds: variance σ² (scatter sqrt(2/n))
    sc = scenario(wind__turbulence={'model': 'dryden', 'w20': 15.43, 'altitude': 3.0},
                  wind__mean=[2, 0, 0])
    nseed = 20000
    acc = [0.0, 0.0, 0.0]
    for sd in range(nseed):
        sc.seed = sd + 1
        dr = R.Dryden(sc)
        v = dr.next()
        for i in range(3):
            acc[i] += v[i] ** 2
    for i, c in enumerate('uvw'):
        rel = acc[i] / nseed / dr.sigma[c] ** 2 - 1
        print('  k=0 over %d seeds: var_%s / sigma^2 - 1 = %+.4f (scatter %.4f)'
              % (nseed, c, rel, math.sqrt(2.0 / nseed)))
        check(abs(rel) < 5 * math.sqrt(2.0 / nseed), 'stationary initial variance ' + c)
    # long record with short tau (V = 60 m/s): variance, autocorrelation, PSD
    Ts = 0.005
    sc = scenario(sample_time=Ts, seed=7,
                  wind__turbulence={'model': 'dryden', 'w20': 15.43, 'altitude': 3.0,
                                    'airspeed': 60.0, 'heading': 0.0})
    dr = R.Dryden(sc)
    n = 2 ** 18
    rec = [dr.next() for _ in range(n)]
    T = n * Ts
    for i, c in enumerate('uvw'):
        x = [r[i] for r in rec]
        tau, sig2 = dr.tau[c], dr.sigma[c] ** 2
        var = sum(v * v for v in x) / n
        sc_rel = math.sqrt(2 * tau / T) if c == 'u' else math.sqrt(5 * tau / (4 * T))
        print('  record %.0f s, tau_%s = %.3f s: var/sigma^2 - 1 = %+.4f (scatter %.4f)'
              % (T, c, tau, var / sig2 - 1, sc_rel))
        check(abs(var / sig2 - 1) < 5 * sc_rel, 'long-run variance ' + c)
        for lagt in (0.5 * tau, tau, 2 * tau):
            lag = int(round(lagt / Ts))
            r = sum(x[k] * x[k + lag] for k in range(n - lag)) / (n - lag) / sig2
            t = lag * Ts
            want = math.exp(-t / tau) * (1 if c == 'u' else (1 - t / (2 * tau)))
            print('    autocorrelation at %.2f tau: %.4f (want %.4f)' % (t / tau, r, want))
            check(abs(r - want) < 5 * sc_rel + 0.01, 'autocorrelation %s' % c)
        # averaged periodogram (segments of 4096, Hann window), one-sided PSD
        seg = 4096
        win = [0.5 - 0.5 * math.cos(2 * math.pi * j / seg) for j in range(seg)]
        wss = sum(v * v for v in win)
        psd = [0.0] * (seg // 2)
        nseg = 0
        for s0 in range(0, n - seg + 1, seg // 2):
            X = _fft([x[s0 + j] * win[j] for j in range(seg)])
            for j in range(1, seg // 2):
                psd[j] += 2.0 * abs(X[j]) ** 2 * Ts / wss
            nseg += 1
        df = 1.0 / (seg * Ts)
        for f0 in (0.02 / tau, 0.1 / tau, 0.3 / tau, 1.0 / tau, 3.0 / tau):
            # octave band around f0
            js = [j for j in range(1, seg // 2) if f0 / math.sqrt(2) <= j * df < f0 * math.sqrt(2)]
            if len(js) < 2 or f0 * math.sqrt(2) > 0.25 / Ts:
                continue
            got = sum(psd[j] for j in js) / nseg / len(js)
            if c == 'u':
                want = sum(4 * sig2 * tau / (1 + (2 * math.pi * j * df * tau) ** 2)
                           for j in js) / len(js)
            else:
                want = sum(2 * sig2 * tau * (1 + 3 * (2 * math.pi * j * df * tau) ** 2) /
                           (1 + (2 * math.pi * j * df * tau) ** 2) ** 2 for j in js) / len(js)
            print('    PSD %s at f = %.3f Hz (%d bins): %.4g, G(f) %.4g, ratio %.3f'
                  % (c, f0, len(js), got, want, got / want))
            check(abs(got / want - 1) < 0.15, 'PSD %s at %.3g Hz' % (c, f0))


def run(long=False):
    for fn in (test_philox, test_dryden_discretization, test_gust, test_allocation,
               test_motor_lag, test_sensors) + ((test_monte_carlo,) if long else ()):
        print('%s' % fn.__name__)
        fn()
    print('%d failure(s)' % len(FAILS))
    return not FAILS


if __name__ == '__main__':
    sys.exit(0 if run('--long' in sys.argv[1:]) else 1)
