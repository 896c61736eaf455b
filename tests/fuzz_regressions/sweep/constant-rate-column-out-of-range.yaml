base: base.yaml
grid:
  WA1: [10 deg/s, 1e6 deg/s]
