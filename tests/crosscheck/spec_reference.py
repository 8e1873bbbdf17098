#!/usr/bin/env python3
"""Independent reference implementation of SPEC.md (quadtwist), Python stdlib only.

Written from /work/shared/spec/SPEC.md alone (not from the C++ sources), to cross-check
the C++ implementation sample by sample (see crosscheck.py next to this file).

Input: a *resolved* scenario YAML as written by `quadtwist run ... --out DIR` to
DIR/scenario.yaml (or printed by `quadtwist show`).  A tiny parser for the YAML subset
used there (block maps, block sequences of flow items, flow maps / lists, plain and
double-quoted scalars, comments) is included; defaults of SPEC §9 are re-applied for any
key that is absent, so a sparse scenario (or JSON) works too.

Readings taken where the spec is silent, checked against docs/decisions.md only after
the first comparison with the C++: divergence is tested on X_k at step 1 of every sample
(the failing sample is neither logged nor counted, the controller is not advanced) and
also on the final X_N; N = round(duration/Ts) rounds half away from zero (my first
version used Python's round(), half to even); settling time = t_k of the first sample
from which the error stays in band to sample N-1 (0 if always, null if the last sample
is out); max_tilt clamps the raw eq. (2) angles before the command filter.

Usage as a script:
    python3 spec_reference.py SCENARIO.yaml [--csv OUT.csv] [--summary OUT.json]

Section numbers (§N) refer to SPEC.md.
"""
import json
import math
import sys

# ----------------------------------------------------------------------------------------
# Minimal YAML subset parser
# ----------------------------------------------------------------------------------------


class YamlError(Exception):
    pass


def _strip_comment(line):
    """Remove a '#' comment that is outside double/single quotes."""
    out = []
    q = None
    i = 0
    while i < len(line):
        c = line[i]
        if q:
            out.append(c)
            if c == '\\' and q == '"' and i + 1 < len(line):
                out.append(line[i + 1])
                i += 2
                continue
            if c == q:
                q = None
        else:
            if c in '"\'':
                q = c
            elif c == '#' and (i == 0 or line[i - 1] in ' \t'):
                break
            out.append(c)
        i += 1
    return ''.join(out).rstrip()


def _scalar(tok):
    t = tok.strip()
    if t == '' or t in ('null', '~', 'Null', 'NULL'):
        return None
    if t in ('true', 'True', 'TRUE'):
        return True
    if t in ('false', 'False', 'FALSE'):
        return False
    if t[0] == '"' and t[-1] == '"' and len(t) >= 2:
        return json.loads(t)
    if t[0] == "'" and t[-1] == "'" and len(t) >= 2:
        return t[1:-1].replace("''", "'")
    low = t.lower()
    if low in ('.inf', '+.inf'):
        return math.inf
    if low == '-.inf':
        return -math.inf
    if low == '.nan':
        return math.nan
    try:
        if t.lstrip('+-').isdigit():
            return int(t)
        return float(t)
    except ValueError:
        return t


class _Flow:
    """Parser for a flow collection / scalar (JSON-like YAML)."""

    def __init__(self, s):
        self.s = s
        self.i = 0

    def ws(self):
        while self.i < len(self.s) and self.s[self.i] in ' \t\r\n':
            self.i += 1

    def value(self):
        self.ws()
        if self.i >= len(self.s):
            return None
        c = self.s[self.i]
        if c == '[':
            self.i += 1
            out = []
            self.ws()
            if self.s[self.i] == ']':
                self.i += 1
                return out
            while True:
                out.append(self.value())
                self.ws()
                c = self.s[self.i]
                self.i += 1
                if c == ']':
                    return out
                if c != ',':
                    raise YamlError('bad flow sequence: %r' % self.s)
        if c == '{':
            self.i += 1
            out = {}
            self.ws()
            if self.s[self.i] == '}':
                self.i += 1
                return out
            while True:
                self.ws()
                key = _scalar(self.token(stop=':'))
                if self.s[self.i] != ':':
                    raise YamlError('bad flow map: %r' % self.s)
                self.i += 1
                out[key] = self.value()
                self.ws()
                c = self.s[self.i]
                self.i += 1
                if c == '}':
                    return out
                if c != ',':
                    raise YamlError('bad flow map: %r' % self.s)
        return _scalar(self.token(stop=''))

    def token(self, stop):
        self.ws()
        start = self.i
        if self.i < len(self.s) and self.s[self.i] in '"\'':
            q = self.s[self.i]
            self.i += 1
            while self.i < len(self.s) and self.s[self.i] != q:
                if self.s[self.i] == '\\' and q == '"':
                    self.i += 1
                self.i += 1
            self.i += 1
            tok = self.s[start:self.i]
            self.ws()
            return tok
        while self.i < len(self.s):
            c = self.s[self.i]
            if c in ',]}':
                break
            if c == ':' and (stop == ':' or self.i + 1 >= len(self.s) or
                             self.s[self.i + 1] in ' \t'):
                if stop == ':':
                    break
            self.i += 1
        return self.s[start:self.i]


