# How `aerie estimate replay --format inertialnav` reads a log flown by another
# autopilot (docs/estimation.md, "Real data: the f450 glitch log"). The
# vehicle file's estimator section is the starting point; what follows
# replaces the parts of it that describe the vehicle's own sensors, which a
# different vehicle's do not fit. Strict like every parameter file: every key
# is required and an unknown one is an error. The defaults of
# estimation::ReplayProfile are these values (libs/estimation/test/log_replay_test.cpp).

# The estimator's noise model for that class of sensors (an ArduPilot-class
# MEMS IMU, a u-blox-class receiver), in place of the vehicle's data sheet.
noise:
  gyro_noise_density: 5.0e-3        # rad/s/sqrt(Hz)
  gyro_bias_random_walk: 1.0e-4     # rad/s^2/sqrt(Hz)
  accel_noise_density: 0.05         # m/s^2/sqrt(Hz)
  accel_bias_random_walk: 1.0e-3    # m/s^3/sqrt(Hz)
  gps_antenna_offset_m: [0.0, 0.0, 0.0]   # unknown: at the IMU
  gps_noise_h_m: 1.0
  gps_noise_v_m: 2.0
  gps_velocity_noise_h_mps: 0.3
  gps_velocity_noise_v_mps: 0.5
  mag_noise: 0.05                   # of the unit field vector
  mag_hard_iron_ut: [0.0, 0.0, 0.0] # fitted from the log instead (fit_hard_iron)
  mag_disturbance_ratio: 0.5

replay:
  # Fit the magnetometer's hard-iron offset to the log's own samples (a log
  # whose autopilot applied no offsets needs it; see mag_calibration.hpp).
  fit_hard_iron: true
  # GPS rejected this long without a break: a glitch. The onboard reference
  # is compared up to its start.
  glitch_rejection_s: 1.0
  # Still before takeoff until the gyro first turns faster than gyro_radps
  # or the specific force leaves the first second's magnitude by accel_mps2;
  # the still period ends margin_s before that.
  rest: {gyro_radps: 0.1, accel_mps2: 0.5, margin_s: 1.0}
  # Window over which a vertical velocity's change is compared with the IMU's
  # integral of vertical acceleration.
  imu_consistency_window_s: 1.0
