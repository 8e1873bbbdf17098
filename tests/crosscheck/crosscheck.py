#!/usr/bin/env python3
"""Cross-check the C++ quadtwist against the independent Python reference of its docs.

For every case: run `QUADTWIST run SCENARIO --out DIR --no-plots [--set ...]`, read
DIR/timeseries.csv, DIR/scenario.yaml and DIR/summary.json, simulate the resolved
scenario with spec_reference.py and compare every logged row and the summary.

    python3 tests/crosscheck/crosscheck.py --quadtwist build-h5/quadtwist [--quick]
        [--only SUBSTRING] [--verbose] [--keep DIR]

Tolerances: position / angle columns (x, y, z, phi, theta, psi, their *_d, the raw
phi_cmd / theta_cmd) 1e-6 absolute (m, rad); t 1e-9; every other column 1e-6 relative to
the column's scale (max(1, max |value|)).  Summary: status, divergence time, samples run,
event counts, settling time (overall and per axis) must agree exactly (to 1e-9 s); final
and max lambda1 / lambda2, RMSE, IAE, ITAE, steady-window RMSE and max |e|, chattering
index, control energy and the final state to 1e-6 relative (positions/angles 1e-6 abs).
The resolved scenario.yaml is also checked against an independent resolution of the
input (preset + --set, or the random scenario file) so loader errors cannot hide.

Layers (docs/realistic-world.md#wind wind, docs/realistic-world.md#rotors-and-motors rotors, docs/realistic-world.md#sensors sensors, docs/realistic-world.md#random-numbers seeds, docs/scenario-reference.md#presets presets paper-wind and
paper-realistic): the reference predicts which extra columns exist (wind_x..z when the
wind is not identically zero; f1..f4, u*_alloc, u*_act with `actuators.model: rotors`;
y_x..y_dpsi with `sensors.model: noisy`); a missing or unexpected column is a mismatch.
y_x..y_psi are compared like positions / angles (1e-6 abs), the others relatively.
Summary: metrics.max_tilt_deg, metrics.saturation_share (a count / samples: exact) and
metrics.rotor_chattering.f1..f4 (1e-6 relative).  Before any case, the unit checks of
selftest_layers.py run (Philox4x32-10 KATs, Dryden discretization, px4 desaturation hand
cases, motor lag, sensor indices); a failure there fails the run.  Random scenarios: the
first 3 (--quick) / 10 are the layer-free ones of the earlier versions; the others add
random layers (wind mean / gusts / Dryden, rotors x|plus clip|px4 with random limits
and lag, noisy sensors with random rate / delay / std / bias, random 64-bit seeds).

Rounding sensitivity: near s = 0, sign(s) and sig(s)^1/2 can amplify rounding
differences exponentially (discrete super-twisting chatter).  When a value is out of
tolerance, the reference is re-run three times with rounding-level perturbations (RK4
sum rounded differently; 1e-13 relative state noise, two patterns).  If one of them moves
that column by at least 1/3 of the C++ deviation (and summary values derived from such a
column), the difference is reported as "rounding-sensitive" and the case as PASS*;
otherwise it is a MISMATCH.  Exit 0 if no case has a MISMATCH, 1 otherwise.
"""
import argparse
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import spec_reference as R  # noqa: E402

ABS_COLS = {'x', 'y', 'z', 'phi', 'theta', 'psi', 'x_d', 'y_d', 'z_d', 'phi_d', 'theta_d',
            'psi_d', 'phi_cmd', 'theta_cmd', 'y_x', 'y_y', 'y_z', 'y_phi', 'y_theta', 'y_psi'}
ABS_TOL = 1e-6
REL_TOL = 1e-6
T_TOL = 1e-9
# columns docs/metrics.md#outputs-of-a-run requires (plus the raw-command columns the C++ writes, compared if present)
REQUIRED = R.COLUMNS[:41]


# ----------------------------------------------------------------------------------------
# Cases
# ----------------------------------------------------------------------------------------

def case(name, src, sets=(), quick=True, note=''):
    return {'name': name, 'src': src, 'sets': list(sets), 'quick': quick, 'note': note}


def D(x):
    return 'duration=%g' % x


