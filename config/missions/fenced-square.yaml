# The example square, fenced: an inclusion polygon 5 m outside it and an
# exclusion circle beside it (docs/mission-file.md, "Geofence").
# config/scenarios/geofence-breach.yaml blows the vehicle through the fence.
name: fenced-square
cruise_speed_mps: 2.0
repeat: once
corner_tolerance_m: 1.0
waypoints:
  - {p: [0, 0, 10], hover_s: 3}
  - {p: [20, 0, 10]}
  - {p: [20, 20, 10]}
  - {p: [0, 20, 10], hover_s: 3}
geofence:            # ENU metres from home
  polygons:
    - inclusion: true
      vertices: [[-5, -5], [25, -5], [25, 25], [-5, 25]]
  circles:
    - {inclusion: false, center: [35, 10], radius_m: 5}
