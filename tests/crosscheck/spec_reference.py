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
# Scenario resolution (docs/scenario-reference.md defaults)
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
    """Scenario with every value resolved (docs/scenario-reference.md)."""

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
        # docs/controller.md#adaptive-integral-gain: the adaptations of the integral gain L (astsmc only)
        dl = _get(c, 'dual_layer', {})
        self.dl_a0 = vec6(_get(dl, 'a0', None), 2.0)
        self.dl_l_init = vec6(_get(dl, 'l_init', None), [1, 1, 1, 20, 20, 20])
        self.dl_alpha = float(_get(dl, 'alpha', 0.9))
        self.dl_margin = vec6(_get(dl, 'margin', None), [0.05, 0.05, 0.05, 1, 1, 1])
        self.dl_tau = float(_get(dl, 'tau', 0.1))
        self.dl_r0 = vec6(_get(dl, 'r0', None), [0.5, 0.5, 0.5, 10, 10, 10])
        self.dl_gamma = vec6(_get(dl, 'gamma', None), [1, 1, 1, 20, 20, 20])
        self.dl_l_min = vec6(_get(dl, 'l_min', None), [0.05, 0.05, 0.05, 1, 1, 1])
        self.dl_l_max = vec6(_get(dl, 'l_max', None), [20, 20, 20, 400, 400, 400])
        self.dl_r_max = vec6(_get(dl, 'r_max', None), [5, 5, 5, 100, 100, 100])
        br = _get(c, 'barrier', {})
        self.br_a0 = vec6(_get(br, 'a0', None), 2.0)
        self.br_l_init = vec6(_get(br, 'l_init', None), [1, 1, 1, 20, 20, 20])
        self.br_width = vec6(_get(br, 'width', None), [0.1, 0.1, 0.1, 0.5, 0.5, 0.5])
        self.br_l_floor = vec6(_get(br, 'l_floor', None), [1, 1, 1, 20, 20, 20])
        self.br_k_reach = vec6(_get(br, 'k_reach', None), [10, 10, 10, 200, 200, 200])
        self.br_l_max = vec6(_get(br, 'l_max', None), [20, 20, 20, 400, 400, 400])
        # docs/controller.md#anti-windup
        self.anti_windup = _get(c, 'anti_windup', 'none')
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
        self._layers(d)
        for key, allowed in (('ctype', ('astsmc', 'stsmc', 'smc', 'pid')),
                             ('adaptation', ('paper', 'shtessel', 'dual_layer', 'barrier')),
                             ('anti_windup', ('none', 'freeze')),
                             ('switching_form', ('integral', 'literal')),
                             ('ref_type', ('helix', 'lemniscate', 'setpoint'))):
            if getattr(self, key) not in allowed:
                raise ValueError('%s: %r' % (key, getattr(self, key)))


    def _layers(self, d):
        """docs/realistic-world.md#wind wind, docs/realistic-world.md#rotors-and-motors actuators, docs/realistic-world.md#sensors sensors, docs/realistic-world.md#random-numbers seed (defaults as shown there)."""
        self.seed = int(_get(d, 'seed', 1))
        if not 0 <= self.seed < 2 ** 64:
            raise ValueError('seed: %r' % self.seed)
        w = _get(d, 'wind', {})
        self.wind_mean = [float(a) for a in _get(w, 'mean', [0, 0, 0])]
        self.gusts = []   # (t_start, rise, hold, fall, amplitude[3])
        for gst in _get(w, 'gusts', []) or []:
            amp = gst.get('amplitude')
            amp = [float(amp)] * 3 if isinstance(amp, (int, float)) else \
                [float(a) for a in amp]
            self.gusts.append((float(gst['t_start']), float(gst['rise']),
                               float(_get(gst, 'hold', 0.0)), float(gst['fall']), amp))
        tb = _get(w, 'turbulence', {})
        self.turb_model = _get(tb, 'model', 'none')
        if self.turb_model not in ('none', 'dryden'):
            raise ValueError('wind.turbulence.model: %r' % self.turb_model)
        self.w20 = float(_get(tb, 'w20', 7.72))
        self.turb_altitude = float(_get(tb, 'altitude', 3.0))
        a = tb.get('airspeed') if tb else None
        self.turb_airspeed = None if a is None else float(a)
        a = tb.get('heading') if tb else None
        self.turb_heading = None if a is None else float(a)
        # the wind columns exist when the wind is not identically zero (brief)
        self.has_wind = (any(v != 0.0 for v in self.wind_mean) or bool(self.gusts) or
                         self.turb_model == 'dryden')
        ac = _get(d, 'actuators', {})
        self.act_model = _get(ac, 'model', 'ideal')
        if self.act_model not in ('ideal', 'rotors'):
            raise ValueError('actuators.model: %r' % self.act_model)
        self.layout = _get(ac, 'layout', 'x')
        if self.layout not in ('x', 'plus'):
            raise ValueError('actuators.layout: %r' % self.layout)
        self.arm = float(_get(ac, 'arm', 0.165))
        self.k_eta = float(_get(ac, 'thrust_coefficient', 5.0e-6))
        self.c_tau = float(_get(ac, 'yaw_coefficient', 0.02))
        self.speed_min = float(_get(ac, 'speed_min', 0.0))
        self.speed_max = float(_get(ac, 'speed_max', 1000.0))
        self.motor_tau = float(_get(ac, 'time_constant', 0.05))
        self.allocation = _get(ac, 'allocation', 'px4')
        if self.allocation not in ('clip', 'px4'):
            raise ValueError('actuators.allocation: %r' % self.allocation)
        if self.act_model == 'rotors' and self.coupling != 'attitude':
            raise ValueError('actuators.model rotors needs vehicle.coupling attitude')
        # docs/realistic-world.md#faults faults: (type, fields, t_start, t_end) with t_end inf = never
        self.faults = []
        for fl in _get(d, 'faults', []) or []:
            te = fl.get('t_end')
            self.faults.append({'type': fl['type'], 'rotor': fl.get('rotor'),
                                'effectiveness': fl.get('effectiveness'),
                                'scale': fl.get('scale'), 'channel': fl.get('channel'),
                                't_start': float(_get(fl, 't_start', 0.0)),
                                't_end': math.inf if te is None else float(te)})
            if fl['type'] not in ('rotor', 'thrust_limit', 'sensor_dropout'):
                raise ValueError('faults: type %r' % fl['type'])
            if fl['type'] != 'sensor_dropout' and self.act_model != 'rotors':
                raise ValueError('faults: %s needs actuators.model rotors' % fl['type'])
        se = _get(d, 'sensors', {})
        self.sens_model = _get(se, 'model', 'ideal')
        if self.sens_model not in ('ideal', 'noisy'):
            raise ValueError('sensors.model: %r' % self.sens_model)
        self.sens = {}
        for ch, (std, bias, rate, delay) in SENSOR_DEFAULTS.items():
            cd = _get(se, ch, {})
            self.sens[ch] = (float(_get(cd, 'std', std)), float(_get(cd, 'bias', bias)),
                             float(_get(cd, 'rate', rate)), float(_get(cd, 'delay', delay)))


