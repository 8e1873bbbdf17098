campaign:
  base: paper
  flights: 4
  seed: 3
  controllers: [astsmc, pid]
  vary:
    vehicle.mass: {normal: [1.0, 0.1], min: 0.6, max: 1.4}
    vehicle.inertia[2]: {lognormal: [-4.5, 0.1]}
    reference.omega: {choice: [0.3, 0.5, 0.8]}
    controller.beta1: {scale: {uniform: [0.8, 1.2]}}
    initial_state.position: {uniform: [-0.5, 0.5]}
  success: {steady_rmse_p: 0.05, max_tilt_deg: 60, settling_time: 10}
