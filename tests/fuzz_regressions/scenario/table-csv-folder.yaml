aircraft:
  PA2: 10000 ft
  airspeed: 110 kt
  table_csv: .
