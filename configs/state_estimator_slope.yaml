# State estimator on sloped or stepped ground (deploy/compositions/sim_slope.yaml): configs/state_estimator.yaml
# with kalman.use_foot_height: false (stance feet are not at a fixed height there; tests/e2e/test_configs.py checks it).
robot_model:
  urdf_file: robot/mini_cheetah.urdf
  rotor_armature: none         # kinematics only here; none | mini_cheetah
tick_s: 0.002                  # nominal low_state period, used when stamps do not advance
imu:
  mount_rpy_rad: [0.0, 0.0, 0.0]   # IMU frame -> trunk frame (roll, pitch, yaw; ZYX)
  remove_initial_yaw: false        # true: the first sample's yaw becomes 0
kalman:                        # multipliers of MIT's base noise matrices (docs/estimation.md)
  process_noise_position: 0.02
  process_noise_velocity: 0.02
  process_noise_foot: 0.002
  sensor_noise_foot_position: 0.001
  sensor_noise_foot_velocity: 0.1
  sensor_noise_foot_height: 0.001
  high_suspect_number: 100.0   # noise scale of an untrusted (swing) leg: 1 + (1 - trust) * this
  use_foot_height: false       # slopes: the feet are not at ground_height_m
  ground_height_m: 0.0
  initial_position_variance: 1.0e-4
  initial_velocity_variance: 1.0e-4
  initial_foot_variance: 1.0e-4
contact:
  ramp_fraction: 0.2           # trust ramps over the first/last 20 % of stance
  plan_timeout_s: 0.2          # no plan this recent -> all four legs believed in stance
  stance_trust_threshold: 0.5  # trust above which a foot feeds the terrain plane fit
plane_fit:
  points_per_leg: 3
  min_spacing_m: 0.03
  residual_scale_m: 0.01
  spread_scale_m: 0.05
stale_timeout_s: 0.05          # wall time without low_state before BodyState_ says stale_input