def fixed_cases():
    C = []
    # presets
    C.append(case('preset paper (3 s)', 'paper', [D(3)]))
    C.append(case('preset paper-eq1 (3 s)', 'paper-eq1', [D(3)]))
    C.append(case('preset paper-deadband (3 s)', 'paper-deadband', [D(3)]))
    C.append(case('preset paper, full 20 s (diverges ~15.4 s)', 'paper', []))
    C.append(case('preset paper-deadband, full 20 s', 'paper-deadband', [], quick=False))
    C.append(case('preset paper-eq1, full 20 s', 'paper-eq1', [], quick=False))
    C.append(case('paper, duration=15.445: divergence exactly at X_N', 'paper', [D(15.445)],
                  note='X_N is checked too (docs/decisions.md #1; the definitions are silent)'))
    # controllers
    C.append(case('astsmc adaptation=shtessel mu=0.01', 'paper',
                  [D(3), 'controller.adaptation=shtessel', 'controller.mu=0.01']))
    C.append(case('astsmc shtessel, lambda1_min=0.5 eta=2, mu=0.05', 'paper',
                  [D(3), 'controller.adaptation=shtessel', 'controller.mu=0.05',
                   'controller.lambda1_min=0.5', 'controller.eta=2']))
    C.append(case('astsmc switching_form=literal', 'paper',
                  [D(3), 'controller.switching_form=literal']))
    C.append(case('astsmc literal + shtessel mu=0.05', 'paper',
                  [D(3), 'controller.switching_form=literal',
                   'controller.adaptation=shtessel', 'controller.mu=0.05']))
    C.append(case('astsmc mu=0.02 (paper adaptation, dead-band), lambda1_init=3', 'paper',
                  [D(3), 'controller.mu=0.02', 'controller.lambda1_init=3']))
    C.append(case('stsmc defaults', 'paper', [D(3), 'controller.type=stsmc']))
    C.append(case('stsmc lambda1=8 (limit cycle)', 'paper',
                  [D(4), 'controller.type=stsmc', 'controller.lambda1=[8,8,8,10,10,10]',
                   'controller.lambda2=[3,3,3,20,20,20]']))
    C.append(case('smc boundary_layer=0', 'paper', [D(3), 'controller.type=smc']))
    C.append(case('smc boundary_layer=0.05', 'paper',
                  [D(3), 'controller.type=smc', 'controller.boundary_layer=0.05',
                   'controller.k=[3,3,3,5,5,5]']))
    C.append(case('pid defaults', 'paper', [D(3), 'controller.type=pid']))
    C.append(case('pid, ki on attitude', 'paper',
                  [D(3), 'controller.type=pid', 'controller.ki=[1,2,3,4,5,6]']))
    # references
    C.append(case('reference lemniscate', 'paper',
                  [D(3), 'reference.type=lemniscate', 'reference.amplitude=1.5',
                   'reference.omega=0.8', 'reference.center=[0.2,-0.3]']))
    C.append(case('reference setpoint', 'paper',
                  [D(3), 'reference.type=setpoint', 'reference.position=[0.5,-0.4,1.2]']))
    C.append(case('reference helix moved, yaw sine', 'paper',
                  [D(3), 'reference.center=[0.5,0.5]', 'reference.radius=0.7',
                   'reference.omega=1.1', 'reference.z0=0.5', 'reference.climb_rate=-0.05',
                   'reference.yaw={type: sine, offset: 0.2, amplitude: 0.4, omega: 1.5}']))
    C.append(case('setpoint + yaw sine, stsmc', 'paper',
                  [D(3), 'reference.type=setpoint', 'controller.type=stsmc',
                   'reference.yaw={type: sine, offset: 0.0, amplitude: 0.3, omega: 2}']))
    # disturbances
    C.append(case('step disturbance (off-grid t_on/t_off)', 'paper',
                  [D(3), 'disturbance=[{type: step, offset: [0.8,-0.5,1.0,0.3,-0.2,0.1], '
                   't_on: [0.5003,0.7003,1.0003,1.2003,1.5003,0.3003], t_off: 2.2003}]']))
    C.append(case('step disturbance on the sample grid (t_on=1, t_off=2)', 'paper',
                  [D(3), 'disturbance=[{type: step, offset: [0.8,-0.5,1.0,0.3,-0.2,0.1], '
                   't_on: 1.0, t_off: 2.0}]'],
                  note='RK4 stage times t_k + j*h (+ h/2, + h) land on t_on/t_off exactly, so '
                       'both sides must compute t the same way (decisions.md #18) to agree'))
    C.append(case('sine disturbance with phase/offset + step, pid', 'paper',
                  [D(3), 'controller.type=pid',
                   'disturbance=[{type: sine, amplitude: [0.3,0.2,0.4,1,2,0.5], '
                   'omega: [1,2,3,4,5,6], phase: [0.1,0.2,0.3,0.4,0.5,0.6], '
                   'offset: [0.05,-0.05,0.1,0,0.2,-0.1]}, '
                   '{type: step, offset: 0.2, t_on: 0.7777}]']))
    C.append(case('no disturbance, hover at the reference (docs/testing.md#test-oracles)', 'paper',
                  [D(2), 'disturbance=[]', 'reference.type=setpoint',
                   'reference.position=[0,0,0]', 'reference.yaw={value: 0}']))
    # integration / sampling
    C.append(case('substeps=2', 'paper', [D(3), 'substeps=2']))
    C.append(case('substeps=4, stsmc', 'paper', [D(2), 'substeps=4', 'controller.type=stsmc']))
    C.append(case('decimation=5', 'paper', [D(3), 'output.decimation=5']))
    C.append(case('decimation=7, N not a multiple', 'paper-deadband',
                  [D(2.5), 'output.decimation=7']))
    C.append(case('sample_time=0.002, substeps 3', 'paper',
                  [D(3), 'sample_time=0.002', 'substeps=3', 'controller.type=smc',
                   'controller.boundary_layer=0.1']))
    # model mismatch
    C.append(case('model mismatch (mass, drag, inertia, gravity)', 'paper-deadband',
                  [D(3), 'controller.model={mass: 1.2, drag: 0.05, rot_drag: 0.01, '
                   'inertia: [0.006, 0.005, 0.012], gravity: 9.7}']))
    C.append(case('model mismatch: model drag only (rot_drag follows model drag)', 'paper',
                  [D(3), 'controller.type=pid', 'controller.model={drag: 0.1, mass: 0.8}']))
    C.append(case('vehicle drag only (rot_drag follows), heavier vehicle', 'paper',
                  [D(3), 'controller.type=stsmc',
                   'vehicle={mass: 1.5, drag: 0.08, inertia: [0.007, 0.008, 0.015]}']))
    C.append(case('N = round(duration/Ts) at an exact tie (1000.5 -> 1001)', 'paper',
                  ['duration=0.97705078125', 'sample_time=0.0009765625'],
                  note='Ts = 2^-10 and duration = 1000.5 Ts, both exact in binary'))
    # divergence by the angle criterion, with decimation
    C.append(case('divergence by |psi| > 10 rad (yaw sine near 10 rad), decimation 3', 'paper',
                  [D(3), 'output.decimation=3',
                   'reference.yaw={type: sine, offset: 9.8, amplitude: 0.5, omega: 3}',
                   'initial_state={attitude: [0, 0, 9.8]}']))
    # limits
    C.append(case('max_tilt=0.3 engaged (far setpoint)', 'paper',
                  [D(3), 'controller.max_tilt=0.3', 'reference.type=setpoint',
                   'reference.position=[4,-3,1]', 'controller.type=pid']))
    C.append(case('max_tilt=0.3 on the paper helix', 'paper',
                  [D(3), 'controller.max_tilt=0.3']))
    C.append(case('thrust_floor=9 engaged (descending setpoint)', 'paper',
                  [D(3), 'controller.thrust_floor=9', 'reference.type=setpoint',
                   'reference.position=[0,0,-2]', 'controller.type=smc']))
    C.append(case('thrust_floor=5 with astsmc helix', 'paper',
                  [D(3), 'controller.thrust_floor=5']))
    # initial state, coupling none
    C.append(case('initial state off the reference (attitude, rates)', 'paper',
                  [D(3), 'initial_state={position: [0.3,-0.2,0.5], velocity: [0.1,0.2,-0.1],'
                   ' attitude: [0.1,-0.15,0.3], rates: [0.2,-0.1,0.05]}']))
    C.append(case('coupling none with pid', 'paper-eq1', [D(3), 'controller.type=pid']))
    C.append(case('coupling none with smc boundary layer', 'paper-eq1',
                  [D(3), 'controller.type=smc', 'controller.boundary_layer=0.02']))
    C.extend(layer_cases())
    return C


# drag of a real 1 kg quadrotor (docs/realistic-world.md#wind note), so that the wind matters; rot_drag kept
DRAG = ['vehicle.drag=0.4', 'vehicle.rot_drag=0.02']
DRYDEN = 'wind.turbulence.model=dryden'


