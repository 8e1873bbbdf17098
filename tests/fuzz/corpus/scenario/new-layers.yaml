wind:
  mean: [2, 0, 0]
  gusts: [{t_start: 8, rise: 1, hold: 2, fall: 1, amplitude: [0, 3, 0]}]
  turbulence: {model: dryden, w20: 15.43, altitude: 3, airspeed: null, heading: null}
seed: 1
actuators: {model: rotors, layout: x, arm: 0.165, thrust_coefficient: 5.0e-6, yaw_coefficient: 0.02, speed_min: 0, speed_max: 1000, time_constant: 0.05, allocation: px4}
sensors:
  model: noisy
  position: {std: 0.001, bias: 0, rate: 200, delay: 0.005}
  velocity: {std: 0.01, bias: 0, rate: 200, delay: 0.005}
  attitude: {std: 0.0035, bias: 0, rate: 200, delay: 0.005}
  rates: {std: 0.0022, bias: 0.001, rate: 1000, delay: 0}
