tune:
  base: paper-deadband
  set: {vehicle.drag: 0.4}
  controllers:
    - {name: dual-layer, set: {controller.type: astsmc, controller.adaptation: dual_layer}}
    - {name: barrier+freeze, set: {controller.adaptation: barrier, controller.anti_windup: freeze}}
    - stsmc
  parameters_for:
    stsmc: {"controller.lambda1[0:3]": [0.1, 50]}
  objective: {metric: itae_p}
  optimizer: {algorithm: bobyqa, max_evaluations: 2}