def layer_cases():
    """docs/realistic-world.md#wind wind, docs/realistic-world.md#rotors-and-motors actuators, docs/realistic-world.md#sensors sensors, docs/realistic-world.md#random-numbers seeds, docs/scenario-reference.md#presets presets."""
    C = []
    # --- wind (docs/realistic-world.md#wind)
    C.append(case('wind: mean only', 'paper-deadband',
                  [D(3)] + DRAG + ['wind.mean=[2,-1,0.3]']))
    C.append(case('wind: mean, paper drag 0.02 (vehicle barely moved), stsmc', 'paper',
                  [D(2), 'controller.type=stsmc', 'wind.mean=[5,3,-1]']))
    C.append(case('wind: two gusts (off-grid start, hold absent = 0), no mean', 'paper-deadband',
                  [D(3)] + DRAG +
                  ['wind.gusts=[{t_start: 0.3003, rise: 0.5, hold: 0.4, fall: 0.7, '
                   'amplitude: [3, -1, 0.5]}, {t_start: 1.2, rise: 0.25, fall: 1.1, '
                   'amplitude: [-2, 2.5, 0]}]']))
    C.append(case('wind: gust on the sample grid + mean, turbulence none with w20 given',
                  'paper-deadband', [D(3)] + DRAG +
                  ['wind.mean=[1,0,0]', 'wind.turbulence.w20=23.15',
                   'wind.gusts=[{t_start: 1, rise: 0.5, hold: 0.5, fall: 0.5, '
                   'amplitude: [0, 3, 0]}]']))
    C.append(case('dryden defaults (w20 7.72, 3 m), mean [2,0,0], seed 1', 'paper-deadband',
                  [D(3)] + DRAG + [DRYDEN, 'wind.mean=[2,0,0]']))
    C.append(case('dryden severe, altitude 20, airspeed 5, heading 0.7, no mean, seed 42',
                  'paper-deadband', [D(3)] + DRAG +
                  [DRYDEN, 'wind.turbulence.w20=23.15', 'wind.turbulence.altitude=20',
                   'wind.turbulence.airspeed=5', 'wind.turbulence.heading=0.7', 'seed=42']))
    C.append(case('dryden, no mean (V = 1, heading 0), altitude 1 (clamped), seed 2^64-1',
                  'paper-deadband', [D(3)] + DRAG +
                  [DRYDEN, 'wind.turbulence.w20=15.43', 'wind.turbulence.altitude=1',
                   'seed=18446744073709551615']))
    C.append(case('dryden, mean [1,1,0] (heading 45 deg from the mean, V = |mean|), alt 50, '
                  'large seed', 'paper-deadband', [D(3)] + DRAG +
                  [DRYDEN, 'wind.mean=[1,1,0]', 'wind.turbulence.altitude=50',
                   'wind.turbulence.w20=15.43', 'seed=123456789012345']))
    C.append(case('dryden, mean [0.6,0,0.8]: |mean| = 1 in 3-D (0.6 horizontal), seed 5',
                  'paper-deadband', [D(3)] + DRAG +
                  [DRYDEN, 'wind.mean=[0.6,0,0.8]', 'wind.turbulence.w20=23.15', 'seed=5'],
                  note='V = max(|mean|, 1): the 3-D norm 1.0 here (horizontal 0.6 -> 1 too); '
                       'mean [1.5,0,2] below tells the readings apart'))
    C.append(case('dryden, mean [1.5,0,2] (|mean| 2.5 in 3-D, 1.5 horizontal), seed 6',
                  'paper-deadband', [D(3)] + DRAG +
                  [DRYDEN, 'wind.mean=[1.5,0,2]', 'wind.turbulence.w20=23.15', 'seed=6'],
                  note='V = 3-D norm of the mean (brief); a horizontal-norm reading gives 1.5'))
    C.append(case('dryden, heading given, mean present (heading overrides), airspeed 12',
                  'paper', [D(2), 'controller.type=pid'] + DRAG +
                  [DRYDEN, 'wind.mean=[-2,1,0]', 'wind.turbulence.heading=-2.5',
                   'wind.turbulence.airspeed=12', 'wind.turbulence.w20=15.43', 'seed=9']))
    C.append(case('dryden, Ts 0.002, substeps 3, smc, seed 77', 'paper-deadband',
                  [D(3), 'sample_time=0.002', 'substeps=3', 'controller.type=smc',
                   'controller.boundary_layer=0.05'] + DRAG +
                  [DRYDEN, 'wind.mean=[3,-2,0]', 'wind.turbulence.w20=23.15', 'seed=77']))
    C.append(case('dryden, airspeed 1000, Ts 0.002: tau_w = 3 ms ~ Ts (Q_d away from the '
                  'small-beta*Ts series), seed 31', 'paper-deadband',
                  [D(2), 'sample_time=0.002', 'substeps=2'] + DRAG +
                  [DRYDEN, 'wind.turbulence.airspeed=1000', 'wind.turbulence.w20=7.72',
                   'seed=31']))
    C.append(case('dryden + gust + mean, coupling none (eq. 1 literally)', 'paper-eq1',
                  [D(2), 'controller.type=pid'] + DRAG +
                  [DRYDEN, 'wind.mean=[1,2,0]', 'seed=3',
                   'wind.gusts=[{t_start: 0.5, rise: 0.4, hold: 0.1, fall: 0.4, '
                   'amplitude: [1, 1, 1]}]']))
    # --- actuators (docs/realistic-world.md#rotors-and-motors)
    C.append(case('rotors x defaults (px4, lag 0.05 s)', 'paper-deadband',
                  [D(3), 'actuators.model=rotors']))
    C.append(case('rotors plus, px4, lag 0.05', 'paper-deadband',
                  [D(3), 'actuators.model=rotors', 'actuators.layout=plus']))
    C.append(case('rotors x clip, time_constant 0', 'paper-deadband',
                  [D(3), 'actuators.model=rotors', 'actuators.allocation=clip',
                   'actuators.time_constant=0']))
    C.append(case('rotors x px4, time_constant 0, substeps 3', 'paper-deadband',
                  [D(3), 'substeps=3', 'actuators.model=rotors', 'actuators.time_constant=0']))
    C.append(case('rotors x px4 saturating (speed_max 750: u1 <= 11.25 N), lag 0.05',
                  'paper-deadband', [D(3), 'actuators.model=rotors', 'actuators.speed_max=750']))
    C.append(case('rotors x clip saturating (speed_max 750, speed_min 150)', 'paper-deadband',
                  [D(3), 'actuators.model=rotors', 'actuators.speed_max=750',
                   'actuators.speed_min=150', 'actuators.allocation=clip']))
    C.append(case('rotors plus px4 saturating, substeps 3, lag 0.05', 'paper-deadband',
                  [D(3), 'substeps=3', 'actuators.model=rotors', 'actuators.layout=plus',
                   'actuators.speed_max=760', 'actuators.speed_min=100']))
    C.append(case('rotors plus clip saturating, time_constant 0', 'paper-deadband',
                  [D(3), 'actuators.model=rotors', 'actuators.layout=plus',
                   'actuators.speed_max=760', 'actuators.allocation=clip',
                   'actuators.time_constant=0']))
    C.append(case('rotors x px4, yaw saturating (yaw_coefficient 0.004, yaw sine), lag 0.02',
                  'paper-deadband',
                  [D(3), 'actuators.model=rotors', 'actuators.yaw_coefficient=0.004',
                   'actuators.time_constant=0.02', 'actuators.speed_max=820',
                   'reference.yaw={type: sine, offset: 0, amplitude: 1.0, omega: 3}']))
    C.append(case('rotors x px4, speed_min 450 (f_min 1.01 N), descending setpoint: '
                  'thrust never raised (reduce_only)', 'paper',
                  [D(3), 'controller.type=smc', 'controller.boundary_layer=0.05',
                   'reference.type=setpoint', 'reference.position=[0.5,0,-1.5]',
                   'reference.yaw={type: sine, offset: 0, amplitude: 0.8, omega: 4}',
                   'actuators.model=rotors', 'actuators.speed_min=450',
                   'actuators.time_constant=0.02']))
    C.append(case('rotors plus px4, speed_min 450, descending setpoint, astsmc', 'paper-deadband',
                  [D(3), 'reference.type=setpoint', 'reference.position=[-0.5,0.3,-1.5]',
                   'actuators.model=rotors', 'actuators.layout=plus',
                   'actuators.speed_min=450']))
    C.append(case('rotors, other geometry (arm 0.25, k_eta 8e-6), px4, stsmc', 'paper',
                  [D(3), 'controller.type=stsmc', 'actuators.model=rotors',
                   'actuators.arm=0.25', 'actuators.thrust_coefficient=8e-6',
                   'actuators.speed_max=600']))
    C.append(case('rotors px4, smc boundary layer', 'paper',
                  [D(3), 'controller.type=smc', 'controller.boundary_layer=0.05',
                   'actuators.model=rotors']))
    C.append(case('rotors px4 saturating, pid far setpoint', 'paper',
                  [D(3), 'controller.type=pid', 'reference.type=setpoint',
                   'reference.position=[2,-1,2]', 'actuators.model=rotors',
                   'actuators.speed_max=800']))
    C.append(case('rotors px4, astsmc paper adaptation (mu 0), Ts 0.002 substeps 2', 'paper',
                  [D(3), 'sample_time=0.002', 'substeps=2', 'actuators.model=rotors']))
    # --- sensors (docs/realistic-world.md#sensors)
    C.append(case('sensors noisy defaults, seed 1', 'paper-deadband',
                  [D(3), 'sensors.model=noisy']))
    C.append(case('sensors noisy, various rates/delays/std/bias, seed 7', 'paper-deadband',
                  [D(3), 'sensors.model=noisy', 'seed=7',
                   'sensors.position={std: 0.002, bias: 0.01, rate: 100, delay: 0.043}',
                   'sensors.velocity={std: 0.05, bias: 0.02, rate: 1000, delay: 0}',
                   'sensors.attitude={std: 0.001, bias: 0.01, rate: 250, delay: 0.002}',
                   'sensors.rates={std: 0.004, bias: 0.003, rate: 500, delay: 0.003}'],
                  note='position delay 0.043 s: 0.043/0.001 = 42.99999999999999 in binary, '
                       'n_d must be 43'))
    C.append(case('sensors: bias only (std 0), one channel given, seed 11', 'paper-deadband',
                  [D(3), 'sensors.model=noisy', 'seed=11',
                   'sensors.position={std: 0, bias: 0.05}']))
    C.append(case('sensors Ts 0.0005: rate 1000 (n_s 2), delay 0.0015 (n_d 3)',
                  'paper-deadband',
                  [D(2), 'sample_time=0.0005', 'sensors.model=noisy', 'seed=13',
                   'sensors.rates={rate: 1000, delay: 0.0015}',
                   'sensors.position={rate: 400, delay: 0.0025}']))
    C.append(case('sensors noisy, stsmc', 'paper',
                  [D(3), 'controller.type=stsmc', 'sensors.model=noisy', 'seed=21']))
    C.append(case('sensors noisy, smc boundary layer', 'paper',
                  [D(3), 'controller.type=smc', 'controller.boundary_layer=0.05',
                   'sensors.model=noisy', 'seed=22']))
    C.append(case('sensors noisy, pid (ki on all axes)', 'paper',
                  [D(3), 'controller.type=pid', 'controller.ki=[1,1,1,2,2,2]',
                   'sensors.model=noisy', 'seed=23']))
    C.append(case('sensors noisy, model mismatch (compensation terms use Y)', 'paper-deadband',
                  [D(3), 'sensors.model=noisy', 'seed=24',
                   'controller.model={mass: 1.1, drag: 0.2, rot_drag: 0.05}']))
    C.append(case('sensors noisy, coupling none', 'paper-eq1',
                  [D(2), 'controller.type=pid', 'sensors.model=noisy', 'seed=25']))
    # --- presets (docs/scenario-reference.md#presets) and all layers together
    C.append(case('preset paper-wind (4 s)', 'paper-wind', [D(4)]))
    C.append(case('preset paper-wind through the gust (t 8-12 s), 12.5 s', 'paper-wind',
                  [D(12.5)], quick=False))
    C.append(case('preset paper-realistic (3 s)', 'paper-realistic', [D(3)]))
    C.append(case('preset paper-realistic, stsmc (3 s)', 'paper-realistic',
                  [D(3), 'controller.type=stsmc']))
    C.append(case('preset paper-realistic, smc (3 s)', 'paper-realistic',
                  [D(3), 'controller.type=smc', 'controller.boundary_layer=0.05']))
    C.append(case('preset paper-realistic, pid (3 s)', 'paper-realistic',
                  [D(3), 'controller.type=pid']))
    C.append(case('preset paper-realistic, astsmc paper adaptation mu 0 (3 s)',
                  'paper-realistic', [D(3), 'controller.adaptation=paper', 'controller.mu=0']))
    C.append(case('preset paper-realistic, seed 2, plus clip, substeps 3 (2 s)',
                  'paper-realistic', [D(2), 'seed=2', 'substeps=3', 'actuators.layout=plus',
                                      'actuators.allocation=clip']))
    C.append(case('preset paper-realistic, saturating (speed_max 760), seed 3 (3 s)',
                  'paper-realistic', [D(3), 'seed=3', 'actuators.speed_max=760']))
    C.append(case('preset paper-realistic, full 20 s', 'paper-realistic', [], quick=False))
    C.extend(law_cases())
    C.extend(fault_cases())
    C.append(case('preset paper-wind, full 20 s', 'paper-wind', [], quick=False))
    return C


