# A small campaign for a first try and for CI (a few seconds):
#   quadtwist campaign campaigns/smoke.yaml --out results/smoke
#   mpirun -np 2 quadtwist campaign campaigns/smoke.yaml --out results/smoke-mpi   # same files
campaign:
  base: paper-wind
  flights: 16
  seed: 3
  controllers: [astsmc, stsmc, pid]
  vary:
    vehicle.mass:           {normal: [1.0, 0.1], min: 0.7}
    wind.turbulence.w20:    {uniform: [0, 15.43]}
    initial_state.position: {uniform: [-0.3, 0.3]}
  success: {steady_rmse_p: 0.05, max_tilt_deg: 60}
