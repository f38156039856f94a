# The landing station's link under faults (paper §3: the vehicle downlinks
# its data over WiFi while it rests on the pad). A weak link (0.2 Mbit/s,
# about 3 s per capture) keeps a transfer going for most of each time on
# the pad, and the faults land in the middle of transfers:
#   - the link drops three times on the pad after flight 1, and twice after
#     flight 2 (link_down);
#   - the station is unreachable for a while after flight 3 (station_down);
#     tests/cli/station_cli_test.cpp also kills a real `aerie station serve`
#     process with SIGKILL in mid-transfer and restarts it;
#   - the vehicle's computer resets on the pad after flight 4, mid-upload;
#   - the onboard store is a 2 MB card, so it reaches its quota and drops
#     captures the station has acknowledged, oldest first.
# Nothing may be lost and nothing stored twice: the onboard index and the
# station's catalogue must agree capture for capture.
name: link-faults
seed: 11
duration: 90m
vehicle: ../vehicles/pelican.yaml
mission: ../missions/outdoor-minute.yaml
bundle: ../bundles/flight.yaml
origin: {lat_deg: 34.2013, lon_deg: -118.1714, alt_m: 350.0}
magnetic_field: {declination_deg: 11.6, inclination_deg: 59.0, strength_ut: 47.0}
pad: {x: 0.0, y: 0.0, yaw_deg: 0.0, size_m: 0.9, dust_probability: 0.0}
initial_soc: 1.0
wind: {mean_kmh: 10.0, turbulence: 0.5, direction_deg: 30.0, direction_walk_deg_per_sqrt_s: 1.0}
camera: {illumination: 1.0, illumination_walk: 0.0}
link: {mbps: 0.2}
payload: {store_quota_mb: 2}
faults:
  - {type: link_down, phase: charging, flight: 1, at_s: 4, duration_s: 2}
  - {type: link_down, phase: charging, flight: 1, at_s: 11, duration_s: 3}
  - {type: link_down, phase: charging, flight: 1, at_s: 19, duration_s: 5}
  - {type: link_down, phase: charging, flight: 2, at_s: 6, duration_s: 20}
  - {type: link_down, phase: charging, flight: 2, at_s: 31, duration_s: 2}
  - {type: station_down, phase: charging, flight: 3, at_s: 7, duration_s: 15}
  - {type: computer_reset, phase: charging, flight: 4, at_s: 9}