def random_scenario(rng, idx):
    """A scenario dict drawn within the documented valid ranges."""
    def u(a, b):
        return round(rng.uniform(a, b), 6)

    def v6(a, b):
        return [u(a, b) for _ in range(6)]

    sc = {'name': 'random%d' % idx}
    Ts = rng.choice([0.001, 0.001, 0.0005, 0.002])
    sc['sample_time'] = Ts
    sc['duration'] = round(rng.uniform(1.0, 2.5), 3)
    sc['substeps'] = rng.randint(1, 3)
    veh = {'mass': u(0.6, 2.0), 'drag': u(0.0, 0.1),
           'inertia': [u(0.003, 0.01), u(0.003, 0.01), u(0.006, 0.02)],
           'gravity': rng.choice([9.81, u(9.0, 10.0)]),
           'coupling': rng.choice(['attitude', 'attitude', 'attitude', 'none'])}
    if rng.random() < 0.5:
        veh['rot_drag'] = u(0.0, 0.05)
    sc['vehicle'] = veh
    sc['initial_state'] = {'position': [u(-0.5, 0.5), u(-0.5, 0.5), u(0, 1)],
                           'velocity': [u(-0.3, 0.3) for _ in range(3)],
                           'attitude': [u(-0.2, 0.2), u(-0.2, 0.2), u(-0.5, 0.5)],
                           'rates': [u(-0.5, 0.5) for _ in range(3)]}
    rt = rng.choice(['helix', 'lemniscate', 'setpoint'])
    if rt == 'helix':
        ref = {'type': 'helix', 'center': [u(-1, 1), u(-1, 1)], 'radius': u(0, 1.5),
               'omega': u(-1, 1), 'z0': u(0, 2), 'climb_rate': u(-0.2, 0.2)}
    elif rt == 'lemniscate':
        ref = {'type': 'lemniscate', 'center': [u(-1, 1), u(-1, 1)], 'amplitude': u(0, 1.5),
               'omega': u(-1, 1), 'z0': u(0, 2)}
    else:
        ref = {'type': 'setpoint', 'position': [u(-1, 1), u(-1, 1), u(0, 2)]}
    if rng.random() < 0.5:
        ref['yaw'] = {'type': 'constant', 'value': u(-1, 1)}
    else:
        ref['yaw'] = {'type': 'sine', 'offset': u(-1, 1), 'amplitude': u(0, 0.5),
                      'omega': u(0, 2)}
    sc['reference'] = ref
    dist = []
    for _ in range(rng.randint(0, 2)):
        if rng.random() < 0.5:
            dist.append({'type': 'sine', 'amplitude': v6(-1, 1), 'omega': v6(0, 3),
                         'phase': v6(-3, 3), 'offset': v6(-0.2, 0.2)})
        else:
            ton = [u(0, 1) + 0.000317 for _ in range(6)]
            term = {'type': 'step', 'offset': v6(-1, 1), 't_on': ton}
            if rng.random() < 0.5:
                term['t_off'] = [a + u(0.1, 1) for a in ton]
            dist.append(term)
    sc['disturbance'] = dist
    ct = rng.choice(['astsmc', 'astsmc', 'stsmc', 'smc', 'pid'])
    c = {'type': ct}
    if rng.random() < 0.5:
        c['model'] = {'mass': u(0.6, 2.0), 'drag': u(0, 0.1),
                      'inertia': [u(0.003, 0.01), u(0.003, 0.01), u(0.006, 0.02)]}
    c['alpha1'] = u(0.3, 0.8)
    c['beta1'] = [u(0.5, 2) * b for b in (1, 1, 1, 10, 10, 10)]
    c['beta2'] = [u(0.5, 2) * b for b in (2, 2, 2, 20, 20, 20)]
    c['beta3'] = [u(0.5, 2) * b for b in (1, 1, 1, 100, 100, 100)]
    if ct == 'astsmc':
        c['omega1'] = [u(2, 10) for _ in range(6)]
        c['gamma1'] = u(1, 3)
        c['chi'] = u(0.5, 2)
        c['epsilon'] = u(4.1, 6)
        c['lambda1_init'] = v6(0, 3)
        c['adaptation'] = rng.choice(['paper', 'shtessel'])
        c['mu'] = u(0.0, 0.08) if c['adaptation'] == 'paper' else u(0.02, 0.08)
        if c['adaptation'] == 'shtessel':
            c['lambda1_min'] = u(0.0, 0.5)
            c['eta'] = u(0.0, 1.0)
        c['switching_form'] = rng.choice(['integral', 'literal'])
    elif ct == 'stsmc':
        c['lambda1'] = [u(1, 5), u(1, 5), u(1, 5), u(5, 15), u(5, 15), u(5, 15)]
        c['lambda2'] = [u(0.5, 3), u(0.5, 3), u(0.5, 3), u(10, 30), u(10, 30), u(10, 30)]
    elif ct == 'smc':
        c['k'] = v6(0.5, 4)
        c['boundary_layer'] = rng.choice([0, u(0.005, 0.1)])
    else:
        c['kp'] = [u(3, 9), u(3, 9), u(3, 9), u(50, 150), u(50, 150), u(50, 150)]
        c['ki'] = [u(0, 3), u(0, 3), u(0, 3), u(0, 5), u(0, 5), u(0, 5)]
        c['kd'] = [u(2, 6), u(2, 6), u(2, 6), u(10, 30), u(10, 30), u(10, 30)]
    c['command_filter'] = {'omega_n': u(20, 80), 'zeta': u(0.7, 1.5)}
    if rng.random() < 0.3:
        c['thrust_floor'] = u(0.5, 8)
    if rng.random() < 0.3:
        c['max_tilt'] = u(0.2, 1.2)
    sc['controller'] = c
    sc['metrics'] = {'settle_band': u(0.02, 0.2), 'steady_after': u(0, 2)}
    sc['output'] = {'decimation': rng.randint(1, 4)}
    return sc


