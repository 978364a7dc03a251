# Stand up from lying and balance for 5 s (tests/e2e: trunk height and orientation within tolerance).
name: stand_balance
description: stand up, then balance 5 s at 0.29 m
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5}
  - {name: settle, mode: balance, duration_s: 1.0, body_height_m: 0.29}
  - {name: balance, mode: balance, duration_s: 5.0, body_height_m: 0.29, measure: true}
success:
  no_fall: true
  trunk_height_m: 0.29
  trunk_height_tolerance_m: 0.03
  max_tilt_rad: 0.05
  max_rms_orientation_error_rad: 0.03
  max_rms_velocity_error_m_s: 0.05
