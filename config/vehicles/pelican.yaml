# AscTec Pelican-class quadrotor, as flown in the paper (Malyuta et al., §3.1:
# modified AscTec Pelican, 3S1P 6200 mAh LiPo, 100-degree downward camera).
name: pelican

# Kinematic limits every planned trajectory respects.
limits:
  # AscTec lists 16 m/s for the Pelican airframe; a data-acquisition vehicle
  # flies far slower (the paper's missions run at 1-2 m/s), so plans are capped
  # well inside the envelope.
  max_speed_mps: 5.0
  max_accel_mps2: 3.0
  max_jerk_mps3: 10.0
  # The translation controller limits the thrust vector to a 20-degree cone
  # (paper §6); plans must stay inside it.
  max_tilt_deg: 20.0
  max_yaw_rate_dps: 45.0

guidance:
  # Peak acceleration the planner aims for in fillets, starts and stops.
  nominal_accel_mps2: 1.0
  # Peak jerk aimed for in the same pieces (keeps small velocity changes smooth).
  nominal_jerk_mps3: 2.0

# ---------------------------------------------------------------------------
# Physical model for the simulator (libs/sim).
#
# Rotor and inertia constants are those of the Pelican model of RotorS (Furrer
# et al., "RotorS -- a modular Gazebo MAV simulator framework", 2016;
# rotors_description/urdf/pelican.xacro): '+' layout, arm 0.21 m, k_f
# 9.9865e-6 N/(rad/s)^2, k_m 0.016 m, time constants 12.5/25 ms, 838 rad/s.
# The mass is the Pelican's maximum take-off mass (AscTec: 1.65 kg), since the
# paper's vehicle carries a thermal camera, an Odroid XU4, an RTK receiver and a
# 6200 mAh battery; the RotorS inertia (for 1.0 kg) is scaled by the same ratio.
airframe:
  mass_kg: 1.65
  inertia_kgm2: [0.0165, 0.0165, 0.033]

rotors:
  layout:                     # hub positions in B (FLU) [m]; spin seen from above
    - {p: [0.21, 0.0, 0.05], spin: cw}     # front
    - {p: [0.0, 0.21, 0.05], spin: ccw}    # left
    - {p: [-0.21, 0.0, 0.05], spin: cw}    # back
    - {p: [0.0, -0.21, 0.05], spin: ccw}   # right
  thrust_coefficient: 9.9865e-6   # k_f [N/(rad/s)^2]
  moment_coefficient_m: 0.016     # drag torque per thrust [m]
  time_constant_up_s: 0.0125
  time_constant_down_s: 0.025
  max_speed_radps: 838.0          # at nominal_voltage_v; scales with battery voltage
  nominal_voltage_v: 11.1
  inertia_kgm2: 6.0e-5            # 10" propeller (~10 g) plus motor bell
  drag_coefficient: 8.06428e-5    # RotorS rotor_drag_coefficient [N/((rad/s)(m/s))]
  motor_efficiency: 0.75          # typical outrunner + ESC at hover load
  pole_pairs: 7                   # 14-pole outrunner

aero:
  # C_d A per body axis: the central stack (about 0.15 x 0.13 m, C_d ~ 1)
  # sideways, the rotor discs and frame from above.
  body_drag_area_m2: [0.02, 0.02, 0.08]
  air_density_kgpm3: 1.225               # ISA sea level

contact:
  feet:                       # landing-gear feet in B [m]
    - {p: [0.15, 0.15, -0.12]}
    - {p: [-0.15, 0.15, -0.12]}
    - {p: [-0.15, -0.15, -0.12]}
    - {p: [0.15, -0.15, -0.12]}
  stiffness_npm: 2000.0       # per foot: 2 mm static sag
  damping_nspm: 40.0          # per foot: about 0.7 of critical
  friction: 0.6               # rubber feet on the pad
  crash_impact_mps: 3.0       # foot touchdown speed the landing gear survives
  crash_tilt_deg: 60.0        # tilt on the ground beyond which it has tipped over

# 3S1P 6200 mAh LiPo (paper §3.1). Series resistance of a 25C pack of this
# size (about 10 mOhm per cell); the open-circuit table is a typical LiPo
# rest-voltage curve (4.2 V full, steep knee below 10 %).
battery:
  cells: 3
  capacity_ah: 6.2
  series_resistance_ohm: 0.03
  polarization_resistance_ohm: 0.015
  polarization_time_constant_s: 30.0
  cutoff_v_per_cell: 3.0
  ocv_per_cell: [0.0, 3.27, 0.05, 3.61, 0.10, 3.69, 0.20, 3.73, 0.30, 3.77, 0.40, 3.79,
                 0.50, 3.82, 0.60, 3.87, 0.70, 3.92, 0.80, 3.97, 0.90, 4.06, 1.0, 4.20]

