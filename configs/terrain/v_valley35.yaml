# Paper motion (2): V valley along x, sides rising at 35 deg to either side of y = 0, mu 0.5
# (tan 35 deg = 0.70 > mu: no foot can push vertically; each side must push inwards). docs/results.md.
name: v_valley35
surfaces:
  - name: left_wall    # rises towards +y
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    rpy_deg: [35.0, 0.0, 0.0]
    friction: 0.5
  - name: right_wall   # rises towards -y
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    rpy_deg: [-35.0, 0.0, 0.0]
    friction: 0.5
