# The GPS drifts by metres (§4.2, last paragraph): the receiver's errors three
# times the vehicle's model -- white noise 0.9 m / 1.5 m, a wandering error of
# 2.1 m / 3.6 m (1 sigma) with its 300 s correlation time -- and it reports
# its accuracy accordingly, as a receiver under poor sky view does. The
# vehicle still lands on the 90 cm surface every time: during each landing
# the pad seen by the camera re-localises the vehicle (the estimator's GPS
# error state takes up what the receiver is off by). Otherwise the 4 h
# outdoor experiment's cycle, for 45 minutes.
name: gps-drift
seed: 3
duration: 45m
vehicle: ../vehicles/pelican.yaml
mission: ../missions/outdoor-minute.yaml
bundle: ../bundles/flight.yaml
origin: {lat_deg: 34.2013, lon_deg: -118.1714, alt_m: 350.0}
magnetic_field: {declination_deg: 11.6, inclination_deg: 59.0, strength_ut: 47.0}
pad: {x: 0.0, y: 0.0, yaw_deg: 0.0, size_m: 0.9, dust_probability: 0.0}
initial_soc: 1.0
wind: {mean_kmh: 15.0, turbulence: 1.0, direction_deg: 30.0, direction_walk_deg_per_sqrt_s: 3.0}
imu: {noise_scale: 1.0}
gps: {noise_scale: 3.0}
baro: {noise_scale: 1.0}
mag: {noise_scale: 1.0}
camera: {illumination: 1.0, illumination_walk: 0.002}
faults: []
