duration: 1.0
actuators: {model: rotors}
sensors: {model: noisy}
faults:
  - {type: rotor, rotor: 2, effectiveness: 0.7, t_start: 0.5}
  - {type: thrust_limit, scale: 0.6, t_start: 0.2, t_end: 0.8}
  - {type: sensor_dropout, channel: velocity, t_end: 0.1}
