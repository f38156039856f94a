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
