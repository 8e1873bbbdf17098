#!/usr/bin/env python3
"""Independent resolution of the input for crosscheck.py (docs/scenario-reference.md): a preset
plus --set lines, or a scenario file, resolved without the C++ loader, to compare with the
scenario.yaml the C++ wrote."""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import spec_reference as R  # noqa: E402

# Independent resolution of the input (docs/scenario-reference.md), to check the C++ loader too: the
# reference simulates the C++-resolved scenario.yaml, so a key the loader dropped or
# misread would otherwise go unnoticed.
PRESETS = {'paper': {}, 'paper-eq1': {'vehicle': {'coupling': 'none'}},
           'paper-deadband': {'controller': {'adaptation': 'shtessel', 'mu': 0.05}}}
# docs/scenario-reference.md#presets
PRESETS['paper-wind'] = {
    'controller': {'adaptation': 'shtessel', 'mu': 0.05,
                   'model': {'drag': 0.02, 'rot_drag': 0.02}},
    'wind': {'mean': [2, 0, 0],
             'gusts': [{'t_start': 8, 'rise': 1, 'hold': 2, 'fall': 1, 'amplitude': [0, 3, 0]}],
             'turbulence': {'model': 'dryden', 'w20': 15.43, 'altitude': 3}},
    'vehicle': {'drag': 0.4, 'rot_drag': 0.02},
    'seed': 1}
PRESETS['paper-realistic'] = dict(PRESETS['paper-wind'], actuators={'model': 'rotors'},
                                  sensors={'model': 'noisy'})
# docs/realistic-world.md#faults: rotor 2 at 70 % from t = 5 s
PRESETS['paper-rotor-fault'] = dict(PRESETS['paper-realistic'], faults=[
    {'type': 'rotor', 'rotor': 2, 'effectiveness': 0.7, 't_start': 5}])
COMMON_ATTRS = ('duration', 'Ts', 'substeps', 'm', 'kf', 'kr', 'J', 'g', 'coupling', 'X0',
                'ref_type', 'yaw_type', 'yaw_offset', 'yaw_amp', 'yaw_omega', 'sines', 'steps',
                'ctype', 'cm', 'ckf', 'ckr', 'cJ', 'cg', 'wn', 'zeta', 'thrust_floor',
                'max_tilt', 'steady_after', 'settle_band', 'decimation',
                # the layers (docs/realistic-world.md#wind, docs/realistic-world.md#rotors-and-motors, docs/realistic-world.md#sensors, docs/realistic-world.md#random-numbers)
                'seed', 'wind_mean', 'gusts', 'turb_model', 'w20', 'turb_altitude',
                'turb_airspeed', 'turb_heading', 'has_wind', 'act_model', 'layout', 'arm',
                'k_eta', 'c_tau', 'speed_min', 'speed_max', 'motor_tau', 'allocation',
                'sens_model', 'sens',
                # anti-windup (docs/controller.md#anti-windup) and faults
                # (docs/realistic-world.md#faults)
                'anti_windup', 'faults')
CTRL_ATTRS = {'astsmc': ('alpha1', 'beta1', 'beta2', 'beta3', 'omega1', 'gamma1', 'chi',
                         'epsilon', 'lambda1_init', 'mu', 'adaptation', 'lambda1_min', 'eta',
                         'switching_form', 'dl_a0', 'dl_l_init', 'dl_alpha', 'dl_margin',
                         'dl_tau', 'dl_r0', 'dl_gamma', 'dl_l_min', 'dl_l_max', 'dl_r_max',
                         'br_a0', 'br_l_init', 'br_width', 'br_l_floor', 'br_k_reach',
                         'br_l_max'),
              'stsmc': ('alpha1', 'beta1', 'beta2', 'beta3', 'st_lambda1', 'st_lambda2'),
              'smc': ('alpha1', 'beta1', 'beta2', 'beta3', 'smc_k', 'smc_phi'),
              'pid': ('kp', 'ki', 'kd')}


def merge(base, over):
    if isinstance(base, dict) and isinstance(over, dict):
        out = dict(base)
        for k, v in over.items():
            out[k] = merge(base[k], v) if k in base else v
        return out
    return over


def resolve_input(src, sets):
    if src in PRESETS:
        d = json.loads(json.dumps(PRESETS[src]))
    else:
        with open(src) as f:
            d = R.parse_yaml(f.read())
    for item in sets:
        key, val = item.split('=', 1)
        v = R.parse_flow(val)
        for part in reversed(key.split('.')):
            v = {part: v}
        d = merge(d, v)
    return R.Scenario(d)


def same_value(a, b):
    if isinstance(a, dict) and isinstance(b, dict):
        return sorted(a) == sorted(b) and all(same_value(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(same_value(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float):
        return a == b or abs(a - b) <= 1e-12 * max(abs(a), abs(b))
    return a == b


def resolution_diffs(mine, theirs):
    diffs = []
    for attr in COMMON_ATTRS + CTRL_ATTRS[theirs.ctype]:
        a, b = getattr(mine, attr), getattr(theirs, attr)
        if not same_value(a, b):
            diffs.append('resolved %s: from the input %r, C++ scenario.yaml %r' % (attr, a, b))
    ra, rb = R.make_reference(mine), R.make_reference(theirs)
    for t in (0.0, 0.37, 1.3, 7.9):
        if not same_value(list(ra(t)), list(rb(t))):
            diffs.append('resolved reference differs at t=%g: %r vs %r' % (t, ra(t), rb(t)))
    return diffs


def source_columns(key):
    """Logged columns a summary quantity is computed from (for rounding sensitivity)."""
    parts = key.split('.')
    if parts[0] in ('chattering', 'energy'):
        return {parts[1]}
    if parts[0] == 'axes':
        return {parts[1], parts[1] + '_d'}
    if parts[0] == 'final_state':
        return {parts[1]}
    if parts[0] == 'rotor_chattering':
        return {parts[1]}
    if key == 'metrics.max_tilt_deg':
        return {'phi', 'theta'}
    if key in ('metrics.saturation_share', 'metrics.limited_share'):
        return {'u1', 'u2', 'u3', 'u4'}
    if parts[0] in ('lambda1', 'lambda2'):
        return {'s_' + parts[2]}
    if key == 'metrics.settling_time':
        return {'x', 'y', 'z'}
    if key in ('events.thrust_floor',):
        return {'u_z'}
    if key in ('events.asin_clamp', 'events.max_tilt_phi'):
        return {'phi_cmd'}
    if key == 'events.max_tilt_theta':
        return {'theta_cmd'}
    return set()
