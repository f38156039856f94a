# Wind through the geofence (docs/mission-file.md, "Geofence"). The fenced
# square's fence is 5 m outside its path. In flight 1 a 65 km/h gust from the
# north, 8 s into the mission, blows the vehicle through the fence's south
# side: the engine ends the mission, returns and lands on the pad. In flight 2
# a gust from the east 2 s into the approach blows it through the west side
# on its way home: the return itself has left the fence, so it lands in place.
name: geofence-breach
seed: 1
duration: 40m
vehicle: ../vehicles/pelican.yaml
mission: ../missions/fenced-square.yaml
bundle: ../bundles/flight.yaml
origin: {lat_deg: 34.2013, lon_deg: -118.1714, alt_m: 350.0}
magnetic_field: {declination_deg: 11.6, inclination_deg: 59.0, strength_ut: 47.0}
pad: {x: 0.0, y: 0.0, yaw_deg: 0.0, size_m: 0.9, dust_probability: 0.0}
initial_soc: 1.0
wind: {mean_kmh: 5.0, turbulence: 0.5, direction_deg: 30.0, direction_walk_deg_per_sqrt_s: 1.0}
imu: {noise_scale: 1.0}
gps: {noise_scale: 1.0}
baro: {noise_scale: 1.0}
mag: {noise_scale: 1.0}
camera: {illumination: 1.0, illumination_walk: 0.0}
faults:
  - {type: wind_gust, phase: mission, flight: 1, at_s: 8, duration_s: 4, velocity_mps: [0, -18, 0]}
  - {type: wind_gust, phase: approach, flight: 2, at_s: 2, duration_s: 4, velocity_mps: [-18, 0, 0]}
