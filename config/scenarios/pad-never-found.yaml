# Failure path: the camera delivers its frames but they are saturated (an
# exposure fault), so no tag is ever found: the landing autopilot flies the
# bounded spiral grid search, then lands in place (the emergency lander)
# instead of hovering until the battery is gone. (A camera that delivers no
# frames at all is not searched with: the vehicle holds for them, up to
# autonomy.landing.camera_wait_s, then lands in place.)
name: pad-never-found
seed: 7
duration: 15m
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
  - {type: camera_exposure, at_s: 0, gain: 1000}   # saturated white: no tag can be found
