# The example mission of the mission-file documentation (docs/mission-file.md):
# a 20 m square at 10 m, hovering at the first and last corner.
name: field-survey
cruise_speed_mps: 2.0
repeat: once            # once | cyclic
waypoints:              # local ENU metres relative to home
  - {p: [0, 0, 10], hover_s: 5}
  - {p: [20, 0, 10]}
  - {p: [20, 20, 10], speed_mps: 1.5}
  - {p: [0, 20, 10], hover_s: 3}
