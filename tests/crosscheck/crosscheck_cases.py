#!/usr/bin/env python3
"""The cases of crosscheck.py: fixed scenarios, the realistic-world layers, the adaptive laws,
the faults and the random scenarios (each a dict: name, source, --set lines, quick or not)."""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import spec_reference as R  # noqa: E402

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
    C.append(case('wind: profile alone (knots off the sample grid, held before and after)',
                  'paper-deadband', [D(3)] + DRAG +
                  ['wind.profile={times: [0.2003, 1, 1.7], values: [[0, 0, 0], [3, -1, 0.5], '
                   '[-2, 2, 0]]}']))
    C.append(case('wind: profile + mean + gust + dryden', 'paper-deadband', [D(3)] + DRAG +
                  [DRYDEN, 'wind.mean=[1,0,0]',
                   'wind.profile={times: [0, 2.5], values: [[0, 1, 0], [2, -1, 0.3]]}',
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
