base: /dev/stdin
grid:
  airspeed: [100 kt]
