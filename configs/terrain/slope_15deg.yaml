# Ground tilted 15 deg about the world y axis: it descends along +x (pitch > 0), so walking towards -x is uphill.
name: slope_15deg
surfaces:
  - name: slope
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    rpy_deg: [0.0, 15.0, 0.0]
    friction: 0.8
