campaign:
  base: paper-realistic
  flights: 2
  seed: 18446744073709551615
  controllers: [stsmc]
  vary:
    wind.turbulence.w20: {uniform: [0, 15.43]}
    wind.mean[0]: {normal: [2, 1]}
    actuators.time_constant: {uniform: [0.01, 0.08]}
    sensors.delay: {choice: [0, 0.005]}
  success: {rmse_p: 1}
