campaign:
  base: paper
  flights: 1
