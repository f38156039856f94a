# The paper's outdoor long-duration mission (§8.2): a few GPS waypoints for
# about a minute, then back to the charging pad.
name: outdoor-minute
cruise_speed_mps: 2.0
repeat: once
corner_tolerance_m: 1.5
waypoints:
  - {p: [0, 0, 8], hover_s: 2}
  - {p: [25, 0, 8]}
  - {p: [25, 20, 10]}
  - {p: [0, 20, 10], hover_s: 2}
