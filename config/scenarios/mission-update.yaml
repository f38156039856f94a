# The landing station's operator at work (paper §3): the vehicle flies the
# paper's one-minute outdoor mission from its pad; after an hour the
# operator uploads a survey, which the vehicle receives at its next check-in
# on the pad and flies from its next takeoff on; after two hours the
# operator ends the campaign, and the vehicle finishes its flight, lands,
# charges and stays on the pad. The actions go through the run's own
# landing station with the operator's token, as `aerie station mission
# upload` and `aerie station command end` would; flights.csv shows the
# mission and its version flight by flight.
name: mission-update
seed: 7
duration: 3h
vehicle: ../vehicles/pelican.yaml
mission: ../missions/outdoor-minute.yaml
bundle: ../bundles/flight.yaml
origin: {lat_deg: 34.2013, lon_deg: -118.1714, alt_m: 350.0}
magnetic_field: {declination_deg: 11.6, inclination_deg: 59.0, strength_ut: 47.0}
pad: {x: 0.0, y: 0.0, yaw_deg: 0.0, size_m: 0.9, dust_probability: 0.0}
initial_soc: 1.0
wind: {mean_kmh: 10.0, turbulence: 0.5, direction_deg: 30.0, direction_walk_deg_per_sqrt_s: 1.0}
camera: {illumination: 1.0, illumination_walk: 0.0}
faults: []
operator:
  - {at_s: 3600, upload: ../missions/survey-2min.yaml}
  - {at_s: 7200, command: end}