def parse_flow(s):
    p = _Flow(s)
    v = p.value()
    p.ws()
    if p.i != len(p.s):
        raise YamlError('trailing text in %r' % s)
    return v


def _split_key(text):
    """'key: value' -> (key, value-text); handles a quoted key."""
    if text[0] in '"\'':
        q = text[0]
        j = text.index(q, 1)
        key = _scalar(text[:j + 1])
        rest = text[j + 1:].lstrip()
        if not rest.startswith(':'):
            raise YamlError('expected ":" in %r' % text)
        return key, rest[1:].strip()
    j = 0
    while True:
        j = text.index(':', j)
        if j + 1 == len(text) or text[j + 1] in ' \t':
            return text[:j].strip(), text[j + 1:].strip()
        j += 1


def parse_yaml(text):
    lines = []
    for raw in text.splitlines():
        ln = _strip_comment(raw)
        if ln.strip() == '' or ln.strip() in ('---', '...'):
            continue
        ind = len(ln) - len(ln.lstrip(' '))
        lines.append((ind, ln.strip()))
    if not lines:
        return {}
    pos = [0]

    def block(ind):
        first = lines[pos[0]][1]
        if first.startswith('- ') or first == '-':
            out = []
            while pos[0] < len(lines) and lines[pos[0]][0] == ind and \
                    (lines[pos[0]][1].startswith('- ') or lines[pos[0]][1] == '-'):
                item = lines[pos[0]][1][1:].strip()
                pos[0] += 1
                if item == '':
                    out.append(block(lines[pos[0]][0]))
                elif item[0] in '[{"\'' or ':' not in item:
                    out.append(parse_flow(item))
                else:
                    raise YamlError('block maps inside sequences not supported')
            return out
        out = {}
        while pos[0] < len(lines) and lines[pos[0]][0] == ind:
            key, val = _split_key(lines[pos[0]][1])
            pos[0] += 1
            if val == '':
                if pos[0] < len(lines) and (lines[pos[0]][0] > ind or
                                            (lines[pos[0]][0] == ind and
                                             lines[pos[0]][1].startswith('-'))):
                    out[key] = block(lines[pos[0]][0])
                else:
                    out[key] = None
            else:
                out[key] = parse_flow(val)
        return out

    if lines[0][1][0] in '[{' and len(lines) == 1:
        return parse_flow(lines[0][1])
    if lines[0][1][0] in '[{':
        return parse_flow(' '.join(l for _, l in lines))
    res = block(lines[0][0])
    if pos[0] != len(lines):
        raise YamlError('unparsed line: %r' % (lines[pos[0]],))
    return res


# ----------------------------------------------------------------------------------------
# Scenario resolution (SPEC §9 defaults)
# ----------------------------------------------------------------------------------------

def vec6(v, default):
    if v is None:
        v = default
    if isinstance(v, (int, float)):
        return [float(v)] * 6
    if len(v) != 6:
        raise ValueError('expected 6 numbers, got %r' % (v,))
    return [float(a) for a in v]


def _get(d, key, default):
    if d is None:
        return default
    v = d.get(key)
    return default if v is None else v


