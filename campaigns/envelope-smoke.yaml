# A small robustness envelope (docs/campaigns.md#envelopes), well under a minute:
#   quadtwist campaign campaigns/envelope-smoke.yaml --out results/envelope-smoke
# Each of the 20 flights is flown at every value of both sweeps by both controllers, with the
# same draws at every value.
campaign:
  base: paper-wind
  flights: 20
  seed: 11
  controllers: [astsmc, pid]
  vary:
    vehicle.mass:           {normal: [1.0, 0.05], min: 0.8}
    initial_state.position: {uniform: [-0.2, 0.2]}
  success:
    tracks: {steady_rmse_p: 0.05, max_tilt_deg: 60}
    flies:  {steady_rmse_p: 0.5, max_tilt_deg: 60}
  target: 0.8
  sweep:
    - {key: wind.turbulence.w20, grid: {from: 0, to: 30, steps: 4}}
    - {key: vehicle.inertia, scale: [1, 2, 4]}
