# The dead-band fix in the paper's ideal world, with the vehicle the controller believes in
# replaced by another one on every flight: mass ±20 % (normal, clamped), inertia ±20 %,
# start position within half a metre. The performance campaign of docs/performance.md.
#   quadtwist campaign campaigns/deadband-mass.yaml --out results/deadband-mass
campaign:
  base: paper-deadband
  flights: 1000
  seed: 11
  controllers: [astsmc]
  vary:
    vehicle.mass:           {normal: [1.0, 0.1], min: 0.6, max: 1.4}
    vehicle.inertia:        {scale: {uniform: [0.8, 1.2]}}
    initial_state.position: {uniform: [-0.5, 0.5]}
  success: {steady_rmse_p: 0.05, max_tilt_deg: 60}
