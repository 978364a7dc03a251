# Paper motion (1): a 25 deg slope rising towards +x (pitch < 0), mu 0.6 (tan 25 deg = 0.47 < 0.6).
# The robot starts at the origin on the slope (sim_bridge initial.align_to_terrain). docs/results.md.
name: slope25
surfaces:
  - name: slope
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    rpy_deg: [0.0, -25.0, 0.0]
    friction: 0.6
