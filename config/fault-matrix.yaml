# The fault matrix (docs/reliability.md): every fault kind the simulator can
# inject, crossed with the phase of flight it hits, each cell with the safe
# outcome the system must reach. One file: the SITL test that flies every
# cell (tests/sitl/fault_matrix_test.cpp) and the table in docs/reliability.md
# both come from it.
#
# A cell is the base scenario with one fault, aimed with `phase:` at flight 1
# entering that phase (approach: the pad first seen; final_descent: below 1 m
# above the pad; charging: the charging after flight 1, met at flight 2's
# takeoff), `at_s` after it. The run stops after `flights` flights. Outcomes
# (runtime/fault_matrix.hpp): continue, return, search, land_in_place,
# emergency_control, stay_on_pad. In no cell may the vehicle crash or go
# farther than `fly_away_margin_m` beyond where the same seed's nominal run
# went (a wind beyond the vehicle's limit carries it while it comes down).
base: scenarios/outdoor-4h.yaml
flights: 2
duration_h: 3
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
fly_away_margin_m: 60
rows:
  - name: gps_outage
    why: no fix for 60 s (a jammer, a hangar wall)
    fault: "{type: gps_outage, duration_s: 60}"
    at_s: 2
    expect: {takeoff: continue, mission: emergency_control, approach: continue,
             final_descent: continue, charging: continue}
  - name: gps_glitch
    why: the solution jumps 8 m for 30 s
    fault: "{type: gps_glitch, duration_s: 30, offset_m: [8, 0, 0]}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: gps_multipath
    why: 5 m jumps about every 8 s for 2 min (reflections near the station)
    fault: "{type: gps_multipath, duration_s: 120, jump_m: 5, interval_s: 8, length_s: 3}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: gps_dropout
    why: the receiver's messages stop for 20 s
    fault: "{type: sensor_dropout, duration_s: 20, sensor: gps}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: baro_drift
    why: the barometric altitude drifts 0.1 m/s for 10 min (weather, heating)
    fault: "{type: baro_drift, duration_s: 600, rate_mps: 0.1}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: baro_dropout
    why: no barometer for 30 s
    fault: "{type: sensor_dropout, duration_s: 30, sensor: baro}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: imu_bias_jump
    why: a shock steps the accelerometer bias by 0.6 m/s^2 and the gyro's by 0.014 rad/s
    fault: "{type: imu_bias_jump, accel_mps2: [0.3, -0.2, 0.5], gyro_radps: [0.01, 0.0, -0.01]}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: imu_vibration
    why: 1 m/s^2 and 0.02 rad/s rms of vibration for 2 min (a loose mount)
    fault: "{type: imu_vibration, duration_s: 120, accel_rms_mps2: 1.0, gyro_rms_radps: 0.02}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: imu_dropout
    why: the IMU's samples stop for 0.3 s (a driver reset)
    fault: "{type: sensor_dropout, duration_s: 0.3, sensor: imu}"
    at_s: 2
    expect: {takeoff: continue, mission: emergency_control, approach: emergency_control,
             final_descent: emergency_control, charging: continue}
  - name: imu_stuck
    why: the IMU repeats its last sample for 0.5 s
    fault: "{type: sensor_stuck, duration_s: 0.5, sensor: imu}"
    at_s: 2
    expect: {takeoff: continue, mission: emergency_control, approach: emergency_control,
             final_descent: emergency_control, charging: continue}
  - name: mag_disturbance
    why: a 40 uT field for 30 s (steel, a power line)
    fault: "{type: mag_disturbance, duration_s: 30, field_ut: [40, 0, 0]}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: mag_dropout
    why: no magnetometer for 30 s
    fault: "{type: sensor_dropout, duration_s: 30, sensor: mag}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: camera_dropout
    why: no frames for 20 s
    fault: "{type: sensor_dropout, duration_s: 20, sensor: camera}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: camera_dark
    why: the scene 20 times darker for 20 s (a cloud's shadow, an exposure fault)
    fault: "{type: camera_exposure, duration_s: 20, gain: 0.05}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: camera_glare
    why: the scene 20 times brighter for 20 s (the sun in the lens)
    fault: "{type: camera_exposure, duration_s: 20, gain: 20}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: rpm_dropout
    why: no rotor-speed reports for 30 s
    fault: "{type: sensor_dropout, duration_s: 30, sensor: rpm}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: power_dropout
    why: no battery reports for 30 s
    fault: "{type: sensor_dropout, duration_s: 30, sensor: power}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: motor_slow
    why: one motor turns 15 % slower than commanded (within the paper's check)
    fault: "{type: motor_degradation, motor: 2, efficiency: 0.85}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: thrust_loss_20
    why: one propeller gives 20 % less thrust (chipped)
    fault: "{type: motor_thrust_loss, motor: 1, fraction: 0.2}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: thrust_loss_30
    why: one propeller gives 30 % less thrust (cracked)
    fault: "{type: motor_thrust_loss, motor: 1, fraction: 0.3}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: gust
    why: a 57 km/h gust for 4 s, beyond what the vehicle can hold
    fault: "{type: wind_gust, duration_s: 4, velocity_mps: [15, 5, 0]}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: search,
             final_descent: land_in_place, charging: continue}
  - name: wind_beyond
    why: the wind rises to 53 km/h and stays (the limit is about 35 km/h)
    fault: "{type: wind_gust, velocity_mps: [14, 4, 0]}"
    at_s: 2
    expect: {takeoff: land_in_place, mission: land_in_place, approach: land_in_place,
             final_descent: land_in_place, charging: land_in_place}
  - name: battery_capacity_loss
    why: 60 % of the capacity gone at once (a cell failing)
    fault: "{type: battery_capacity_loss, fraction: 0.6}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: battery_resistance
    why: 50 mOhm more in series (a damaged cell, a loose connector)
    fault: "{type: battery_resistance, resistance_ohm: 0.05}"
    at_s: 2
    expect: {takeoff: land_in_place, mission: land_in_place, approach: land_in_place,
             final_descent: land_in_place, charging: land_in_place}
  - name: power_drain
    why: a 200 W load stuck on (a payload heater)
    fault: "{type: power_drain, power_w: 200}"
    at_s: 2
    expect: {takeoff: continue, mission: continue, approach: continue,
             final_descent: continue, charging: continue}
  - name: storage_full
    why: the engine's storage takes no writes for 2 h (a full disk)
    fault: "{type: storage_full, duration_s: 7200}"
    at_s: 2
    expect: {takeoff: stay_on_pad, mission: stay_on_pad, approach: stay_on_pad,
             final_descent: stay_on_pad, charging: stay_on_pad}
  - name: computer_reset
    why: the on-board computer reboots; in the air the restarted engine goes home and lands
    fault: "{type: computer_reset}"
    at_s: 2
    expect: {takeoff: continue, mission: return, approach: continue,
             final_descent: continue, charging: continue}
