#!/usr/bin/env python3
"""Mutation check of the layer cases of crosscheck.py: break spec_reference.py in one
place at a time (monkeypatched in this process, the file is not changed), run the cases
aimed at that place against the C++ and confirm the harness reports a MISMATCH.  A
mutation that still PASSes means the cases cannot see that reading.  Not run by CTest
(about 3-5 min); run it after changing the cases:

    python3 tests/crosscheck/mutation_check.py --quadtwist build/release/quadtwist [NAME...]

Exit 1 if a mutation marked as detectable is not detected.
"""
import math
import os
import sys
import tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import crosscheck as C
import spec_reference as R
import ref_layers as L  # where the layers' functions live: patch them there

QT = None
cases = {c['name']: c for c in C.fixed_cases()}
work = tempfile.mkdtemp(prefix='mut_')

def run(names):
    out = []
    for n in names:
        c = [cc for nm, cc in cases.items() if n in nm][0]
        rep = C.compare(QT, c, work)
        out.append((c['name'], 'FAIL' if rep['problems'] else ('PASS*' if rep['sensitive'] else 'PASS'),
                    (rep['problems'] or [''])[0][:160]))
    return out

orig = {}
def patch(obj, name, new):
    orig[(obj, name)] = getattr(obj, name)
    setattr(obj, name, new)
def unpatch():
    for (obj, name), v in orig.items():
        setattr(obj, name, v)
    orig.clear()

M = []
# 1. V = horizontal norm of the mean
def m1():
    init = R.Dryden.__init__
    def new(self, sc):
        mean = sc.wind_mean
        if sc.turb_airspeed is None:
            sc2 = R.Scenario(sc.raw); sc2.turb_airspeed = max(math.hypot(mean[0], mean[1]), 1.0)
            init(self, sc2)
        else:
            init(self, sc)
    patch(R.Dryden, '__init__', new)
M.append(('V = horizontal |mean|', m1, ['mean [1.5,0,2]']))
# 2. heading always 0
def m2():
    init = R.Dryden.__init__
    def new(self, sc):
        init(self, sc)
        if sc.turb_heading is None:
            self.cH, self.sH = 1.0, 0.0
    patch(R.Dryden, '__init__', new)
M.append(('heading default 0', m2, ['mean [1,1,0]']))
# 3. motor lag applied after the substep (U_act from the old omega)
def m3():
    def sub(self, fcmd, h):
        U = self.wrench(self.thrusts())
        wc = [math.sqrt(v / self.k_eta) for v in fcmd]
        if self.tau > 0:
            e = math.exp(-h / self.tau)
            self.omega = [wc[i] + (self.omega[i] - wc[i]) * e for i in range(4)]
        else:
            self.omega = wc
        return U
    patch(R.Rotors, 'substep', sub)
M.append(('motor lag after the substep', m3, ['rotors x defaults', 'rotors x clip, time_constant 0']))
# 4. px4 without reduce_only
def m4():
    d = R.Rotors.desat
    def new(self, f, v, reduce_only=False, fmax=None):
        return d(self, f, v, False, fmax)
    patch(R.Rotors, 'desat', new)
M.append(('px4 without reduce_only', m4, ['thrust never raised', 'plus px4, speed_min 450', 'rotors x px4 saturating', 'rotors plus px4 saturating']))
# 5. px4 without the 15 % raise for yaw
def m5():
    d = R.Rotors.desat
    def new(self, f, v, reduce_only=False, fmax=None):
        return d(self, f, v, reduce_only, None)
    patch(R.Rotors, 'desat', new)
M.append(('px4 without the yaw headroom', m5, ['yaw saturating', 'paper-realistic (3 s)']))
# 6. px4 without the half step
def m6():
    def new(self, f, v, reduce_only=False, fmax=None):
        fmax = self.fmax if fmax is None else fmax
        k = self.gain(f, v, fmax)
        if reduce_only and k > 0:
            return
        for i in range(4):
            f[i] += k * v[i]
    patch(R.Rotors, 'desat', new)
