# Step response to a setpoint, then rejection of step disturbances (docs/scenario-reference.md setpoint,
# docs/realistic-world.md step terms), with the paper's controller and the dead-band adaptation fix
# (adaptation: shtessel, mu: 0.05 — the `paper-deadband` preset). From rest at the origin the
# vehicle flies to (1, -1, 2) m; at t = 6 s a 1 m/s² push along x and a -0.5 m/s² push
# along y start and stop at t = 12 s; from t = 8 s a constant 2 rad/s² roll-acceleration
# disturbance acts to the end (t_off absent = never off). The disturbance list replaces the
# default sine term, so only these steps act. Exit 0.
# `quadtwist check` reports an unbounded delta on the stepped axes: a step has no bounded
# derivative, so the eq. (24) bound does not apply there (docs/controller.md).
#   quadtwist run scenarios/setpoint-step-disturbance.yaml --out results/setpoint-step
name: setpoint-step-disturbance
duration: 20.0
reference:
  type: setpoint
  position: [1.0, -1.0, 2.0]       # m
  yaw: {type: constant, value: 0.0}
disturbance:
  - {type: step, offset: [1.0, -0.5, 0, 0, 0, 0], t_on: 6.0, t_off: 12.0}   # m/s², s
  - {type: step, offset: [0, 0, 0, 2.0, 0, 0], t_on: 8.0}                     # rad/s², never off
controller:
  type: astsmc
  adaptation: shtessel
  mu: 0.05
metrics: {steady_after: 4.0, settle_band: 0.05}
