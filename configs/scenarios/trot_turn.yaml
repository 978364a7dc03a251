# Trot in place turning at 1 rad/s for 6 s (tests/e2e): heading change within 15 % of commanded.
name: trot_turn
description: stand up, trot turning in place at 1 rad/s for 6 s, stop
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5}
  - {name: balance, mode: balance, duration_s: 1.0, body_height_m: 0.29}
  - {name: trot_in_place, mode: locomotion, gait: trot, duration_s: 1.0, body_height_m: 0.29}
  - {name: turn, mode: locomotion, gait: trot, duration_s: 6.0, ramp_s: 0.5, yaw_rate_rad_s: 1.0,
     body_height_m: 0.29, measure: true}
  - {name: stop, mode: locomotion, gait: trot, duration_s: 1.0, ramp_s: 0.5, body_height_m: 0.29}
success:
  no_fall: true
  heading_tolerance_fraction: 0.15
