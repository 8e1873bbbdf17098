# The paper's climbing helix with a sinusoidal yaw reference (docs/scenario-reference.md):
# ψ_d = offset + amplitude·sin(omega·t) = 0.5 sin(0.5 t) rad, tracked with the paper's
# controller and the dead-band fix (the `paper-deadband` preset). Eq. (2) uses ψ_d (docs/errata.md
# last item), so while ψ lags ψ_d the thrust is projected slightly wrongly; the yaw torque
# u4 has to follow the reference's ψ̈_d. Exit 0.
#   quadtwist run scenarios/helix-yaw-sine.yaml --out results/helix-yaw-sine
name: helix-yaw-sine
duration: 20.0
reference:
  type: helix
  center: [0, 0]
  radius: 1.0
  omega: 0.5
  z0: 1.0
  climb_rate: 0.1
  yaw: {type: sine, offset: 0.0, amplitude: 0.5, omega: 0.5}
controller:
  type: astsmc
  adaptation: shtessel
  mu: 0.05
