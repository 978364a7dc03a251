# Paper scenario (Fig. 5 of the TV-MPC paper, leap): from the floor onto the 20 cm platform of
# configs/terrain/leap.yaml (top pitched 10 deg nose up). The landing pose is on the platform top
# (x = 0.9 m, surface z = 0.184 m there, trunk 0.29 m above it along the normal), pitch -10 deg.
name: leap_platform
description: stand up, balance, leap onto the 20 cm / 10 deg platform, balance on it
terrain:
  kind: leap
  planes:
    - {point_m: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], mu: 0.8}                      # floor
    - {point_m: [0.982640, 0.0, 0.198481], normal: [-0.173648, 0.0, 0.984808], mu: 0.7}  # platform top
  leg_plane_index: [0, 0, 0, 0]
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5}
  - {name: balance, mode: balance, duration_s: 1.5, body_height_m: 0.29}
  - name: leap
    mode: leap
    duration_s: 1.5
    body_height_m: 0.29
    leap: {position_m: [0.9, 0.0, 0.47], quaternion_wxyz: [0.996195, 0.0, -0.087156, 0.0],
           t_liftoff_s: 0.16, t_land_s: 0.56}
  - {name: land, mode: balance, duration_s: 1.5, body_height_m: 0.29, measure: true}
success:
  no_fall: true
  min_trunk_height_m: 0.3
