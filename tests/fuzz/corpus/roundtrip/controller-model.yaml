controller:
  model: {mass: 1.2, drag: 0.03}
  thrust_floor: 0.5
  max_tilt: 0.7
  command_filter: {omega_n: 30, zeta: 0.8}
metrics: {steady_after: 2, settle_band: 0.1, hf_cutoff: 20}
vehicle: {gravity: 0, coupling: none}
