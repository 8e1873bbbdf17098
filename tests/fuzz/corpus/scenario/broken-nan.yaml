reference: {type: setpoint, position: [1, 2, 3], yaw: {type: sine, amplitude: .nan}}
