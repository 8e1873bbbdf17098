campaign:
  base: paper-deadband
  set: {vehicle.drag: 0.4, actuators.model: rotors, faults: [{type: rotor, rotor: 2, effectiveness: 1.0, t_start: 5}]}
  flights: 2
  seed: 4
  controllers:
    - {name: paper, set: {controller.type: astsmc, controller.adaptation: paper, controller.mu: 0}}
    - {name: dead band, set: {controller.adaptation: shtessel, controller.mu: 0.05}}
    - {name: "astsmc:dual_layer+freeze", set: {controller.dual_layer.alpha: 0.8}}
    - pid
  vary:
    initial_state.position: {uniform: [-0.5, 0.5]}
  success:
    tracks: {steady_rmse_p: 0.05, max_tilt_deg: 60}
    flies: {steady_rmse_p: 0.5, max_tilt_deg: 60}
  sweep:
    - {key: "faults[0].effectiveness", values: [1, 0.5]}
    - {key: controller.model.mass, values: [1, 0.6]}
