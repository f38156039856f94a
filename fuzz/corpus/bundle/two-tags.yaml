family: tag36h11
tag_bundles:
  - name: seed
    layout:
      - {id: 0, size: 0.48, x: 0.0, y: 0.0, z: 0.0, qw: 1, qx: 0, qy: 0, qz: 0}
      - {id: 5, size: 0.1, x: 0.3, y: -0.2, z: 0.0, qw: 0.7071068, qx: 0, qy: 0, qz: 0.7071068}
