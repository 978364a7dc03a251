# Paper motion (5): trot forward at 0.3 m/s on flat ground with the body rolled +30 deg, then -30 deg (each ramped).
# Run: deploy/launch paper_roll30 --lockstep --summary out.json
name: paper_roll30
description: stand up, trot at 0.3 m/s with commanded body roll +30 deg, then -30 deg, then level
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5}
  - {name: balance, mode: balance, duration_s: 1.0, body_height_m: 0.29}
  - {name: trot_in_place, mode: locomotion, gait: trot, duration_s: 1.0, body_height_m: 0.29}
  - {name: walk, mode: locomotion, gait: trot, duration_s: 1.5, ramp_s: 0.5, velocity_body_m_s: [0.3, 0.0, 0.0],
     body_height_m: 0.29}
  # Roll ramped over 0.52 s (20 MPC steps of 0.026 s), as the offline walk_roll30 (docs/results.md).
  - {name: roll_plus_30, mode: locomotion, gait: trot, duration_s: 3.0, ramp_s: 0.52, velocity_body_m_s: [0.3, 0.0, 0.0],
     body_height_m: 0.29, roll_rad: 0.5236, measure: true}
  - {name: roll_minus_30, mode: locomotion, gait: trot, duration_s: 3.0, ramp_s: 0.52, velocity_body_m_s: [0.3, 0.0, 0.0],
     body_height_m: 0.29, roll_rad: -0.5236, measure: true}
  - {name: level, mode: locomotion, gait: trot, duration_s: 1.5, ramp_s: 0.52, velocity_body_m_s: [0.3, 0.0, 0.0],
     body_height_m: 0.29}
  - {name: stop, mode: locomotion, gait: trot, duration_s: 1.0, ramp_s: 0.5, body_height_m: 0.29}
success:
  no_fall: true
  distance_tolerance_fraction: 0.3
