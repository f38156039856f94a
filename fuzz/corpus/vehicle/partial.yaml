name: seed
limits: {max_speed_mps: 3.0, max_accel_mps2: 2.0, max_tilt_deg: 30}
camera:
  file: ../cameras/downward.yaml
  camera_id: cam0
