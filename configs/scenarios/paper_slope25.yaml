# Paper motion (1): trot up, across and down a 25 deg slope (configs/terrain/slope25.yaml, mu 0.6) with the body
# aligned to the plane (heuristic 31) and friction pyramids rotated into the plane (planner and WBC). The slope rises
# towards the world diagonal (1, 1); the robot starts facing up it (deploy/compositions/paper_slope25.yaml sets the simulator's initial.yaw_rad to 45 deg), then
# trots up, across (to its left) and down.
# Run: deploy/launch paper_slope25 --lockstep --summary out.json
name: paper_slope25
description: stand up on a 25 deg slope, trot up, across and down it at 0.3 m/s, body aligned to the plane
# mu published: the terrain file's (0.6); the controllers' friction pyramid keeps its own margin
# (common/math/friction_pyramid.hpp). deploy/launch refuses to start if plane or mu disagree with the terrain file.
terrain:
  kind: slope
  planes:
    - {point_m: [0.0, 0.0, 0.0], normal: [-0.298836, -0.298836, 0.906308], mu: 0.6}
  leg_plane_index: [0, 0, 0, 0]
# Body height 0.20 m along the normal (measured with the same files otherwise: 0.29 m fell at 5.5 s, 0.25 m at 14.9 s,
# 0.22 m and 0.20 m completed, velocity RMS 0.144 and 0.129 m/s): a lower trunk needs smaller tipping moments from the
# two stance feet of the trot, whose friction is nearly used up (tan 25 deg = 0.47 of mu 0.6).
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
# Recovery stand: the legs fold under the trunk first, while it still rests on the slope, then extend with the hips
# turned by the trunk pitch (WBC stand_up.legs_along_gravity), so that the CoM ends over the feet. The plain stand-up
# pulled the splayed, loaded feet inwards at the friction limit and the trunk slid downhill and tipped over its rear
# feet (fall at the end of the stand-up in most runs).
  - {name: stand_up, mode: recovery_stand, duration_s: 3.5, terrain_mode: known_plane}
  # Balance with the trunk aligned to the plane, given as world pitch (facing uphill) with terrain_mode flat: the
  # WBC's balance target takes HighCmd_ roll/pitch as world angles (a level target tipped the trunk over the downhill
  # feet: measured fall at 3.6 s), the planner adds them to its plane alignment only in the plane modes. Both then
  # hold the same pose.
  - {name: balance, mode: balance, duration_s: 1.5, body_height_m: 0.20, pitch_rad: -0.4363}
  - {name: trot_in_place, mode: locomotion, gait: trot, duration_s: 1.0, body_height_m: 0.20,
     terrain_mode: known_plane}
  - {name: up, mode: locomotion, gait: trot, duration_s: 3.0, ramp_s: 0.5, velocity_body_m_s: [0.3, 0.0, 0.0],
     body_height_m: 0.20, terrain_mode: known_plane, measure: true}
  - {name: across, mode: locomotion, gait: trot, duration_s: 3.0, ramp_s: 0.5, velocity_body_m_s: [0.0, 0.3, 0.0],
     body_height_m: 0.20, terrain_mode: known_plane, measure: true}
  - {name: down, mode: locomotion, gait: trot, duration_s: 3.0, ramp_s: 0.5, velocity_body_m_s: [-0.3, 0.0, 0.0],
     body_height_m: 0.20, terrain_mode: known_plane, measure: true}
  - {name: stop, mode: locomotion, gait: trot, duration_s: 1.0, ramp_s: 0.5, body_height_m: 0.20,
     terrain_mode: known_plane}
# The net displacement (distance criterion) cancels between up and down, so the speed in every direction is judged by
# the body-frame velocity RMS against the command, and the orientation by its RMS against the plane-aligned pose.
success:
  no_fall: true
  max_rms_velocity_error_m_s: 0.12
  max_rms_orientation_error_rad: 0.08
