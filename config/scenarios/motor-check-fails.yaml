# Failure path: a degraded motor (70 % of the commanded speed: a loose
# I2C cable or a worn bearing, paper §7.3) fails the motor nominal-performance
# check ten times at every takeoff. Each takeoff is aborted on the pad and
# retried after a back-off; the sixth abort in a row (after about 33 min) is a
# persistent fault, so the vehicle is grounded with the reason, never airborne.
name: motor-check-fails
seed: 7
duration: 1h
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
  - {type: motor_degradation, at_s: 0, motor: 2, efficiency: 0.7}