# On-board balance charger fed by the leg contacts (paper §3.1: CRC C6S).
# 4 A (0.65 C) keeps LiPo charging gentle, which is why the paper's charging
# periods were about ten times its short data flights.
charger:
  current_a: 4.0
  voltage_per_cell_v: 4.2
  termination_current_a: 0.31   # C/20

avionics:
  power_w: 15.0               # Odroid XU4, autopilot, GPS, camera, radios

sensors:
  # ADIS16448-class MEMS IMU (the RotorS IMU defaults, from its datasheet).
  imu:
    rate_hz: 200
    latency_ms: 0
    gyro_noise_density: 3.394e-4      # rad/s/sqrt(Hz)
    gyro_bias_random_walk: 3.879e-5   # rad/s^2/sqrt(Hz)
    gyro_turn_on_bias: 8.7e-3         # rad/s
    accel_noise_density: 4.0e-3       # m/s^2/sqrt(Hz)
    accel_bias_random_walk: 6.0e-3    # m/s^3/sqrt(Hz)
    accel_turn_on_bias: 0.196         # m/s^2
  # Trimble BD930 without RTK corrections (the paper's receiver, §3.1), metre
  # class: white noise plus a slowly wandering error; gps.noise_scale = 0.1 in
  # a scenario gives RTK-class figures. See docs/simulator.md.
  gps:
    rate_hz: 10
    latency_ms: 50
    antenna_offset_m: [0.0, 0.0, 0.12]
    white_noise_h_m: 0.3
    white_noise_v_m: 0.5
    drift_h_m: 0.7
    drift_v_m: 1.2
    drift_time_constant_s: 300
    velocity_noise_mps: 0.05
  baro:
    rate_hz: 50
    latency_ms: 20
    noise_m: 0.15
    drift_m: 0.5
    drift_time_constant_s: 600
  mag:
    rate_hz: 50
    latency_ms: 10
    noise_ut: 0.3
    hard_iron_ut: [4.0, -2.5, 1.5]
  rpm:
    rate_hz: 10
  power:
    rate_hz: 10
    voltage_noise_v: 0.01
    current_noise_a: 0.1

# ---------------------------------------------------------------------------
# Cascaded flight control (paper §6). Gains follow from the bandwidths; see
# docs/control.md for the derivation and the bandwidths measured in SITL.
control:
  rates_hz: {translation: 100, attitude: 250, body_rate: 500}
  translation:
    bandwidth_radps: 1.5        # reference -> position (paper: 1-2 rad/s)
    feedback_pole_radps: 1.5    # triple pole of the PID: Kd = 3w, Kp = 3w^2, Ki = w^3
    integral_limit_mps2: 2.0
    tilt_max_deg: 20.0          # thrust-vector cone (paper §6)
    max_vertical_accel_mps2: 4.0
  attitude:
    bandwidth_radps: 6.0        # tilt (paper: 5-10 rad/s)
    yaw_bandwidth_radps: 2.5
    max_rate_radps: 4.0
  body_rate:
    bandwidth_radps: 40.0       # roll/pitch; paper: about 40 rad/s
    yaw_bandwidth_radps: 12.0   # rotor-drag yaw torque is weak: see control_params.hpp
    trim_torque_time_s: 1.0     # low-pass of the torque held while the gyro fails
  mixer:
    motor_map: [9.9865e-6, 0.0, 0.0]   # thrust = k2 w^2 + k1 w + k0 [N], w in rad/s
    min_rotor_speed_radps: 150.0
    max_rotor_speed_radps: 790.0       # headroom below the 838 rad/s of a full battery
  emergency:
    descent_speed_mps: 2.0             # paper §6: -2 m/s open loop
    drop_fraction: 0.25
    touchdown_specific_force_mps2: 15.0

