# A week of operations: the paper's outdoor cycle (a short GPS-waypoint
# mission, landing on the charging pad, recharging) for seven days with no
# human in the loop, in weather that changes over the week -- calm nights,
# windy afternoons, a windy spell on days 3 and 4, a calm day 5. Nothing is
# injected: the run must end with every flight on the pad, no crash and no
# grounding, its memory flat and its storage bounded (docs/reliability.md).
name: week
seed: 7
duration: 7d
vehicle: ../vehicles/pelican.yaml
mission: ../missions/outdoor-minute.yaml
bundle: ../bundles/flight.yaml
origin: {lat_deg: 34.2013, lon_deg: -118.1714, alt_m: 350.0}   # Pasadena, CA
magnetic_field: {declination_deg: 11.6, inclination_deg: 59.0, strength_ut: 47.0}
pad: {x: 0.0, y: 0.0, yaw_deg: 0.0, size_m: 0.9, dust_probability: 0.0}
initial_soc: 1.0
wind:
  mean_kmh: 5.0
  turbulence: 1.0
  direction_deg: 30.0
  direction_walk_deg_per_sqrt_s: 3.0
  # Mean speed at night (0 h, 24 h, ...) and in the afternoon (14 h, 38 h, ...).
  schedule:
    - {at_h: 0, mean_kmh: 5}
    - {at_h: 14, mean_kmh: 15}
    - {at_h: 24, mean_kmh: 8}
    - {at_h: 38, mean_kmh: 20}
    - {at_h: 48, mean_kmh: 15}
    - {at_h: 62, mean_kmh: 30}
    - {at_h: 72, mean_kmh: 22}
    - {at_h: 86, mean_kmh: 30}
    - {at_h: 96, mean_kmh: 10}
    - {at_h: 110, mean_kmh: 5, turbulence: 0.5}
    - {at_h: 120, mean_kmh: 2, turbulence: 0.5}
    - {at_h: 134, mean_kmh: 15, turbulence: 1.0}
    - {at_h: 144, mean_kmh: 10}
    - {at_h: 158, mean_kmh: 25}
    - {at_h: 168, mean_kmh: 12}
imu: {noise_scale: 1.0}
gps: {noise_scale: 1.0}
baro: {noise_scale: 1.0}
mag: {noise_scale: 1.0}
camera: {illumination: 1.0, illumination_walk: 0.002}
faults: []