def random_layers(lrng, sc):
    """Add random wind / rotors / sensors / seed to a random scenario (drawn from their own
    generator lrng, so the base scenarios stay those of the earlier versions)."""
    def u(a, b):
        return round(lrng.uniform(a, b), 6)
    Ts = sc['sample_time']
    dur = sc['duration']
    sc['seed'] = lrng.choice([lrng.randrange(2 ** 64), lrng.randrange(1000)])
    on = lrng.choice(['wind', 'rotors', 'sensors', 'wind+rotors', 'wind+sensors',
                      'rotors+sensors', 'all'])
    if 'wind' in on or on == 'all':
        w = {}
        if lrng.random() < 0.7:
            w['mean'] = [u(-3, 3), u(-3, 3), lrng.choice([0.0, u(-0.5, 0.5)])]
        if lrng.random() < 0.5:
            w['gusts'] = []
            for _ in range(lrng.randint(1, 2)):
                gst = {'t_start': u(-0.5, dur), 'rise': u(0.05, 1.0), 'fall': u(0.05, 1.0),
                       'amplitude': [u(-3, 3), u(-3, 3), u(-1, 1)]}
                if lrng.random() < 0.7:
                    gst['hold'] = u(0, 0.8)
                w['gusts'].append(gst)
        if lrng.random() < 0.7 or not w:
            tb = {'model': 'dryden', 'w20': lrng.choice([7.72, 15.43, 23.15, u(0.5, 20)]),
                  'altitude': lrng.choice([3.0, u(0, 60)])}
            if lrng.random() < 0.5:
                tb['airspeed'] = u(0.5, 20)
            if lrng.random() < 0.5:
                tb['heading'] = u(-3.2, 3.2)
            w['turbulence'] = tb
        sc['wind'] = w
        sc['vehicle']['drag'] = u(0.1, 0.5)
    if ('rotors' in on or on == 'all') and sc['vehicle']['coupling'] == 'attitude':
        k_eta = u(3e-6, 8e-6)
        weight = sc['vehicle']['mass'] * sc['vehicle']['gravity']
        ratio = lrng.choice([u(1.05, 1.4), u(1.4, 2.5)])   # thrust / weight
        ac = {'model': 'rotors', 'layout': lrng.choice(['x', 'plus']), 'arm': u(0.1, 0.25),
              'thrust_coefficient': k_eta, 'yaw_coefficient': u(0.005, 0.03),
              'speed_max': round(math.sqrt(ratio * weight / (4 * k_eta)), 3),
              'speed_min': lrng.choice([0, u(0, 250)]),
              'time_constant': lrng.choice([0, u(0.01, 0.08)]),
              'allocation': lrng.choice(['clip', 'px4'])}
        sc['actuators'] = ac
    if 'sensors' in on or on == 'all':
        se = {'model': 'noisy'}
        for ch, (std, bias, rate, delay) in R.SENSOR_DEFAULTS.items():
            must = abs(1 / (rate * Ts) - round(1 / (rate * Ts))) > 1e-9 or \
                round(1 / (rate * Ts)) < 1 or abs(delay / Ts - round(delay / Ts)) > 1e-9
            if must or lrng.random() < 0.7:
                rates = [r for r in (1000, 500, 250, 200, 100)
                         if 1 / (r * Ts) >= 1 - 1e-12 and
                         abs(1 / (r * Ts) - round(1 / (r * Ts))) < 1e-9]
                cd = {'rate': lrng.choice(rates), 'delay': round(lrng.randint(0, 8) * Ts, 9)}
                if lrng.random() < 0.8:
                    cd['std'] = u(0, 2.5 * std if std else 0.01)
                if lrng.random() < 0.6:
                    cd['bias'] = u(0, 0.02)
                se[ch] = cd
        sc['sensors'] = se
    sc['name'] += '-' + on
    return on


# ----------------------------------------------------------------------------------------
# Running and comparing
# ----------------------------------------------------------------------------------------

def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(',')
        rows = []
        for line in f:
            line = line.rstrip('\n')
            if not line:
                continue
            rows.append([None if c == '' else float(c) for c in line.split(',')])
    return header, rows