# ---------------------------------------------------------------------------
# Navigation camera: the lens/extrinsics file (Kalibr format, relative to this
# file) and the image sensor the simulator renders with. mvBlueFOX-MLC200wG:
# Aptina MT9V034, 752 x 480 global shutter, 6 um pixels, ~55 dB linear dynamic
# range (full well ~10 ke-, read noise ~18 e-).
camera:
  file: ../cameras/downward.yaml
  # camera_id: cam0                  # which camera of a multi-camera camchain (default cam0)
  sensor:
    full_well_e: 10000
    read_noise_e: 18
    max_gain: 4.0
    exposure_min_ms: 0.02
    exposure_max_ms: 8.0
    target_mean_dn: 110
    auto_exposure_rate: 0.5
    lens_blur_px: 0.6
    daylight_e_per_s: 2.0e7

# ---------------------------------------------------------------------------
# Landing vision (paper §4.1, docs/vision.md): the AprilTag detector, the
# bundle pose, the RLS pad filter and the tag tracker.
vision:
  detector:
    # Quads found on the image decimated by 2: 2.5x faster than at full
    # resolution, the corners still refined on the full image; accuracy is
    # unchanged up to 7 m and the bundle is still found from 10 m -- the
    # landing flies at 2-6 m (docs/autonomy.md).
    quad_decimate: 2.0
    quad_sigma: 0.0               # Gaussian blur before quad detection [px]
    refine_edges: true
    decode_sharpening: 0.25
    threads: 1
    max_hamming: 1                # decodes with more corrected bits are rejected
    min_decision_margin: 20.0     # weaker decodes are rejected
    refine_corners: true          # corners fitted to the tag's bitmap (corner_refiner.hpp)
    refine_max_side_px: 32.0      # ... on tags up to this size; larger keep libapriltag's
  pose:
    outlier_px: 3.0               # a tag reprojecting farther off is dropped
    prior_cone_rad: 1.0           # max angle between the pad normal and the prior
    min_sigma_px: 0.2
    level_prior_sigma_rad: 0.02   # the pad is level: its normal pulled to the prior (0: off)
    pixel_sigma_px: 0.1           # corner noise assumed when weighting that prior
  filter:
    forgetting: 0.98              # per update (1: none)
    min_measurements: 10
    converged_position_m: 0.03    # 1-sigma, horizontal
    converged_yaw_rad: 0.035      # 1-sigma (2 degrees)
  tracking:
    enabled: true                 # false: every frame a whole-frame search
    full_search_every: 32         # frames
    margin_fraction: 0.3          # windows around each predicted tag: this of its side,
    margin_px: 8.0                # ... at least this
    min_expected_side_px: 12.0    # smaller predicted tags are not expected to be found
    max_window_fraction: 0.5      # above this of the frame, one whole-frame search

# ---------------------------------------------------------------------------
# Payload (paper §3, hardware item 2): a FLIR Ax5-series thermal camera
# looking straight down, here an A35 (320 x 256, 48 x 39 degrees with the
# 9 mm lens, NETD < 0.05 K), capturing while the mission's data trajectory is
# flown. At 0.25 Hz and 2 m/s the captures are 8 m apart along the track,
# against a 6.4 m footprint at 9 m: a time series of the swath, not a
# mosaic; 0.5 Hz would overlap them by a fifth at twice the cost
# (docs/performance.md, "Payload and landing station"). Each capture is a
# 16-bit PNG (0.01 K per count) kept in the onboard store until the landing
# station has acknowledged it.
payload:
  thermal_camera:
    rate_hz: 0.25
    resolution: [320, 256]
    hfov_deg: 48.0
    netd_k: 0.05
  store:
    quota_mb: 4000               # of the companion computer's storage

