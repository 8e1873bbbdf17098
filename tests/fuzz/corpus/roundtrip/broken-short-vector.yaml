controller: {type: pid, kp: [1, 2, 3]}
