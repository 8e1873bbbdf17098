name: "paper-eq1"
duration: 20
sample_time: 0.001
substeps: 1
vehicle: {mass: 1, drag: 0.02, rot_drag: 0.02, inertia: [0.005445, 0.005445, 0.01089], gravity: 9.81, coupling: none}
initial_state: {position: [0, 0, 0], velocity: [0, 0, 0], attitude: [0, 0, 0], rates: [0, 0, 0]}
reference:
  type: helix
  center: [0, 0]
  radius: 1
  omega: 0.5
  z0: 1
  climb_rate: 0.1
  yaw: {type: constant, value: 0.5}
disturbance:
  - {type: sine, amplitude: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5], omega: [0.5, 0.5, 0.5, 1, 1, 1], phase: [0, 0, 0, 0, 0, 0], offset: [0, 0, 0, 0, 0, 0]}
controller:
  type: astsmc
  model: {mass: 1, drag: 0.02, rot_drag: 0.02, inertia: [0.005445, 0.005445, 0.01089], gravity: 9.81}
  # sliding-mode family (astsmc, stsmc, smc): surface, eqs. (8)-(9)
  alpha1: 0.5
  beta1: [1, 1, 1, 10, 10, 10]
  beta2: [2, 2, 2, 20, 20, 20]
  beta3: [1, 1, 1, 100, 100, 100]
  # astsmc (docs/controller.md)
  omega1: [5, 5, 5, 10, 10, 5]
  gamma1: [2, 2, 2, 2, 2, 2]
  chi: [1, 1, 1, 1, 1, 1]
  epsilon: [5, 5, 5, 5, 5, 5]
  lambda1_init: [0, 0, 0, 0, 0, 0]
  mu: [0, 0, 0, 0, 0, 0]
  adaptation: paper
  lambda1_min: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01]
  eta: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1]
  switching_form: integral
  # stsmc (docs/controller.md)
  lambda1: [2, 2, 2, 10, 10, 10]
  lambda2: [1, 1, 1, 20, 20, 20]
  # smc (docs/controller.md)
  k: [2, 2, 2, 2, 2, 2]
  boundary_layer: [0, 0, 0, 0, 0, 0]
  # pid (docs/controller.md)
  kp: [6, 6, 6, 100, 100, 100]
  ki: [2, 2, 2, 0, 0, 0]
  kd: [4, 4, 4, 20, 20, 20]
  # attitude-command path (docs/controller.md), all controllers
  command_filter: {omega_n: 50, zeta: 1}
  thrust_floor: 0.9810000000000001
  max_tilt: null  # none
metrics: {steady_after: 5, settle_band: 0.05, hf_cutoff: 50}
output: {decimation: 1}