class Scenario:
    """Scenario with every value resolved (SPEC §9)."""

    def __init__(self, d):
        d = d or {}
        self.raw = d
        self.name = _get(d, 'name', 'scenario')
        self.duration = float(_get(d, 'duration', 20.0))
        self.Ts = float(_get(d, 'sample_time', 0.001))
        self.substeps = int(_get(d, 'substeps', 1))
        v = _get(d, 'vehicle', {})
        self.m = float(_get(v, 'mass', 1.0))
        self.kf = float(_get(v, 'drag', 0.02))
        self.kr = float(_get(v, 'rot_drag', self.kf))
        self.J = [float(a) for a in _get(v, 'inertia', [0.005445, 0.005445, 0.010890])]
        self.g = float(_get(v, 'gravity', 9.81))
        self.coupling = _get(v, 'coupling', 'attitude')
        if self.coupling not in ('attitude', 'none'):
            raise ValueError('vehicle.coupling: %r' % self.coupling)
        ini = _get(d, 'initial_state', {})
        self.X0 = ([float(a) for a in _get(ini, 'position', [0, 0, 0])] +
                   [float(a) for a in _get(ini, 'attitude', [0, 0, 0])] +
                   [float(a) for a in _get(ini, 'velocity', [0, 0, 0])] +
                   [float(a) for a in _get(ini, 'rates', [0, 0, 0])])
        r = _get(d, 'reference', {})
        self.ref_type = _get(r, 'type', 'helix')
        self.ref = r
        y = _get(r, 'yaw', {})
        self.yaw_type = _get(y, 'type', 'constant')
        if self.yaw_type == 'constant':
            self.yaw_offset = float(_get(y, 'value', 0.5))
            self.yaw_amp = 0.0
            self.yaw_omega = 0.0
        elif self.yaw_type == 'sine':
            self.yaw_offset = float(_get(y, 'offset', 0.5))
            self.yaw_amp = float(_get(y, 'amplitude', 0.0))
            self.yaw_omega = float(_get(y, 'omega', 0.0))
        else:
            raise ValueError('reference.yaw.type: %r' % self.yaw_type)
        if 'disturbance' in d:
            dist = d['disturbance'] or []
        else:
            dist = [{'type': 'sine', 'amplitude': 0.5,
                     'omega': [0.5, 0.5, 0.5, 1, 1, 1], 'phase': 0, 'offset': 0}]
        self.sines = []   # (a, w, p, b) 6-vectors
        self.steps = []   # (offset, t_on, t_off) 6-vectors (t_off inf = never)
        for term in dist:
            tt = term.get('type')
            if tt == 'sine':
                self.sines.append((vec6(term.get('amplitude'), 0.0),
                                   vec6(term.get('omega'), 0.0),
                                   vec6(term.get('phase'), 0.0),
                                   vec6(term.get('offset'), 0.0)))
            elif tt == 'step':
                toff = term.get('t_off')
                self.steps.append((vec6(term.get('offset'), 0.0),
                                   vec6(term.get('t_on'), 0.0),
                                   vec6(toff, math.inf)))
            else:
                raise ValueError('disturbance type %r' % tt)
        c = _get(d, 'controller', {})
        self.ctype = _get(c, 'type', 'astsmc')
        mdl = _get(c, 'model', {})
        self.cm = float(_get(mdl, 'mass', self.m))
        self.ckf = float(_get(mdl, 'drag', self.kf))
        # rot_drag of the model: follows the model's drag if the model gives drag only,
        # else the vehicle's rot_drag (scenario reference).
        if mdl and mdl.get('rot_drag') is not None:
            self.ckr = float(mdl['rot_drag'])
        elif mdl and mdl.get('drag') is not None:
            self.ckr = self.ckf
        else:
            self.ckr = self.kr
        self.cJ = [float(a) for a in _get(mdl, 'inertia', self.J)]
        self.cg = float(_get(mdl, 'gravity', self.g))
        self.alpha1 = float(_get(c, 'alpha1', 0.5))
        self.beta1 = vec6(_get(c, 'beta1', None), [1, 1, 1, 10, 10, 10])
        self.beta2 = vec6(_get(c, 'beta2', None), [2, 2, 2, 20, 20, 20])
        self.beta3 = vec6(_get(c, 'beta3', None), [1, 1, 1, 100, 100, 100])
        self.omega1 = vec6(_get(c, 'omega1', None), [5, 5, 5, 10, 10, 5])
        self.gamma1 = vec6(_get(c, 'gamma1', None), 2.0)
        self.chi = vec6(_get(c, 'chi', None), 1.0)
        self.epsilon = vec6(_get(c, 'epsilon', None), 5.0)
        self.lambda1_init = vec6(_get(c, 'lambda1_init', None), 0.0)
        self.mu = vec6(_get(c, 'mu', None), 0.0)
        self.adaptation = _get(c, 'adaptation', 'paper')
        self.lambda1_min = vec6(_get(c, 'lambda1_min', None), 0.01)
        self.eta = vec6(_get(c, 'eta', None), 0.1)
        self.switching_form = _get(c, 'switching_form', 'integral')
        self.st_lambda1 = vec6(_get(c, 'lambda1', None), [2, 2, 2, 10, 10, 10])
        self.st_lambda2 = vec6(_get(c, 'lambda2', None), [1, 1, 1, 20, 20, 20])
        self.smc_k = vec6(_get(c, 'k', None), 2.0)
        self.smc_phi = vec6(_get(c, 'boundary_layer', None), 0.0)
        self.kp = vec6(_get(c, 'kp', None), [6, 6, 6, 100, 100, 100])
        self.ki = vec6(_get(c, 'ki', None), [2, 2, 2, 0, 0, 0])
        self.kd = vec6(_get(c, 'kd', None), [4, 4, 4, 20, 20, 20])
        cf = _get(c, 'command_filter', {})
        self.wn = float(_get(cf, 'omega_n', 50.0))
        self.zeta = float(_get(cf, 'zeta', 1.0))
        tf = c.get('thrust_floor') if c else None
        self.thrust_floor = 0.1 * self.cm * self.cg if tf is None else float(tf)
        mt = c.get('max_tilt') if c else None
        self.max_tilt = None if mt is None else float(mt)
        mt = _get(d, 'metrics', {})
        self.steady_after = float(_get(mt, 'steady_after', 5.0))
        self.settle_band = float(_get(mt, 'settle_band', 0.05))
        o = _get(d, 'output', {})
        self.decimation = int(_get(o, 'decimation', 1))
        for key, allowed in (('ctype', ('astsmc', 'stsmc', 'smc', 'pid')),
                             ('adaptation', ('paper', 'shtessel')),
                             ('switching_form', ('integral', 'literal')),
                             ('ref_type', ('helix', 'lemniscate', 'setpoint'))):
            if getattr(self, key) not in allowed:
                raise ValueError('%s: %r' % (key, getattr(self, key)))


