# A tiny campaign for the report.html browser test (tests/html/browser_check.py): 8 flights
# of 5.5 s (the steady window starts at 5 s), two controllers.
campaign:
  base: paper-wind
  flights: 8
  seed: 3
  controllers: [astsmc, pid]
  vary:
    vehicle.mass:           {normal: [1.0, 0.1], min: 0.7}
    initial_state.position: {uniform: [-0.3, 0.3]}
  success: {steady_rmse_p: 0.05, max_tilt_deg: 60}
