# Pronk in place for 5 s without falling (tests/e2e).
name: pronk_in_place
description: stand up, pronk in place for 5 s
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5}
  - {name: balance, mode: balance, duration_s: 1.0, body_height_m: 0.29}
  - {name: pronk, mode: locomotion, gait: pronk, duration_s: 5.0, body_height_m: 0.29, measure: true}
  - {name: settle, mode: balance, duration_s: 1.0, body_height_m: 0.29}
success:
  no_fall: true
  min_trunk_height_m: 0.15
