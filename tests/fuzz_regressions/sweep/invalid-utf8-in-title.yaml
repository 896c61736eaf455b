title: "EnvÅlope"
base: base.yaml
grid:
  airspeed: [100 kt]
