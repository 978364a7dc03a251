# Paper motion (3): leap from the floor onto a platform 0.2 m higher tilted 20 deg (configs/terrain/leap_platform.yaml),
# landing aligned with it (heuristic 33-38; the planner restarts its iteration at the trigger). Target = the plane
# point (0.5, 0, 0.2) + 0.29 m along its normal; orientation pitched -20 deg (nose up). Needs the long-horizon planner
# config (configs/mpc_planner_leap.yaml, N = 24: the landing is inside the horizon at the trigger).
# Run: deploy/launch paper_leap --lockstep --summary out.json
name: paper_leap
description: stand up, leap 0.4 m forward onto a 20 deg tilted platform 0.2 m higher, balance there
terrain:
  kind: leap
  planes:
    - {point_m: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], mu: 0.6}
    - {point_m: [0.5, 0.0, 0.2], normal: [-0.34202, 0.0, 0.93969], mu: 0.6}
  leg_plane_index: [0, 0, 0, 0]
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5}
  - {name: balance, mode: balance, duration_s: 1.0, body_height_m: 0.29}
  - name: leap
    mode: leap
    duration_s: 1.5
    measure: true
    leap: {position_m: [0.4008, 0.0, 0.4725], quaternion_wxyz: [0.98481, 0.0, -0.17365, 0.0],
           t_liftoff_s: 0.156, t_land_s: 0.52}
  - {name: balance_on_platform, mode: balance, duration_s: 2.0, body_height_m: 0.29, terrain_mode: known_plane}
success:
  no_fall: true