M.append(('px4 without the half step', m6, ['rotors x px4 saturating', 'yaw saturating', 'paper-realistic (3 s)']))
# 7. gain() over all rotors (no 0.2 max|v| filter) -- plus layout
def m7():
    def gain(self, f, v, fmax):
        kmin = kmax = 0.0
        for i in range(4):
            if v[i] == 0: continue
            if f[i] < self.fmin: k = (self.fmin - f[i]) / v[i]
            elif f[i] > fmax: k = (fmax - f[i]) / v[i]
            else: continue
            kmin = min(kmin, k); kmax = max(kmax, k)
        return kmin + kmax
    patch(R.Rotors, 'gain', gain)
M.append(('gain() without the 0.2 filter (no effect expected: zeros skipped either way)', m7, ['rotors plus px4 saturating']))
# 8. n_d = floor(delay/Ts)
def m8():
    init = R.Sensors.__init__
    def new(self, sc):
        init(self, sc)
        self.ch = [(n, i0, std, b, ns, int(math.floor(sc.sens[n][3] / sc.Ts))) for n, i0, std, b, ns, nd in self.ch]
    patch(R.Sensors, '__init__', new)
M.append(('n_d = floor(delay/Ts)', m8, ['various rates/delays', 'Ts 0.0005']))
# 9. noise counter k instead of j
def m9():
    def measure(self, k, X):
        self.hist.append(list(X))
        Y = [0.0] * 12
        for name, i0, std, b, ns, nd in self.ch:
            j = R.sensor_index(k, ns, nd)
            n = R.normals(self.seed, k, R.STREAM_NOISE[name])
            Y[i0:i0 + 3] = [self.hist[j][i0 + i] + b[i] + std * n[i] for i in range(3)]
        return Y
    patch(R.Sensors, 'measure', measure)
M.append(('noise counter k, not j', m9, ['sensors noisy defaults']))
# 10. gusts evaluated at the stage times would need plant changes; instead: wind at t_{k+1}
def m10():
    at = R.Wind.at_sample
    def new(self, t):
        return at(self, t + 0.0005)
    patch(R.Wind, 'at_sample', new)
M.append(('gust evaluated mid-sample', m10, ['two gusts']))
# 11. cos/sin swapped in Box-Muller
def m11():
    nm = R.normals
    def new(seed, k, stream):
        a = nm(seed, k, stream)
        return (a[1], a[0], a[3], a[2])
    patch(L, 'normals', new)
M.append(('Box-Muller cos/sin swapped', m11, ['dryden defaults', 'sensors noisy defaults']))
# 12. rotor speeds start at 0 thrust... start at hover
def m12():
    st = R.Rotors.start
    def new(self, fcmd):
        st(self, [2.4525] * 4)
    patch(R.Rotors, 'start', new)
M.append(('rotors start at hover', m12, ['rotors x defaults']))
# 13. saturation share from the allocation output (never saturated)
def m13():
    patch(R.Rotors, 'saturated', lambda self, U: False)
M.append(('saturation never counted', m13, ['rotors x clip saturating']))
# 14. bias drawn from the noise stream
def m14():
    init = R.Sensors.__init__
    def new(self, sc):
        init(self, sc)
        ch = []
        for n, i0, std, b, ns, nd in self.ch:
            nb = R.normals(self.seed, 0, R.STREAM_NOISE[n])
            ch.append((n, i0, std, [sc.sens[n][1] * nb[i] for i in range(3)], ns, nd))
        self.ch = ch
    patch(R.Sensors, '__init__', new)
M.append(('bias from the noise stream', m14, ['bias only']))
# 15. plus layout with X allocation signs (roll/pitch swapped)
def m15():
    init = R.Rotors.__init__
    def new(self, sc):
        init(self, sc)
        if sc.layout == 'plus':
            self.vR, self.vP = self.vP, self.vR
            self.B = (self.B[0], self.B[2], self.B[1], self.B[3])
    patch(R.Rotors, '__init__', new)
