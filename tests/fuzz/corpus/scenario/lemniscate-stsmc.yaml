# Figure-eight (lemniscate) tracking with the fixed-gain super-twisting controller
# (docs/scenario-reference.md). x_d = a sin(w t), y_d = (a/2) sin(2 w t), z_d = z0, started from rest at
# the origin, under the paper's sinusoidal disturbance. The fixed gains keep the position
# lambda1 small (2), well below the level at which the position/attitude cascade starts to
# oscillate (docs/cascade-finding.md), so this run is stable (exit 0).
#   quadtwist run scenarios/lemniscate-stsmc.yaml --out results/lemniscate-stsmc
name: lemniscate-stsmc
description: "figure eight, a = 1.5 m, w = 0.4 rad/s, stsmc with the default fixed gains"
duration: 30.0
reference:
  type: lemniscate          # starts from the lemniscate defaults, then:
  center: [0, 0]
  amplitude: 1.5            # m
  omega: 0.4                # rad/s: one figure eight every 2π/0.4 ≈ 15.7 s
  z0: 1.5                   # m
  yaw: {type: constant, value: 0.0}
controller:
  type: stsmc
  lambda1: [2, 2, 2, 10, 10, 10]   # the docs/controller.md defaults, written out
  lambda2: [1, 1, 1, 20, 20, 20]
