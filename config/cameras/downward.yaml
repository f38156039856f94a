# The paper's navigation camera (§3.1): mvBlueFOX-MLC200wG, 752 x 480 global
# shutter (Aptina MT9V034), 100-degree lens, FOV ("ideal fish-eye") model,
# looking straight down. Kalibr camchain format; intrinsics chosen for a
# 100-degree horizontal field of view (w = 0.92 is typical of such lenses).
# Mounted 5 cm ahead of and 8 cm below the IMU; image up = vehicle forward,
# image right = vehicle right.
cam0:
  camera_model: pinhole
  distortion_model: fov
  distortion_coeffs: [0.92]
  intrinsics: [400.0, 400.0, 376.0, 240.0]
  resolution: [752, 480]
  T_cam_imu:
    - [0.0, -1.0, 0.0, 0.0]
    - [-1.0, 0.0, 0.0, 0.05]
    - [0.0, 0.0, -1.0, -0.08]
    - [0.0, 0.0, 0.0, 1.0]
  timeshift_cam_imu: 0.0
  rostopic: /cam0/image_raw
  rate_hz: 7.0                    # the paper measured ~7 Hz (median 6.5 Hz)
  latency_ms: 40.0
