# Which law survives (docs/campaigns.md#which-law-survives): every contender with its
# defaults, on the same flights, along eight one-key sweeps of a realistic world moved to a
# point where more than one law can succeed. The full study (100 flights per point, 20-s
# flights; 9 contenders × 35 points × 100 flights = 31 500 runs):
#   quadtwist campaign campaigns/envelope-laws.yaml --out results/envelope-laws
# and its tuned table (every contender the same budget on the same flights at the base point):
#   quadtwist tune tunings/envelope-laws.yaml --out results/envelope-laws-tuned
# `quadtwist reproduce` flies this file in its small form (section 9: 40 flights per point,
# 10-s flights with the steady window from 5 s).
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
    - {name: paper, set: {controller.type: astsmc, controller.adaptation: paper, controller.mu: 0}}
    - {name: dead band, set: {controller.type: astsmc, controller.adaptation: shtessel, controller.mu: 0.05}}
    - {name: dual-layer, set: {controller.type: astsmc, controller.adaptation: dual_layer}}
    - {name: dual-layer+freeze, set: {controller.type: astsmc, controller.adaptation: dual_layer, controller.anti_windup: freeze}}
    - {name: barrier, set: {controller.type: astsmc, controller.adaptation: barrier}}
    - {name: barrier+freeze, set: {controller.type: astsmc, controller.adaptation: barrier, controller.anti_windup: freeze}}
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
