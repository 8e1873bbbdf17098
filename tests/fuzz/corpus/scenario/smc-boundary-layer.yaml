# The paper's comparison controller, traditional sliding mode (docs/controller.md), with and without
# chattering suppression: u_sw = −M k sat(s/Φ) with a boundary layer Φ = 0.05 (set
# boundary_layer: 0 for the pure sign law and compare summary.json metrics.chattering).
# Same surface (eqs. 8–9) and equivalent control (eq. 10) as astsmc. Both exit 0; the u1
# chattering index is ≈ 0.46 N/s with Φ = 0.05 against ≈ 2900 N/s with the sign law.
#   quadtwist run scenarios/smc-boundary-layer.yaml --out results/smc-bl
#   quadtwist run scenarios/smc-boundary-layer.yaml --set controller.boundary_layer=0 --out results/smc-sign
name: smc-boundary-layer
controller:
  type: smc
  k: [2, 2, 2, 2, 2, 2]
  boundary_layer: [0.05, 0.05, 0.05, 0.05, 0.05, 0.05]
