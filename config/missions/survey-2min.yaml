# A lawnmower survey of a 40 x 36 m field at 10 m: about two minutes of
# straight, constant-speed passes 12 m apart, the corners cut within 2 m.
name: survey-2min
cruise_speed_mps: 2.0
repeat: once
corner_tolerance_m: 2.0
waypoints:
  - {p: [0, 0, 10], hover_s: 3}
  - {p: [40, 0, 10]}
  - {p: [40, 12, 10]}
  - {p: [0, 12, 10]}
  - {p: [0, 24, 10]}
  - {p: [40, 24, 10]}
  - {p: [40, 36, 10]}
  - {p: [0, 36, 10], hover_s: 3}
