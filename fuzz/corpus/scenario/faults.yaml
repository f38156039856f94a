name: seed
seed: 7
duration: 30m
vehicle: ../vehicles/pelican.yaml
mission: ../missions/outdoor-minute.yaml
bundle: ../bundles/flight.yaml
origin: {lat_deg: 46.5, lon_deg: 6.6, alt_m: 400.0}
magnetic_field: {declination_deg: 2.0, inclination_deg: 63.0, strength_ut: 48.0}
pad: {x: 1.0, y: -2.0, yaw_deg: 90.0, size_m: 0.9, dust_probability: 0.1}
initial_soc: 0.5
wind: {mean_kmh: 20.0, turbulence: 1.5, direction_deg: 200.0, direction_walk_deg_per_sqrt_s: 1.0}
faults:
  - {type: gps_outage, phase: mission, at_s: 5, duration_s: 10}