# ---------------------------------------------------------------------------
# State estimation (paper §4.2). Process noise comes from sensors.imu above;
# these are the aiding sensors' noise as the filter models them, its gates,
# initialisation and health thresholds.
estimator:
  gps:
    noise_h_m: 0.3              # white part, per axis (BD930 without RTK)
    noise_v_m: 0.5
    drift_h_m: 0.7              # the slowly wandering part (Gauss-Markov state)
    drift_v_m: 1.2
    drift_time_constant_s: 300
    velocity_noise_h_mps: 0.06   # the receiver's 0.05, inflated for what the filter leaves out
    velocity_noise_v_mps: 0.06   # (latency rounding, lever-arm rate); sets the Monte-Carlo NEES at its expected value
  baro:
    noise_m: 0.15
    bias_walk_m_per_sqrt_s: 0.03
  mag:
    noise: 0.02                 # of the unit field vector
    hard_iron_ut: [4.0, -2.5, 1.5]   # from the ground calibration
    disturbance_ratio: 0.15     # |m| this far off the site's field: disturbed, not fused
  gates:
    chi2_3dof: 16.27            # p = 0.999
    chi2_2dof: 13.82
    chi2_1dof: 10.83
  init:
    still_s: 1.0
    # The at-rest test of the still period (docs/estimation.md): the IMU's
    # sample spread against its data-sheet noise.
    still_noise_margin: 3.0            # noisier than the data sheet by up to this factor
    still_gyro_motion_rms_radps: 0.01  # rocking on the feet tolerated, per axis
    still_accel_motion_rms_mps2: 0.1
    still_gravity_sigmas: 5.0          # |mean f| - g within this many turn-on bias sigmas
    still_false_alarm: 1.0e-6          # chance of rejecting a vehicle at rest
    attitude_sigma_deg: 2.0
    yaw_sigma_deg: 5.0
  health:
    imu_timeout_s: 0.05
    gps_timeout_s: 1.0
    gps_lost_s: 5.0
    baro_timeout_s: 1.0
    mag_timeout_s: 1.0
    max_position_sigma_m: 10.0
    stuck_imu_samples: 20        # identical IMU samples: a stuck sensor (0: no test)
    divergence_nis: 6.0          # mean NIS of accepted GPS fixes (3 expected)
    gps_reset_s: 2.0             # every fix rejected this long: reset to the receiver (0: never)
    landmark_reset_s: 3.0        # every pad fix rejected this long: reset to the pad (0: never)
  # Two height sources agreeing against the accelerometer (a bias step from a
  # shock): docs/estimation.md. At 1.0 or 1.5 the test tripped on the real
  # f450 log, whose vertical accelerometer disagrees with its GPS and
  # barometer; at 2.0 it does not.
  accel_consistency:
    ratio: 2.0
    time_s: 0.5
    probation_s: 10.0
    accel_noise_mps2_per_sqrt_hz: 0.5
    accel_bias_walk_mps3_per_sqrt_hz: 0.2
    bias_step_mps2: 1.0         # the covariance is opened for a step this large
  # The IMU noise measured from its own samples (a loose mount, a damaged
  # propeller) replaces the datasheet's density when `ratio` times larger:
  # docs/estimation.md.
  vibration: {time_s: 1.0, ratio: 3.0, clip: 9.0}   # clip: one shock counts little
  history_s: 0.5
  output_smoothing_s: 0.3       # corrections reach the controllers over this time constant

