duration: [1
