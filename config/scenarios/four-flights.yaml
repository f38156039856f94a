# The paper's four-flight demonstration of the autonomy engine (§8.2,
# "Autonomy Engine" figure), each flight one dominant mode of operation:
#   1. nominal: takeoff, mission, landing, charging;
#   2. a low battery aborts the mission: a payload heater stuck on
#      (power_drain) doubles the consumption, the remaining energy no longer
#      covers the way home with its reserve, and the vehicle returns;
#   3. the pad is not visible on return (the camera's frames are saturated
#      for a while: camera_exposure), so the landing autopilot flies the
#      spiral grid search until the bundle is seen (a camera that delivers no
#      frames at all is waited for, not searched with);
#   4. a damaged cell (battery_resistance) sags the voltage to critical during
#      the mission: emergency landing in place, away from the pad.
# Each fault counts its time from its flight's liftoff (`after_liftoff`);
# tests/cli/sim_cli_test.cpp asserts the master-state sequence flight by flight.
name: four-flights
seed: 4
duration: 130m
vehicle: ../vehicles/pelican.yaml
mission: ../missions/survey-5min.yaml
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
faults:   # each aimed at its flight: times count from that flight's liftoff
  - {type: power_drain, after_liftoff: 2, at_s: 5, duration_s: 210, power_w: 280}
  - {type: camera_exposure, gain: 1000, after_liftoff: 3, at_s: 150, duration_s: 133}
  - {type: battery_resistance, after_liftoff: 4, at_s: 90, resistance_ohm: 0.04}
