# A lawnmower survey of a 60 x 50 m field at 10 m, passes 10 m apart: about
# five minutes at 2 m/s, a third of the battery of a Pelican-class vehicle.
# The four-flight demonstration (scenarios/four-flights.yaml) flies it.
name: survey-5min
cruise_speed_mps: 2.0
repeat: once
corner_tolerance_m: 2.0
waypoints:
  - {p: [0, 0, 10], hover_s: 3}
  - {p: [60, 0, 10]}
  - {p: [60, 10, 10]}
  - {p: [0, 10, 10]}
  - {p: [0, 20, 10]}
  - {p: [60, 20, 10]}
  - {p: [60, 30, 10]}
  - {p: [0, 30, 10]}
  - {p: [0, 40, 10]}
  - {p: [60, 40, 10]}
  - {p: [60, 50, 10]}
  - {p: [0, 50, 10], hover_s: 3}
