# Paper motion (1): trot up, across and down a 25 deg slope (configs/terrain/slope25.yaml, mu 0.6) with the body
# aligned to the plane (heuristic 31) and friction pyramids rotated into the plane (planner and WBC).
# Run: deploy/launch paper_slope25 --lockstep --summary out.json
name: paper_slope25
description: stand up on a 25 deg slope, trot up, across and down it at 0.3 m/s, body aligned to the plane
terrain:
  kind: slope
  planes:
    - {point_m: [0.0, 0.0, 0.0], normal: [-0.42262, 0.0, 0.90631], mu: 0.6}
  leg_plane_index: [0, 0, 0, 0]
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5, terrain_mode: known_plane}
  # Balance with the trunk aligned to the plane (-25 deg pitch), given as a world pitch with terrain_mode flat:
  # the WBC's balance target takes HighCmd_ roll/pitch as world angles (a level target would pitch the trunk
  # 25 deg back and tip it over the hind feet: measured fall at 3.6 s), the planner adds them to its plane
  # alignment only in the plane modes. Both then hold the same pose.
  - {name: balance, mode: balance, duration_s: 1.5, body_height_m: 0.29, pitch_rad: -0.4363}
  - {name: trot_in_place, mode: locomotion, gait: trot, duration_s: 1.0, body_height_m: 0.29,
     terrain_mode: known_plane}
  - {name: up, mode: locomotion, gait: trot, duration_s: 3.0, ramp_s: 0.5, velocity_body_m_s: [0.3, 0.0, 0.0],
     body_height_m: 0.29, terrain_mode: known_plane, measure: true}
  - {name: across, mode: locomotion, gait: trot, duration_s: 3.0, ramp_s: 0.5, velocity_body_m_s: [0.0, 0.3, 0.0],
     body_height_m: 0.29, terrain_mode: known_plane, measure: true}
  - {name: down, mode: locomotion, gait: trot, duration_s: 3.0, ramp_s: 0.5, velocity_body_m_s: [-0.3, 0.0, 0.0],
     body_height_m: 0.29, terrain_mode: known_plane, measure: true}
  - {name: stop, mode: locomotion, gait: trot, duration_s: 1.0, ramp_s: 0.5, body_height_m: 0.29,
     terrain_mode: known_plane}
# The net displacement (distance criterion) cancels between up and down, so the speed in every direction is judged by
# the body-frame velocity RMS against the command, and the orientation by its RMS against the plane-aligned pose.
success:
  no_fall: true
  max_rms_velocity_error_m_s: 0.12
  max_rms_orientation_error_rad: 0.08