def run_cpp(qt, src, sets, out):
    cmd = [qt, 'run', src, '--out', out, '--no-plots', '--no-html']
    for s in sets:
        cmd += ['--set', s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr, cmd


DL = 'controller.adaptation=dual_layer'
BR = 'controller.adaptation=barrier'
FREEZE = 'controller.anti_windup=freeze'
REAL_BASE = ['actuators.time_constant=0.02', 'wind.turbulence.w20=7.72']


def law_cases():
    """The adaptations of the integral gain (docs/controller.md#dual-layer,
    docs/controller.md#barrier) and the anti-windup (docs/controller.md#anti-windup)."""
    C = []
    C.append(case('dual_layer defaults, paper-deadband (4 s)', 'paper-deadband', [D(4), DL]))
    C.append(case('dual_layer defaults, full 20 s', 'paper-deadband', [DL], quick=False))
    C.append(case('dual_layer single layer (gamma 0), alpha 0.6, tau 0.05, small l_max '
                  '(clamps hit)', 'paper-deadband',
                  [D(3), DL, 'controller.dual_layer.gamma=0', 'controller.dual_layer.alpha=0.6',
                   'controller.dual_layer.tau=0.05', 'controller.dual_layer.l_max=[2,2,2,30,30,30]',
                   'controller.dual_layer.l_init=[2,2,2,30,30,30]',
                   'controller.dual_layer.r_max=[0.5,0.5,0.5,5,5,5]']))
    C.append(case('dual_layer, paper cascade with rotors and noisy sensors (3 s)',
                  'paper-realistic', [D(3), DL] + REAL_BASE))
    C.append(case('dual_layer+freeze, realistic, saturating (speed_max 760) (3 s)',
                  'paper-realistic', [D(3), DL, FREEZE, 'seed=3', 'actuators.speed_max=760']))
    C.append(case('barrier defaults, paper-deadband (4 s)', 'paper-deadband', [D(4), BR]))
    C.append(case('barrier, narrow width 0.02 and k_reach 50 (3 s)', 'paper-deadband',
                  [D(3), BR, 'controller.barrier.width=[0.02,0.02,0.02,0.1,0.1,0.1]',
                   'controller.barrier.k_reach=50', 'controller.barrier.l_floor=0.5',
                   'controller.barrier.l_init=0.5']))
    C.append(case('barrier+freeze, realistic (3 s)', 'paper-realistic',
                  [D(3), BR, FREEZE] + REAL_BASE))
    C.append(case('freeze: paper law with thrust floor and max_tilt engaging (3 s)', 'paper',
                  [D(3), FREEZE, 'controller.max_tilt=0.2', 'controller.thrust_floor=9.5']))
    C.append(case('freeze: shtessel, realistic saturating (3 s)', 'paper-realistic',
                  [D(3), FREEZE, 'seed=3', 'actuators.speed_max=760']))
    C.append(case('freeze: stsmc, realistic saturating (3 s)', 'paper-realistic',
                  [D(3), FREEZE, 'controller.type=stsmc', 'actuators.speed_max=760']))
    C.append(case('freeze: pid with ki on every axis, max_tilt (3 s)', 'paper',
                  [D(3), FREEZE, 'controller.type=pid', 'controller.ki=[1,1,1,2,2,2]',
                   'controller.max_tilt=0.15']))
    C.append(case('no freeze: limited_share counted, stsmc with max_tilt (2 s)', 'paper',
                  [D(2), 'controller.type=stsmc', 'controller.max_tilt=0.15']))
    return C


def fault_cases():
    """Faults of the world (docs/realistic-world.md#faults)."""
    C = []
    C.append(case('fault: rotor 2 at 70 % from 1 s, realistic (3 s)', 'paper-realistic',
                  [D(3), 'faults=[{type: rotor, rotor: 2, effectiveness: 0.7, t_start: 1}]']))
    C.append(case('fault: dead rotor 4 from 0.5 to 1.2 s, two overlapping rotor faults on 1, '
                  'pid (2 s)', 'paper-realistic',
                  [D(2), 'controller.type=pid',
                   'faults=[{type: rotor, rotor: 4, effectiveness: 0, t_start: 0.5, t_end: 1.2}, '
                   '{type: rotor, rotor: 1, effectiveness: 0.8, t_start: 0.3}, '
                   '{type: rotor, rotor: 1, effectiveness: 0.6, t_start: 0.6, t_end: 0.9}]']))
    C.append(case('fault: thrust limits 0.6 and 0.5 overlapping, stsmc (3 s)', 'paper-realistic',
                  [D(3), 'controller.type=stsmc',
                   'faults=[{type: thrust_limit, scale: 0.6, t_start: 0.5, t_end: 2.0}, '
                   '{type: thrust_limit, scale: 0.5, t_start: 1.0, t_end: 1.5}]']))
    C.append(case('fault: thrust limit from t = 0 (the motors start at the capped command), '
                  'dual_layer+freeze (2 s)', 'paper-realistic',
                  [D(2), DL, FREEZE, 'faults=[{type: thrust_limit, scale: 0.55}]']))
    C.append(case('fault: position dropout 0.4-0.65 s, noisy delayed sensors, stsmc (2 s)',
                  'paper-realistic',
                  [D(2), 'controller.type=stsmc',
                   'faults=[{type: sensor_dropout, channel: position, t_start: 0.4, '
                   't_end: 0.65}]']))
    C.append(case('fault: dropouts of every channel, two overlapping on velocity, ideal '
                  'sensors, one active at sample 0 (2 s)', 'paper-deadband',
                  [D(2), 'faults=[{type: sensor_dropout, channel: rates, t_start: 0, t_end: 0.05}, '
                   '{type: sensor_dropout, channel: velocity, t_start: 0.3, t_end: 0.5}, '
                   '{type: sensor_dropout, channel: velocity, t_start: 0.45, t_end: 0.6}, '
                   '{type: sensor_dropout, channel: attitude, t_start: 0.8, t_end: 0.81}, '
                   '{type: sensor_dropout, channel: position, t_start: 1.0}]']))
    C.append(case('preset paper-rotor-fault (7 s)', 'paper-rotor-fault', [D(7)], quick=False))
    return C


def ref_scalars(sc, res):
    """Flat dict of the summary quantities the reference computes."""
    out = {'status': res.status, 'divergence.time': res.divergence_time,
           'samples_run': res.samples_run, 'rows': len(res.rows),
           'metrics.settling_time': res.metrics['settling_time']}
    for kname, v in res.events.items():
        out['events.' + kname] = v
    for a in R.AXES:
        for key, v in res.metrics['axes'][a].items():
            out['axes.%s.%s' % (a, key)] = v
    for grp in ('chattering', 'energy'):
        for uname, v in res.metrics[grp].items():
            out['%s.%s' % (grp, uname)] = v
    if sc.ctype == 'astsmc':
        for lam in ('lambda1', 'lambda2'):
            for which in ('final', 'max'):
                for a in R.AXES:
                    out['%s.%s.%s' % (lam, which, a)] = res.metrics[lam + '_' + which][a]
    elif sc.ctype == 'stsmc':
        for lam, vals in (('lambda1', sc.st_lambda1), ('lambda2', sc.st_lambda2)):
            for which in ('final', 'max'):
                for i, a in enumerate(R.AXES):
                    out['%s.%s.%s' % (lam, which, a)] = vals[i]
    names = ['x', 'y', 'z', 'phi', 'theta', 'psi', 'vx', 'vy', 'vz', 'dphi', 'dtheta', 'dpsi']
    for i, n in enumerate(names):
        out['final_state.' + n] = res.final_state[i]
    met = res.metrics
    out['metrics.max_tilt_deg'] = met['max_tilt_deg']
    out['metrics.limited_share'] = met['limited_share']
    if 'saturation_share' in met:
        out['metrics.saturation_share'] = met['saturation_share']
        for fn, v in met['rotor_chattering'].items():
            out['rotor_chattering.' + fn] = v
    return out


EXACT_KEYS = ('status', 'samples_run', 'rows')


def cpp_scalars(summ, nrows):
    met = summ.get('metrics', {}) or {}
    div = summ.get('divergence')
    out = {'status': summ.get('status'), 'divergence.time': div.get('time') if div else None,
           'samples_run': summ.get('samples_run'), 'rows': nrows,
           'metrics.settling_time': met.get('settling_time')}
    for kname, v in (summ.get('events') or {}).items():
        out['events.' + kname] = v
    for a, d in (met.get('axes') or {}).items():
        for key, v in d.items():
            out['axes.%s.%s' % (a, key)] = v
    for grp in ('chattering', 'energy'):
        for uname, v in (met.get(grp) or {}).items():
            out['%s.%s' % (grp, uname)] = v
    for lam in ('lambda1', 'lambda2'):
        for which, d in (met.get(lam) or {}).items():
            for a, v in (d or {}).items():
                out['%s.%s.%s' % (lam, which, a)] = v
    for n, v in (summ.get('final_state') or {}).items():
        out['final_state.' + n] = v
    for key in ('max_tilt_deg', 'saturation_share', 'limited_share'):
        if key in met:
            out['metrics.' + key] = met[key]
    for fn, v in (met.get('rotor_chattering') or {}).items():
        out['rotor_chattering.' + fn] = v
    return out


def scalar_dev(key, a, b):
    """Deviation and tolerance of one summary quantity (a = C++, b = reference)."""
    if a is None or b is None or isinstance(a, str) or isinstance(b, str) or \
            key in EXACT_KEYS or key.startswith('events.'):
        return (0.0 if a == b else math.inf), 0.0
    if not (math.isfinite(a) and math.isfinite(b)):
        return (0.0 if (a == b or (math.isnan(a) and math.isnan(b))) else math.inf), 0.0
    d = abs(a - b)
    if key.endswith('settling_time') or key == 'divergence.time':
        return d, 1e-9
    if key.startswith('final_state.') and key.split('.')[1] in ABS_COLS:
        return d, ABS_TOL
    return d, REL_TOL * max(1.0, abs(a), abs(b))


def column_devs(crow, chead, rrows, nrow, rcols):
    """Per column: (max |diff|, tol, first bad row, worst row, empty-status)."""
    idx = {name: i for i, name in enumerate(chead)}
    out = {}
    for j, col in enumerate(rcols):
        if col not in idx:
            continue
        ci = idx[col]
        cv = [crow[k][ci] for k in range(nrow)]
        pv = [rrows[k][j] for k in range(nrow)]
        empt_c = all(v is None for v in cv)
        empt_p = all(v is None for v in pv)
        if empt_c and empt_p:
            out[col] = (None, None, None, None, 'empty')
            continue
        if empt_c != empt_p or any((a is None) != (b is None) for a, b in zip(cv, pv)):
            out[col] = (math.inf, 0.0, 0, 0, 'empty cells differ (C++ empty: %s, ref empty: %s)'
                        % (empt_c, empt_p))
            continue
        if col == 't':
            tol = T_TOL
        elif col in ABS_COLS:
            tol = ABS_TOL
        else:
            tol = REL_TOL * max([1.0] + [abs(v) for v in cv if math.isfinite(v)])
        worst, kworst, first_bad = 0.0, 0, None
        for k in range(nrow):
            d = abs(cv[k] - pv[k])
            if not d <= tol and first_bad is None:
                first_bad = k
            if not d <= worst:
                worst, kworst = d, k
        out[col] = (worst, tol, first_bad, kworst, '')
    return out


NRAND_QUICK, NPLAIN_QUICK = 8, 3
NRAND_FULL, NPLAIN_FULL = 30, 10
NOISE = 1e-13
SENS_FACTOR = 3.0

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


def compare(qt, c, workdir, verbose=False):
    out = os.path.join(workdir, 'run')
    if os.path.isdir(out):
        shutil.rmtree(out)
    t0 = time.time()
    rc, text, cmd = run_cpp(qt, c['src'], c['sets'], out)
    t_cpp = time.time() - t0
    problems = []     # real mismatches
    sensitive = []    # mismatches a 1e-13 perturbation of the reference reproduces
    report = {'name': c['name'], 'problems': problems, 'sensitive': sensitive}
    if rc not in (0, 3):
        problems.append('C++ run failed (exit %d): %s' % (rc, text.strip()))
        return report
    chead, crow = read_csv(os.path.join(out, 'timeseries.csv'))
    with open(os.path.join(out, 'summary.json')) as f:
        summ = json.load(f)
    sc = R.load_scenario(os.path.join(out, 'scenario.yaml'))
    problems.extend(resolution_diffs(resolve_input(c['src'], c['sets']), sc))
    t0 = time.time()
    res = R.simulate(sc)
    t_py = time.time() - t0
    report['t_cpp'], report['t_py'] = t_cpp, t_py
    report['rows'] = (len(crow), len(res.rows))
    want_rc = 0 if res.status == 'ok' else 3
    # summary.json `faults`: the times each fault became active and inactive
    # (docs/realistic-world.md#faults), exactly on the sample grid
    cfaults = summ.get('faults') or []
    if len(cfaults) != len(res.faults):
        problems.append('summary faults: C++ lists %d, reference %d' % (len(cfaults), len(res.faults)))
    for fi, (cf, rf) in enumerate(zip(cfaults, res.faults)):
        for key in ('type', 'active_from', 'active_until'):
            a, b = cf.get(key), rf[key]
            same = (a == b) if (a is None or b is None or isinstance(a, str)) else abs(a - b) <= 1e-9
            if not same:
                problems.append('summary faults[%d].%s: C++ %r, reference %r' % (fi, key, a, b))
    for col in REQUIRED:
        if col not in chead:
            problems.append('column %s missing from timeseries.csv' % col)
    nrow = min(len(crow), len(res.rows))
    for col in res.columns[len(R.COLUMNS):]:
        if col not in chead:
            problems.append('column %s (a layer that is on) missing from timeseries.csv' % col)
    for col in chead:
        if col not in res.columns:
            problems.append('column %s in timeseries.csv, not expected by the reference' % col)
    cols = column_devs(crow, chead, res.rows, nrow, res.columns)
    report['table'] = cols
    rs = ref_scalars(sc, res)
    cs = cpp_scalars(summ, len(crow))
    report['divergence'] = (cs['divergence.time'], rs['divergence.time'])
    report['settling'] = (cs['metrics.settling_time'], rs['metrics.settling_time'])
    bad_cols = [col for col, v in cols.items() if v[0] is not None and not v[0] <= v[1]]
    bad_keys = []
    for key, rv in rs.items():
        if key not in cs:
            problems.append('summary key %s missing from summary.json' % key)
            continue
        d, tol = scalar_dev(key, cs[key], rv)
        if not d <= tol:
            bad_keys.append(key)
    rc_bad = rc != want_rc
    ncols, nscal, nstatus = {}, {}, set()
    if bad_cols or bad_keys or rc_bad:
        # Is the difference within what rounding-level perturbations of the reference
        # itself produce?  (sign(s) and sig(s)^1/2 near s = 0 can amplify rounding
        # exponentially.)  Three perturbed references: the RK4 sum rounded differently,
        # and two patterns of 1e-13 relative noise on the state; a mismatch counts as
        # rounding-sensitive when one of them deviates from the reference by at least
        # 1/SENS_FACTOR of the C++ deviation, with the same number of rows.
        for kw in ({'variant': 1}, {'noise': NOISE}, {'noise': NOISE, 'noise_pattern': 1}):
            pr = R.simulate(sc, **kw)
            nstatus.add(pr.status)
            if len(pr.rows) == len(res.rows):
                for col, v in column_devs(res.rows, res.columns, pr.rows, len(res.rows),
                                          res.columns).items():
                    if v[0] is not None:
                        ncols[col] = max(ncols.get(col, 0.0), v[0])
            for key, v in ref_scalars(sc, pr).items():
                d, _ = scalar_dev(key, v, rs[key])
                if d >= nscal.get(key, (-1.0, None))[0]:
                    nscal[key] = (d, v)
    sens_cols = set()
    for col in bad_cols:
        worst, tol, fb, kw, extra = cols[col]
        if extra:
            msg = 'column %s: %s' % (col, extra)
        else:
            msg = ('column %s: max |diff| %.3g > tol %.3g; first > tol at t=%.6g (C++ %.17g, '
                   'ref %.17g); worst at t=%.6g' % (col, worst, tol, crow[fb][0],
                                                    crow[fb][chead.index(col)],
                                                    res.rows[fb][res.columns.index(col)],
                                                    crow[kw][0]))
        nd = ncols.get(col)
        if not extra and nd is not None and nd * SENS_FACTOR >= worst:
            sensitive.append(msg + ' -- a rounding-level perturbation of the reference moves '
                             'it by %.3g' % nd)
            sens_cols.add(col)
        else:
            problems.append(msg + ('' if nd is None else
                                   ' (rounding-level perturbations of the reference: %.3g)'
                                   % nd))
    for key in bad_keys:
        msg = '%s: C++ %r, reference %r' % (key, cs[key], rs[key])
        dn, vn = nscal.get(key, (0.0, None))
        dc, _ = scalar_dev(key, cs[key], rs[key])
        src = source_columns(key)
        if src & sens_cols:
            sensitive.append(msg + ' -- derived from column(s) %s, which are rounding-sensitive'
                             % ', '.join(sorted(src & sens_cols)))
        elif dn > 0 and dn * SENS_FACTOR >= dc:
            sensitive.append(msg + ' -- a rounding-level perturbation of the reference gives %r'
                             % (vn,))
        else:
            problems.append(msg)
    if rc_bad:
        msg = 'exit code: C++ %d, reference %d' % (rc, want_rc)
        if nstatus - {res.status}:
            sensitive.append(msg)
        else:
            problems.append(msg)
    return report


def case_summary(rep):
    """Max deviations of one case: position/angle columns (absolute) and the other
    columns (relative to the column scale)."""
    out = {'name': rep['name'], 'result': 'FAIL' if rep['problems'] else
           ('PASS*' if rep['sensitive'] else 'PASS'),
           'problems': rep['problems'], 'sensitive': rep['sensitive']}
    pa, ot = (0.0, None), (0.0, None)
    for col, (worst, tol, fb, kw, extra) in rep.get('table', {}).items():
        if worst is None or col == 't':
            continue
        if col in ABS_COLS:
            pa = max(pa, (worst, col), key=lambda v: v[0])
        else:
            ot = max(ot, (worst / tol * REL_TOL, col), key=lambda v: v[0])
    out['max_abs_pos_angle'], out['max_rel_other'] = pa, ot
    out['divergence'] = rep.get('divergence')
    out['settling'] = rep.get('settling')
    out['rows'] = rep.get('rows')
    return out


def print_report(rep, verbose):
    ok = not rep['problems']
    print('=' * 96)
    print('%s  %s' % ('FAIL' if not ok else ('PASS*' if rep['sensitive'] else 'PASS'),
                      rep['name']))
    if 'rows' in rep:
        cd, rd = rep['divergence']
        print('  rows C++/ref %d/%d   C++ %.2fs  ref %.2fs   divergence C++ %s ref %s   '
              'settling C++ %s ref %s' % (rep['rows'][0], rep['rows'][1], rep['t_cpp'],
                                          rep['t_py'], cd, rd, rep['settling'][0],
                                          rep['settling'][1]))
    if 'table' in rep:
        cells = []
        for col, (worst, tol, fb, kw, extra) in rep['table'].items():
            if worst is None:
                cells.append('%-13s %9s %-4s' % (col, extra[:9], ''))
            else:
                cells.append('%-13s %9.2e %-4s' % (col, worst, '' if worst <= tol else '!!'))
        per = 4
        for i in range(0, len(cells), per):
            print('  ' + ' | '.join(cells[i:i + per]))
        print('  (tolerances: position/angle columns %.0e abs, t %.0e, others %.0e x max(1, '
              'max|col|))' % (ABS_TOL, T_TOL, REL_TOL))
    for p in rep.get('sensitive', []):
        print('  rounding-sensitive (not counted as a mismatch): ' + p)
    for p in rep['problems'][:40 if not verbose else None]:
        print('  MISMATCH: ' + p)
    if len(rep['problems']) > 40 and not verbose:
        print('  ... %d more' % (len(rep['problems']) - 40))


def main():
    ap = argparse.ArgumentParser(description='cross-check quadtwist against spec_reference.py')
    ap.add_argument('--quadtwist', required=True, help='path to the quadtwist binary')
    ap.add_argument('--quick', action='store_true', help='CI subset (about 2 min on 2 cores)')
    ap.add_argument('--only', help='run only cases whose name contains this text')
    ap.add_argument('--random', type=int, default=None,
                    help='number of random scenarios (default %d, --quick %d)' % (NRAND_FULL, NRAND_QUICK))
    ap.add_argument('--seed', type=int, default=20240611)
    ap.add_argument('--verbose', action='store_true')
    ap.add_argument('--keep', help='keep the work directory here')
    ap.add_argument('--json', help='also write a per-case summary (max deviations) here')
    a = ap.parse_args()
    qt = os.path.abspath(a.quadtwist)
    t_start = time.time()
    # unit checks of the reference's layers first (Philox KATs, Dryden discretization,
    # px4 desaturation, motor lag, sensor indices): a broken oracle must not pass
    import selftest_layers
    print('self-test of spec_reference.py (selftest_layers.py):')
    selftest_ok = selftest_layers.run(long=False)
    cases = [c for c in fixed_cases() if (c['quick'] or not a.quick)]
    nrand = a.random if a.random is not None else (NRAND_QUICK if a.quick else NRAND_FULL)
    # the first NPLAIN random scenarios are those of the earlier versions (no layers)
    nplain = min(nrand, NPLAIN_QUICK if a.quick else NPLAIN_FULL)
    work = a.keep or tempfile.mkdtemp(prefix='qt_crosscheck_')
    os.makedirs(work, exist_ok=True)
    rng = random.Random(a.seed)
    for i in range(nrand):
        sd = random_scenario(rng, i)
        on = random_layers(random.Random(a.seed * 1000 + i), sd) if i >= nplain else 'none'
        path = os.path.join(work, 'random%d.yaml' % i)
        with open(path, 'w') as f:
            json.dump(sd, f)   # JSON is flow-style YAML
        desc = '%s/%s/%s' % (sd['controller']['type'], sd['reference']['type'],
                             sd['vehicle']['coupling'])
        if on != 'none':
            desc += ', layers: ' + on + ('' if 'actuators' in sd or 'rotors' not in on
                                         else ' (no rotors: coupling none)')
        cases.append(case('random #%d (seed %d: %s)' % (i, a.seed, desc), path))
    if a.only:
        cases = [c for c in cases if a.only in c['name']]
    nfail = nsens = 0
    summary = []
    for c in cases:
        try:
            rep = compare(qt, c, work, a.verbose)
        except Exception as exc:  # a crash in the harness is a failure, not a pass
            import traceback
            traceback.print_exc()
            rep = {'name': c['name'], 'problems': ['harness error: %r' % (exc,)],
                   'sensitive': []}
        print_report(rep, a.verbose)
        if c['note']:
            print('  note: ' + c['note'])
        summary.append(case_summary(rep))
        if rep['problems']:
            nfail += 1
        elif rep['sensitive']:
            nsens += 1
        sys.stdout.flush()
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    print('=' * 96)
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(summary, f, indent=1)
    print('%d case(s), %d failed, %d passed only within rounding sensitivity (PASS*), %.1f s'
          % (len(cases), nfail, nsens, time.time() - t_start))
    if not selftest_ok:
        print('self-test of the reference FAILED (see the top of this output)')
    return 1 if (nfail or not selftest_ok) else 0


if __name__ == '__main__':
    sys.exit(main())
