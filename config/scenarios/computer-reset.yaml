# Failure path: the on-board computer reboots in the middle of a charging
# period (the paper's reason to keep the home position in permanent memory,
# §7.3). The engine restarts from its SQLite storage: same home, same flight
# count, still charging, and flies on.
name: computer-reset
seed: 7
duration: 30m
vehicle: ../vehicles/pelican.yaml
mission: ../missions/outdoor-minute.yaml
bundle: ../bundles/flight.yaml
origin: {lat_deg: 34.2013, lon_deg: -118.1714, alt_m: 350.0}
magnetic_field: {declination_deg: 11.6, inclination_deg: 59.0, strength_ut: 47.0}
pad: {x: 0.0, y: 0.0, yaw_deg: 0.0, size_m: 0.9, dust_probability: 0.0}
initial_soc: 1.0
wind: {mean_kmh: 10.0, turbulence: 0.5, direction_deg: 30.0, direction_walk_deg_per_sqrt_s: 1.0}
imu: {noise_scale: 1.0}
gps: {noise_scale: 1.0}
baro: {noise_scale: 1.0}
mag: {noise_scale: 1.0}
camera: {illumination: 1.0, illumination_walk: 0.0}
faults:
  - {type: computer_reset, at_s: 200}
