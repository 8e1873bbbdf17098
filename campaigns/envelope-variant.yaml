# A lag-aware dual-layer setting (docs/controller.md#lag-aware-dual-layer): the layout of
# campaigns/envelope-laws.yaml (same base, draws, criteria and sweeps) with this project's
# dual-layer settings as labelled contenders beside the dual-layer defaults, stsmc, smc and pid.
# The full study (100 flights per point, 20-s flights; 6 contenders × 35 points × 100 flights =
# 21 000 runs):
#   quadtwist campaign campaigns/envelope-variant.yaml --out results/envelope-variant
# Its small form (40 flights per point, 10-s flights, steady window from 5 s) is the same file
# with `flights: 40` and `--set duration=10`, as docs/controller.md#lag-aware-dual-layer shows.
campaign:
  base: paper-realistic
  set:                                    # the base point, where the base tables are read
    actuators.time_constant: 0.02         # s: a small quadrotor's motors
    wind.turbulence.w20: 7.72             # m/s: light turbulence
    vehicle.drag: 0.4                     # N·s/m (the controller assumes 0.02)
    faults: [{type: rotor, rotor: 2, effectiveness: 1.0, t_start: 5}]   # neutral: swept below
  flights: 100
  seed: 20
  controllers:
    - {name: dual-layer, set: {controller.type: astsmc, controller.adaptation: dual_layer}}
    # this project's setting, not the literature's (docs/controller.md#lag-aware-dual-layer):
    # floors under L (position 0.5, attitude 3) and a position margin of 0.1
    - {name: lag-aware dual-layer, set: {controller.type: astsmc, controller.adaptation: dual_layer,
        controller.dual_layer.l_min: [0.5, 0.5, 0.5, 3, 3, 3],
        controller.dual_layer.margin: [0.1, 0.1, 0.1, 1, 1, 1]}}
    # the same with stsmc's attitude gains as the attitude floor (λ2 ≥ 20, λ1 = √5 √L ≥ 10)
    - {name: floored dual-layer, set: {controller.type: astsmc, controller.adaptation: dual_layer,
        controller.dual_layer.l_min: [0.5, 0.5, 0.5, 20, 20, 20],
        controller.dual_layer.a0: [2, 2, 2, 2.2360679775, 2.2360679775, 2.2360679775],
        controller.dual_layer.margin: [0.1, 0.1, 0.1, 1, 1, 1]}}
    - stsmc
    - smc
    - pid
  vary:
    vehicle.inertia:        {scale: {uniform: [0.8, 1.2]}}   # each element independently
    initial_state.position: {uniform: [-0.5, 0.5]}          # x, y, z independently
  success:
    tracks: {steady_rmse_p: 0.05, max_tilt_deg: 60}
    flies:  {steady_rmse_p: 0.5, max_tilt_deg: 60}
  target: 0.9
  sweep:                                  # easiest first; each includes the base value
    - {key: actuators.time_constant, values: [0, 0.01, 0.02, 0.03, 0.05, 0.08]}
    - {keys: [sensors.position.delay, sensors.velocity.delay, sensors.attitude.delay],
       values: [0, 0.005, 0.01, 0.02]}
    - {key: wind.turbulence.w20, values: [0, 7.72, 15.43, 23.15]}
    - {key: vehicle.drag, values: [0.02, 0.2, 0.4, 0.6, 0.8]}
    - {key: controller.model.mass, values: [1, 0.9, 0.8, 0.7, 0.6]}   # the vehicle is 1 kg
    - {key: controller.model.mass, values: [1, 1.1, 1.2, 1.3, 1.4]}
    - {key: "faults[0].effectiveness", values: [1, 0.9, 0.8, 0.7, 0.6, 0.5]}