def load_scenario(path):
    with open(path) as f:
        return Scenario(parse_yaml(f.read()))


# ----------------------------------------------------------------------------------------
# Helpers (§1)
# ----------------------------------------------------------------------------------------

def sign(v):
    return 1.0 if v > 0 else (-1.0 if v < 0 else 0.0)


def sig(v, a):
    """sig(v)^a = |v|^a sign(v); sig(v)^0 = sign(v)."""
    if v > 0:
        return v ** a if a != 0 else 1.0
    if v < 0:
        return -((-v) ** a) if a != 0 else -1.0
    return 0.0


# ----------------------------------------------------------------------------------------
# Reference trajectories (§3): returns (Pd, dPd, ddPd, psi, dpsi, ddpsi)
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
# Disturbance (§6) and plant (§2)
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


def make_plant(sc, variant=0):
    m, kf, kr, g = sc.m, sc.kf, sc.kr, sc.g
    Ix, Iy, Iz = sc.J
    dist = make_disturbance(sc)
    attitude = sc.coupling == 'attitude'
    cos, sin = math.cos, math.sin

    def f(t, X, U, upos):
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
        return (vx, vy, vz, p, q, r,
                -kf * vx / m + ux / m + d[0],
                -kf * vy / m + uy / m + d[1],
                -kf * vz / m + uz / m - g + d[2],
                (u2 + q * r * (Iy - Iz) - kr * p) / Ix + d[3],
                (u3 + p * r * (Iz - Ix) - kr * q) / Iy + d[4],
                (u4 + p * q * (Ix - Iy) - kr * r) / Iz + d[5])

    def rk4(t, X, U, upos, h):
        k1 = f(t, X, U, upos)
        X2 = [X[i] + 0.5 * h * k1[i] for i in range(12)]
        k2 = f(t + 0.5 * h, X2, U, upos)
        X3 = [X[i] + 0.5 * h * k2[i] for i in range(12)]
        k3 = f(t + 0.5 * h, X3, U, upos)
        X4 = [X[i] + h * k3[i] for i in range(12)]
        k4 = f(t + h, X4, U, upos)
        if variant:
            # the same RK4 with the final combination rounded differently (used only to
            # measure how sensitive a scenario is to rounding, see crosscheck.py)
            h6, h3 = h / 6.0, h / 3.0
            return [((X[i] + h6 * k1[i]) + h3 * k2[i]) + (h3 * k3[i] + h6 * k4[i])
                    for i in range(12)]
        return [X[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                for i in range(12)]
    return rk4


# ----------------------------------------------------------------------------------------
# Simulation (§4, §5)
# ----------------------------------------------------------------------------------------

COLUMNS = (['t', 'x', 'y', 'z', 'phi', 'theta', 'psi', 'vx', 'vy', 'vz',
            'dphi', 'dtheta', 'dpsi', 'x_d', 'y_d', 'z_d', 'phi_d', 'theta_d', 'psi_d',
            'u1', 'u2', 'u3', 'u4'] +
           ['s_' + a for a in ('x', 'y', 'z', 'phi', 'theta', 'psi')] +
           ['lambda1_' + a for a in ('x', 'y', 'z', 'phi', 'theta', 'psi')] +
           ['lambda2_' + a for a in ('x', 'y', 'z', 'phi', 'theta', 'psi')] +
           ['phi_cmd', 'theta_cmd', 'u_x', 'u_y', 'u_z'])
AXES = ('x', 'y', 'z', 'phi', 'theta', 'psi')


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
    check_final: also apply the divergence test to X_N against P_d(t_N) (the spec is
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
            e = ep[i]
            de = X[6 + i] - dPd[i]
            if ctype == 'pid':
                acc = ddPd[i] - sc.kp[i] * e - sc.kd[i] * de - sc.ki[i] * ie[i]
                up[i] = m * (acc + (kf / m) * X[6 + i] - G[i])
                A[i] = e   # stored for the integral update
            else:
                A[i] = b1[i] * sig(e, a1) + b2[i] * sig(de, a2) + b3[i] * e
                s[i] = de + I[i]
                ueq = m * (ddPd[i] + (kf / m) * X[6 + i] - G[i] - A[i])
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
        Om = X[9:12]
        p_, q_, r_ = Om
        cross = (q_ * r_ * (Jz - Jy), p_ * r_ * (Jx - Jz), p_ * q_ * (Jy - Jx))  # Ω × JΩ
        J3 = (Jx, Jy, Jz)
        ua = [0.0, 0.0, 0.0]
        for j in range(3):
            i = 3 + j
            e = X[i] - Thd[j]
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
        # metrics bookkeeping (every sample)
        ep_norm.append(epn)
        for i in range(3):
            e_abs[i].append(ep[i])
        for j in range(3):
            e_abs[3 + j].append(X[3 + j] - Thd[j])
        for j in range(4):
            u_hist[j].append(U[j])
        # 5. log row k
        if k % sc.decimation == 0 or log_all:
            row = [t] + list(X) + list(Pd) + [Thd[0], Thd[1], psid] + list(U)
            row += list(s) if has_s else [None] * 6
            row += (list(lam1) + list(lam2)) if has_lam else [None] * 12
            row += [phr, thr, ux, uy, uz]
            rows.append(row)
        # 6. integrate the plant with U held
        upos = (ux, uy, uz)
        for j in range(nsub):
            X = rk4(t + j * h, X, U, upos, h)
        if noise:
            if noise_pattern == 0:
                X = [X[i] * (1.0 + noise * ((k + i) % 3 - 1)) for i in range(12)]
            else:
                X = [X[i] * (1.0 + noise * 0.5 * ((7 * k + 3 * i) % 5 - 2))
                     for i in range(12)]
        # 7. controller state updates (forward Euler)
        if ctype == 'pid':
            for i in range(6):
                ie[i] += Ts * A[i]
        else:
            for i in range(6):
                I[i] += Ts * A[i]
            if ctype in ('astsmc', 'stsmc'):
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
    res.columns = COLUMNS
    res.rows = rows
    res.status = status
    res.divergence_time = div_t
    res.divergence_reason = div_reason
    res.events = events
    res.samples = N
    res.samples_run = len(ep_norm)
    res.final_state = X
    # metrics (§7)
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
    if ctype == 'astsmc':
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
