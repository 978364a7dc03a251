# Paper motion (4): trot turning in place at 3 rad/s, then a fast roll oscillation in stance (+-15 deg square wave,
# 0.3 s per half period), on flat ground. Run: deploy/launch paper_fast_turn --lockstep --summary out.json
name: paper_fast_turn
description: stand up, trot turning in place at 3 rad/s for 4 s, stop, then roll the body +-15 deg every 0.3 s
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5}
  - {name: balance, mode: balance, duration_s: 1.0, body_height_m: 0.29}
  - {name: trot_in_place, mode: locomotion, gait: trot, duration_s: 1.0, body_height_m: 0.29}
  - {name: turn, mode: locomotion, gait: trot, duration_s: 4.0, ramp_s: 1.0, yaw_rate_rad_s: 3.0,
     body_height_m: 0.29, measure: true}
  - {name: stop, mode: locomotion, gait: trot, duration_s: 1.5, ramp_s: 1.0, body_height_m: 0.29}
  - {name: settle, mode: balance, duration_s: 1.0, body_height_m: 0.29}
  - {name: roll_left_1, mode: balance, duration_s: 0.3, body_height_m: 0.29, roll_rad: 0.2618}
  - {name: roll_right_1, mode: balance, duration_s: 0.3, body_height_m: 0.29, roll_rad: -0.2618}
  - {name: roll_left_2, mode: balance, duration_s: 0.3, body_height_m: 0.29, roll_rad: 0.2618}
  - {name: roll_right_2, mode: balance, duration_s: 0.3, body_height_m: 0.29, roll_rad: -0.2618}
  - {name: roll_left_3, mode: balance, duration_s: 0.3, body_height_m: 0.29, roll_rad: 0.2618}
  - {name: roll_right_3, mode: balance, duration_s: 0.3, body_height_m: 0.29, roll_rad: -0.2618}
  - {name: level, mode: balance, duration_s: 1.0, body_height_m: 0.29}
success:
  no_fall: true
  heading_tolerance_fraction: 0.2
