campaign:
  base: paper-wind
  flights: 2
  seed: 4
  controllers: [astsmc, pid]
  vary:
    vehicle.mass: {normal: [1.0, 0.05], min: 0.8}
  success:
    tracks: {steady_rmse_p: 0.05, max_tilt_deg: 60}
    flies: {steady_rmse_p: 0.5}
  target: 0.8
  sweep:
    - {key: wind.turbulence.w20, grid: {from: 0, to: 20, steps: 2}}
    - {keys: [sensors.position.delay, sensors.velocity.delay], values: [0, 0.01]}
    - {key: vehicle.inertia, scale: [1, 2]}
    - {key: "vehicle.inertia[2]", values: [0.02]}
