# Simulator bridge (sim_bridge/, docs/simulator.md lists every key). Paths are relative to this file.
urdf_file: robot/mini_cheetah.urdf
terrain_file: terrain/flat.yaml
gravity_m_s2: 9.81
noise_seed: 1

time:
  mode: realtime               # realtime | lockstep (--lockstep / --realtime override)
  tick_s: 0.002                # 0.002 (500 Hz) or 0.001 (1 kHz)
  lockstep_timeout_s: 5.0      # wall time to wait for the low_cmd of a tick
  on_lockstep_timeout: exit    # exit (non-zero status) | damping (keep running, motors damped)

integrator:
  method: semi_explicit_euler  # cpodes | runge_kutta_merson | runge_kutta_3 | runge_kutta_2 | explicit_euler |
                               # semi_explicit_euler | semi_explicit_euler2 | verlet (docs/simulator.md, Integrators)
  fixed_step_s: 2.0e-4        # > 0: fixed step, a whole number per tick (10 per 2 ms tick); 0 = error-controlled
  implicit_contact_damping: true  # fixed step: the contact damping is integrated implicitly (docs/simulator.md)
  accuracy: 3.0e-3             # error-controlled methods only (CPodes relTol, absTol 0.1x)
  max_step_s: 0.0              # 0 = only bounded by the tick
  initial_step_s: 0.0          # first step after a restart; 0 = integrator's own guess
  restart_on_command: false    # true: restart CPodes at every command change (~2.7x slower, see docs)

motor:
  torque_limit_nm: [17.0, 17.0, 26.0]    # ab/ad, hip, knee (interface-board caps)
  max_speed_rad_s: [40.0, 40.0, 25.7]    # back-EMF: available torque drops linearly to 0 here
  kp_max_nm_rad: 500.0
  kd_max_nm_s_rad: 50.0
  tau_ff_max_nm: 100.0
  damping_kd_nm_s_rad: 1.0     # damping mode (no command / stale command / mode 0)
  command_timeout_s: 0.1       # sim time after the last accepted low_cmd before damping mode
  command_blend_s: 0.0         # a new command takes effect linearly over this time (driver current loop)
  coulomb_velocity_scale_rad_s: 0.1   # tanh smoothing of the URDF dry friction

rotors:                        # motor rotors geared to the joints: reflected inertia gr^2 * I_spin
  enabled: false               # true = more faithful, ~10x slower (12 gear constraints), see docs/simulator.md
  gear_ratio: [6.0, 6.0, 9.33] # ab/ad, hip, knee
  spin_inertia_kg_m2: 6.3e-5
  transverse_inertia_kg_m2: 3.3e-5

contact:
  stiffness_n_per_m1_5: 1.0e6          # Hunt-Crossley k: ~0.8 mm per foot when standing
  dissipation_s_per_m: 2.0             # Hunt-Crossley c
  tangential_stiffness_n_per_m: 2.0e4  # bristle spring (stiction)
  tangential_damping_n_s_per_m: 20.0
  slip_velocity_m_s: 0.01              # regularised Coulomb before a touchdown is anchored
  knee_radius_m: 0.02
  box_corner_radius_m: 0.01

imu:
  rpy_in_trunk_rad: [0.0, 0.0, 0.0]
  position_in_trunk_m: [0.0, 0.0, 0.0]
  gyro_noise_std_rad_s: 0.002
  gyro_bias_rad_s: [0.0, 0.0, 0.0]
  accel_noise_std_m_s2: 0.02
  accel_bias_m_s2: [0.0, 0.0, 0.0]
  orientation_noise_std_rad: 0.001

encoders:
  q_noise_std_rad: 0.0002
  dq_noise_std_rad_s: 0.005

initial:
  pose: folded                 # folded (lying on the ground) | standing
  position_xy_m: [0.0, 0.0]
  yaw_rad: 0.0
  standing_q_rad: [0.0, -0.8, 1.6]
  folded_q_rad: [0.0, -1.4, 2.7]
  clearance_m: 0.0
  align_to_terrain: true
