# The realistic world under uncertainty: every controller flies the same 200 randomized
# flights of paper-realistic (rotors, motor lag, noisy delayed sensors, wind) with the
# vehicle's mass and inertia ±20 %, the real drag, the turbulence intensity and the start
# position drawn per flight. Run it with
#   quadtwist campaign campaigns/realistic.yaml --out results/realistic-campaign
# (about a minute on two cores), or under MPI (docs/campaigns.md).
campaign:
  base: paper-realistic
  flights: 200
  seed: 7
  controllers: [astsmc, stsmc, smc, pid]
  vary:
    vehicle.mass:           {scale: {uniform: [0.8, 1.2]}}
    vehicle.inertia:        {scale: {uniform: [0.8, 1.2]}}   # each element independently
    vehicle.drag:           {uniform: [0.2, 0.6]}
    wind.turbulence.w20:    {uniform: [0, 15.43]}
    initial_state.position: {uniform: [-0.5, 0.5]}          # x, y, z independently
  success: {steady_rmse_p: 0.05, max_tilt_deg: 60}
