# A survey drawn in QGroundControl (config/missions/survey-qgc.plan: a
# takeoff, a survey complex item of four 40 m transects 12 m apart at 10 m,
# and a return to launch), flown for an hour in the outdoor run's 15 km/h
# wind: each flight flies the survey, lands on the charging pad and recharges.
name: survey-qgc
seed: 1
duration: 1h
vehicle: ../vehicles/pelican.yaml
mission: ../missions/survey-qgc.plan   # a QGroundControl survey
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
