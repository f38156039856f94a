# The paper's flight bundle (§8.1, Fig. landing station): one 48 cm tag and
# three 15 cm tags placed beside the 90 x 90 cm charging surface. Pad frame:
# origin at the centre of the charging surface (the landing point), x towards
# the tags, z up. Sizes are the black border squares; each tag also has a white
# border of one cell (1/8 of its size).
family: tag36h11
tag_bundles:
  - name: flight_bundle
    layout:
      - {id: 0, size: 0.48, x: 0.85, y: 0.12, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
      - {id: 1, size: 0.15, x: 0.62, y: -0.33, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
      - {id: 2, size: 0.15, x: 0.85, y: -0.33, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
      - {id: 3, size: 0.15, x: 1.08, y: -0.33, z: 0.0, qw: 1.0, qx: 0.0, qy: 0.0, qz: 0.0}
