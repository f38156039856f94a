# The paper's 4 h outdoor experiment (§8.2): a short GPS-waypoint mission of
# about a minute, then landing on the charging pad and recharging, repeated
# for four hours with no human in the loop, in a 15 km/h mean wind whose
# direction wanders. The paper flew 22 flights and spent ~10 % of the time
# flying the mission. `aerie sim` runs this scenario by default.
name: outdoor-4h
seed: 1
duration: 4h
vehicle: ../vehicles/pelican.yaml
mission: ../missions/outdoor-minute.yaml
bundle: ../bundles/flight.yaml
origin: {lat_deg: 34.2013, lon_deg: -118.1714, alt_m: 350.0}   # Pasadena, CA
magnetic_field: {declination_deg: 11.6, inclination_deg: 59.0, strength_ut: 47.0}
pad: {x: 0.0, y: 0.0, yaw_deg: 0.0, size_m: 0.9, dust_probability: 0.0}
initial_soc: 1.0
wind: {mean_kmh: 15.0, turbulence: 1.0, direction_deg: 30.0, direction_walk_deg_per_sqrt_s: 3.0}
imu: {noise_scale: 1.0}
gps: {noise_scale: 1.0}
baro: {noise_scale: 1.0}
mag: {noise_scale: 1.0}
camera: {illumination: 1.0, illumination_walk: 0.002}
faults: []