M.append(('plus: roll and pitch swapped', m15, ['rotors plus, px4, lag 0.05']))


# compensation (k_f/m) V and Omega x J Omega with the true X: emulate by sensors that are exact
# on velocity and rates only for the compensation -> simpler: Y velocity = X velocity
def n1():
    meas = R.Sensors.measure
    def new(self, k, X):
        Y = meas(self, k, X)
        return Y[:6] + list(X[6:12])
    patch(R.Sensors, 'measure', new)
M.append(('velocity/rates channels ignored (true X)', n1, ['compensation terms use Y']))
# wind ignored with coupling none
def n2():
    mk = R.make_plant
    def new(sc, variant=0):
        rk = mk(sc, variant)
        if sc.coupling == 'none':
            return lambda t, X, U, upos, h, w=None: rk(t, X, U, upos, h, None)
        return rk
    patch(R, 'make_plant', new)
M.append(('no wind with coupling none', n2, ['coupling none (eq. 1 literally)']))
# naive Q_d
def n3():
    def br(y):
        ex = math.exp(-2 * y)
        return 1 - ex * (1 + 2 * y + 2 * y * y), 1 - ex * (1 - 2 * y + 2 * y * y)
    patch(L, 'dryden_qd_brackets', br)
M.append(('naive Q_d (cancellation)', n3, ['dryden defaults', 'seed 2^64-1', 'alt 50']))
# chattering of rotor thrusts from the commanded thrusts
def n5():
    al = R.Rotors.allocate
    def new(self, U):
        f = al(self, U)
        self._last = f
        return f
    def thr(self):
        return list(getattr(self, '_last', [self.k_eta * w * w for w in self.omega]))
    patch(R.Rotors, 'allocate', new)
    patch(R.Rotors, 'thrusts', thr)
M.append(('f1..f4 = commanded (no lag in the log)', n5, ['rotors x defaults']))
# seed words swapped
def n6():
    ph = R.philox4x32_10
    def new(ctr, key):
        return ph(ctr, (key[1], key[0]))
    patch(L, 'philox4x32_10', new)
M.append(('seed words swapped', n6, ['large seed', 'seed 2^64-1']))
# stream ids of v and w swapped
def n7():
    patch(L, 'STREAM_TURB', {'u': 1, 'v': 3, 'w': 2})
M.append(('turbulence streams v/w swapped', n7, ['dryden defaults']))
# heading rotation with the opposite sign
def n8():
    w = R.Dryden.world
    def new(self, uvw):
        u, v, ww = uvw
        return (u * self.cH + v * self.sH, u * self.sH - v * self.cH, ww)
    patch(R.Dryden, 'world', new)
M.append(('lateral axis sign flipped', n8, ['heading 0.7']))

# mutations that the cases cannot see, by construction
UNDETECTABLE = {'gain() without the 0.2 filter (no effect expected: zeros skipped either way)'}


def main():
    global QT
    args = sys.argv[1:]
    if '--quadtwist' not in args:
        sys.exit('usage: mutation_check.py --quadtwist BINARY [NAME...]')
    i = args.index('--quadtwist')
    QT = os.path.abspath(args[i + 1])
    only = args[:i] + args[i + 2:]
    missed = []
    for name, fn, targets in M:
        if only and not any(o in name for o in only):
            continue
        fn()
        try:
            res = run(targets)
        finally:
            unpatch()
        detected = any(r[1] == 'FAIL' for r in res)
        print('%-9s %s' % ('detected' if detected else 'NOT SEEN', name))
        for r in res:
            print('    %-6s %s  %s' % (r[1], r[0][:70], r[2]))
        sys.stdout.flush()
        if not detected and name not in UNDETECTABLE:
            missed.append(name)
    print('%d mutation(s) not detected%s' % (len(missed), (': ' + ', '.join(missed)) if missed else ''))
    return 1 if missed else 0


if __name__ == '__main__':
    sys.exit(main())