# docs/realistic-world.md#sensors channel defaults: (std, bias, rate Hz, delay s)
SENSOR_DEFAULTS = {'position': (0.001, 0.0, 200.0, 0.005),
                   'velocity': (0.01, 0.0, 200.0, 0.005),
                   'attitude': (0.0035, 0.0, 200.0, 0.005),
                   'rates': (0.0022, 0.001, 1000.0, 0.0)}


def load_scenario(path):
    with open(path) as f:
        return Scenario(parse_yaml(f.read()))


# ----------------------------------------------------------------------------------------
# Helpers (docs/conventions.md)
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
        self.gusts = sc.gusts
        self.dryden = Dryden(sc) if sc.turb_model == 'dryden' else None

    def at_sample(self, t):
        """w_k at t_k = t; must be called once per sample, in order."""
        w = list(self.mean)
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


# ----------------------------------------------------------------------------------------
# Simulation (docs/controller.md, docs/model.md#discrete-time-execution)
# ----------------------------------------------------------------------------------------

COLUMNS = (['t', 'x', 'y', 'z', 'phi', 'theta', 'psi', 'vx', 'vy', 'vz',
            'dphi', 'dtheta', 'dpsi', 'x_d', 'y_d', 'z_d', 'phi_d', 'theta_d', 'psi_d',
            'u1', 'u2', 'u3', 'u4'] +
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
            row = [t] + list(X) + list(Pd) + [Thd[0], Thd[1], psid] + list(U)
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
