# The paper's SITL landing study (§8.1, "Vision-based Landing Accuracy"):
# landings in a random wind averaging 30 km/h whose direction is a random
# walk. The paper flew 200 landings on the true vehicle pose and measured a
# 2-sigma landing error of 0.09 x 0.08 m; here every landing flies on the EKF
# and the vision pipeline. Run it with
#   aerie sim config/scenarios/landings-30kmh.yaml --flights 200 --out DIR
# (the duration is only an upper bound; 200 cycles take about 36 h simulated).
name: landings-30kmh
seed: 30
duration: 48h
vehicle: ../vehicles/pelican.yaml
mission: ../missions/outdoor-minute.yaml
bundle: ../bundles/flight.yaml
origin: {lat_deg: 34.2013, lon_deg: -118.1714, alt_m: 350.0}
magnetic_field: {declination_deg: 11.6, inclination_deg: 59.0, strength_ut: 47.0}
pad: {x: 0.0, y: 0.0, yaw_deg: 0.0, size_m: 0.9, dust_probability: 0.0}
initial_soc: 1.0
wind: {mean_kmh: 30.0, turbulence: 1.0, direction_deg: 0.0, direction_walk_deg_per_sqrt_s: 3.0}
imu: {noise_scale: 1.0}
gps: {noise_scale: 1.0}
baro: {noise_scale: 1.0}
mag: {noise_scale: 1.0}
camera: {illumination: 1.0, illumination_walk: 0.002}
faults: []
