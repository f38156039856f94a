name: seed
cruise_speed_mps: 2.0
repeat: cyclic
corner_tolerance_m: 0.5
yaw_deg: 45
waypoints:
  - {p: [0, 0, 5], hover_s: 2}
  - {p: [10, 0, 5], speed_mps: 1.5}
  - {p: [10, 10, 8]}
  - {p: [0, 10, 5], hover_s: 1}
