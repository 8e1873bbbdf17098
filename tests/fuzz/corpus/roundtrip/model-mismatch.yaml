# Model mismatch (docs/controller.md): the plant (`vehicle`) is 30 % heavier, has 30 % more
# inertia and 2.5 times the drag of the nominal model that the controller believes
# (`controller.model`, here the paper's values written out in full — absent keys would
# take the vehicle's values). The equivalent control (eq. 10) is therefore wrong by
# ΔF = 0.3·m·g ≈ 2.9 N in z alone, which the switching law has to absorb. Controller: the
# paper's astsmc with the dead-band fix. The default thrust floor is 0.1·m·g of the
# NOMINAL model (0.981 N). Exit 0 (stable).
#   quadtwist run scenarios/model-mismatch.yaml --out results/model-mismatch
name: model-mismatch
vehicle: {mass: 1.3, drag: 0.05, rot_drag: 0.05, inertia: [0.0070785, 0.0070785, 0.014157],
          gravity: 9.81, coupling: attitude}
controller:
  type: astsmc
  model: {mass: 1.0, drag: 0.02, rot_drag: 0.02, inertia: [0.005445, 0.005445, 0.010890],
          gravity: 9.81}
  adaptation: shtessel
  mu: 0.05
