# The paper's improved bundle (§8.1.1): 48 cm and 15 cm tags distributed
# symmetrically about the landing point, so that angular errors do not turn
# into a lever-arm error at the charging surface's centre. It takes more room.
family: tag36h11
tag_bundles:
  - name: improved_bundle
    layout:
      - {id: 0, size: 0.48, x: 0.85, y: 0.0, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
      - {id: 4, size: 0.48, x: -0.85, y: 0.0, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
      - {id: 1, size: 0.15, x: 0.0, y: 0.57, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
      - {id: 2, size: 0.15, x: 0.0, y: -0.57, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
      - {id: 3, size: 0.15, x: 0.85, y: 0.45, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
      - {id: 5, size: 0.15, x: -0.85, y: -0.45, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
      - {id: 6, size: 0.15, x: 0.85, y: -0.45, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
      - {id: 7, size: 0.15, x: -0.85, y: 0.45, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