# Autonomy engine (paper §7): autopilot goals, battery policy and charging
# supervision. See docs/autonomy.md.
autonomy:
  state_lost_s: 0.25            # invalid estimate this long in the air: lost
  # The health monitor (docs/autonomy.md): the camera on for camera_grace_s
  # and slower than min_camera_rate_hz is camera_rate_low; a rotor slower
  # than min_armed_rpm while armed, for motor_rpm_low_s, is motor_rpm_low.
  min_camera_rate_hz: 3.0
  camera_grace_s: 2.0
  min_armed_rpm: 500
  motor_rpm_low_s: 0.5
  # A mission's geofence (docs/mission-file.md): the estimate leaving it is a
  # breach (from the mission: return and land; from a return or a landing:
  # land in place); back inside this long, a new breach is a new event.
  geofence_rearm_s: 2.0
  # The vehicle cannot hold its position (a wind beyond its limit, about
  # 35 km/h: docs/reliability.md) when the horizontal tracking error stays
  # above max_error_m without closing in at closing_mps (low-passed over
  # closing_tau_s) for time_s (longer than a gust: after one the vehicle
  # flies back): it returns (from the mission, with home downwind) or lands
  # in place.
  position_hold: {max_error_m: 4.0, time_s: 6.0, closing_mps: 0.5, closing_tau_s: 0.5,
                  far_error_m: 25.0}   # this far off and moving away: at once
  storage_max_events: 20000     # the storage's event log keeps the latest (about 2 MB)
  takeoff:
    motor_check_spin_s: 1.5     # at idle before the speeds are read
    motor_check_tolerance_rpm: 400   # paper §7.3
    motor_check_attempts: 10         # paper §7.3
    settle_s: 1.0               # motors off after the check: rotors stop, the gear settles
    estimator_timeout_s: 10
    estimator_attempts: 6       # a gust rocking the vehicle on the pad can spoil the still period
    estimator_pause_s: 10
    altitude_m: 3.0
    climb_speed_mps: 1.0
    # A takeoff stopped on the pad by a failed check: stay, charge, retry
    # after a back-off doubling from 60 s to at most 30 min; the sixth abort
    # in a row (about 33 min of trying) is a persistent fault: grounded.
    retry_backoff_s: 60
    retry_backoff_max_s: 1800
    max_aborted_takeoffs: 6
  landing:
    approach_altitude_m: 4.0    # above home
    return_speed_mps: 2.0
    look_s: 1.0
    search: {altitude_m: 6.0, overlap: 0.3, max_radius_m: 12.0, speed_mps: 1.0}
    converge_timeout_s: 15
    align_height_m: 2.0         # h_align (§4.1.2)
    align_tolerance_m: 0.06
    align_settle_s: 1.0
    realign_factor: 3.0         # settling: this many tolerances off (or the pad moved by one) ...
    realign_after_s: 1.0        # ... after this long: align again
    settle_timeout_s: 15.0      # not settled this long: a new approach
    descent_speed_mps: 0.3
    descent_overshoot_m: 0.5    # the descent line ends this far below the landing point
    climb_back_speed_mps: 0.6   # back up to the alignment height after an abort
    touchdown_height_m: 0.3     # paper §7.5
    touchdown_speed_mps: 0.1    # paper §7.5
    touchdown_thrust_fraction: 0.8   # ... and thrust below this of hover,
    touchdown_hold_s: 0.5            # ... all held this long
    decision_height_m: 0.8
    lateral_tolerance_m: 0.15
    decision_band_m: 0.05       # "at the decision height": within this of it
    max_approaches: 3
    touchdown_timeout_s: 5.0   # no touchdown this long after the descent ended: retry
    camera_wait_s: 60.0        # camera failing: hold this long for frames, then land in place
    pad_lost_s: 2.0
    centre_distance_m: 1.0      # pad first seen farther off than this: move over it
  emergency_lander:
    descent_speed_mps: 0.3      # paper §7.6
    touchdown_speed_mps: 0.1    # paper §7.6
    wind_descent_speed_mps: 1.5 # when the position cannot be held: less drift
  battery_policy:
    reserve_fraction: 0.15
    critical_fraction: 0.08
    critical_v_per_cell: 3.7    # I*R-compensated, held 2 s: about 10 % left (OCV table)
    search_allowance_s: 90
    landing_allowance_s: 60
    takeoff_soc: 0.95
    report_timeout_s: 2.0       # at boot, for the first battery report
  charging:
    contact_timeout_s: 10
    min_current_a: 0.5
    max_retries: 3
    hop_height_m: 1.5

# ---------------------------------------------------------------------------
# Companion mode (docs/companion.md): `aerie vehicle` flies this vehicle from
# a companion computer beside its autopilot, which keeps its own estimator
# and position controller. `aerie sim` always flies the full stack.
companion:
  autopilot: px4                # px4: OFFBOARD; ardupilot: GUIDED
  system_id: 1                  # the autopilot's MAV_SYS_ID
  component_id: 1               # MAV_COMP_ID_AUTOPILOT1
  own_component_id: 191         # MAV_COMP_ID_ONBOARD_COMPUTER
  heartbeat_hz: 1.0
  connect_timeout_s: 60.0       # no autopilot heard at the start this long: give up
  link_timeout_s: 10.0          # no heartbeat this long later: the autopilot is lost
  estimate_timeout_s: 0.5       # its estimate this old is invalid (PX4 stops sending it)
  camera_timeout_s: 2.0         # pre-arm: no camera frame this long keeps it on the ground
  arm_timeout_s: 20.0           # takeoff: armed under offboard control by then
  ask_rates: true               # SET_MESSAGE_INTERVAL for what it reads (ArduPilot needs it)
  state_rate_hz: 50.0           # LOCAL_POSITION_NED, ATTITUDE_QUATERNION, HIGHRES_IMU
  status_rate_hz: 1.0           # EXTENDED_SYS_STATE, BATTERY_STATUS
  setpoint_rate_hz: 20.0        # PX4 leaves OFFBOARD below 2 Hz
  stream_before_offboard_s: 1.5 # PX4 wants the stream running for 1 s first
  retry_after_refusal_s: 2.0
  confirm_timeout_s: 3.0        # an accepted mode or arming the heartbeat must show
  takeoff_altitude_m: 1.0       # ardupilot: NAV_TAKEOFF's altitude; the climb's setpoints follow
  commands: {retry_s: 1.0, max_attempts: 3, in_progress_timeout_s: 10.0}
