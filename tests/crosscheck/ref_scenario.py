#!/usr/bin/env python3
"""A resolved scenario for the reference (spec_reference.py): the defaults of
docs/scenario-reference.md re-applied for every absent key, and the helpers sign, sig
(docs/conventions.md)."""
import math

from ref_yaml import parse_yaml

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
        # docs/realistic-world.md#wind-profile: knots (t_i, v_i), held outside, linear between
        prof = _get(w, 'profile', None) or {}
        self.profile_times = [float(t) for t in prof.get('times', [])] if prof else []
        self.profile_values = ([[float(a) for a in v] for v in prof.get('values', [])]
                               if prof else [])
        if len(self.profile_values) != len(self.profile_times) or any(
                b <= a for a, b in zip(self.profile_times, self.profile_times[1:])):
            raise ValueError('wind.profile: %r' % prof)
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
                         bool(self.profile_times) or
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
