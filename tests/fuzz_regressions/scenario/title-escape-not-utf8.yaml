title: "Env\_lope"
aircraft:
  PA2: 10000 ft
  airspeed: 110 kt
  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]
  table: [[0, 0, 0, 0, 0, 0, 0]]
