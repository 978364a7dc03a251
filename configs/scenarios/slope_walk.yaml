# Paper scenario (Fig. 7 of the TV-MPC paper, walking on a slope with the body aligned to it):
# the 15 deg slope of configs/terrain/slope_15deg.yaml (descends along +x), known to the planner
# through Terrain_, body aligned to the plane; trot downhill at 0.3 m/s, then turn across it.
name: slope_walk
description: 15 deg slope, body aligned to the plane; trot downhill 0.3 m/s, then turn
terrain:
  kind: slope
  planes:
    - {point_m: [0.0, 0.0, 0.0], normal: [0.258819, 0.0, 0.965926], mu: 0.8}   # rpy (0, 15 deg, 0)
  leg_plane_index: [0, 0, 0, 0]
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5, terrain_mode: known_plane}
  - {name: balance, mode: balance, duration_s: 1.5, body_height_m: 0.29, terrain_mode: known_plane}
  - {name: trot_in_place, mode: locomotion, gait: trot, duration_s: 1.0, body_height_m: 0.29,
     terrain_mode: known_plane}
  - {name: downhill, mode: locomotion, gait: trot, duration_s: 4.0, ramp_s: 1.0, velocity_body_m_s: [0.3, 0, 0],
     body_height_m: 0.29, terrain_mode: known_plane, measure: true}
  - {name: turn, mode: locomotion, gait: trot, duration_s: 3.0, ramp_s: 0.5, yaw_rate_rad_s: 0.5,
     body_height_m: 0.29, terrain_mode: known_plane, measure: true}
  - {name: stop, mode: locomotion, gait: trot, duration_s: 1.0, ramp_s: 0.5, body_height_m: 0.29,
     terrain_mode: known_plane}
success:
  no_fall: true
  min_trunk_height_m: 0.18
