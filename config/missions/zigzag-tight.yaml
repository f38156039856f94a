# A tight lawnmower: 30 m passes 6 m apart at 2.5 m/s, the corners cut within
# 1 m. At that speed a corner's blend would need more than half of a 6 m
# cross segment, so the planner takes each corner slower
# (docs/mission-file.md, "Corner speeds"); `aerie mission check` lists them.
name: zigzag-tight
cruise_speed_mps: 2.5
repeat: once
corner_tolerance_m: 1.0
waypoints:
  - {p: [0, 0, 10], hover_s: 2}
  - {p: [30, 0, 10]}
  - {p: [30, 6, 10]}
  - {p: [0, 6, 10]}
  - {p: [0, 12, 10]}
  - {p: [30, 12, 10]}
  - {p: [30, 18, 10]}
  - {p: [0, 18, 10], hover_s: 2}
