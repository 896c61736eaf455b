base: /dev/zero
grid:
  airspeed: [100 kt]
