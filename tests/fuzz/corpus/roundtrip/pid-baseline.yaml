# The cascade PID baseline (docs/controller.md) on the paper's helix and disturbance: the same
# eq. (2) and command filter as the sliding-mode controllers, no sliding surface (its s_* and
# lambda* columns in timeseries.csv are empty; summary lambda1/lambda2 are null). The gains
# are the docs/controller.md defaults, written out. Compare with `quadtwist run paper-deadband`.
# Exit 0.
#   quadtwist run scenarios/pid-baseline.yaml --out results/pid-baseline
name: pid-baseline
controller:
  type: pid
  kp: [6, 6, 6, 100, 100, 100]
  ki: [2, 2, 2, 0, 0, 0]
  kd: [4, 4, 4, 20, 20, 20]
