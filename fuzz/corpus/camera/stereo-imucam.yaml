cam0:
  T_cam_imu:
  - [0.0, -1.0, 0.0, 0.0]
  - [-1.0, 0.0, 0.0, 0.05]
  - [0.0, 0.0, -1.0, -0.08]
  - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: [1]
  camera_model: pinhole
  distortion_coeffs: [-0.28, 0.07, 0.0002, 0.00002]
  distortion_model: radtan
  intrinsics: [458.0, 457.0, 367.0, 248.0]
  resolution: [752, 480]
  rostopic: /cam0/image_raw
  timeshift_cam_imu: -0.0016
cam1:
  T_cn_cnm1:
  - [1.0, 0.0, 0.0, -0.11]
  - [0.0, 1.0, 0.0, 0.0]
  - [0.0, 0.0, 1.0, 0.0]
  - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: [0]
  camera_model: pinhole
  distortion_coeffs: [0.1, 0.01, -0.002, 0.0005]
  distortion_model: equidistant
  intrinsics: [457.0, 456.0, 379.0, 255.0]
  resolution: [752, 480]
  rostopic: /cam1/image_raw
  rate_hz: 20
  latency_ms: 15
