# Planner for deploy/compositions/paper_slope25.yaml: configs/mpc_planner.yaml with three keys changed for the 25 deg
# slope, where the trot has a 0.13 friction margin (tests/e2e/test_paper.py PaperConfigs checks that these are the only
# differences; measured in docs/results.md "Simbody runs"):
#   max_position_error_m 0.1      the walking reference remembers where the command should have taken the robot
#   tv_mpc.weights.velocity 20    horizontal velocity weight (1 by default): less position-driven pushing
#   tv_mpc.reference_blend 0.6    the heuristic enters every step of the reference, not only the tail
# Planner service (services/mpc_planner, tvmpc_mpc_planner). Every key is described in docs/gait.md; units are in
# the key names. The robot name (topic prefix) comes from --robot, as for every service.
planner: tv_mpc              # tv_mpc (the paper's time-varying MPC) | convex_mpc (MIT's baseline [16])
control_rate_hz: 500.0       # body_state tick rate
mpc_period_ticks: 13         # one plan every 13 ticks: dt_MPC = 13 / 500 = 0.026 s
horizon: 10                  # N steps of dt_MPC (0.26 s)
friction_mu: 0.4             # used where the terrain gives no μ
fz_max_n: 120.0
default_body_height_m: 0.29
late_solve_ms: 26.0          # slower solves publish the shifted previous plan, flagged degraded
terrain_source: known        # known (Terrain_ topic) | estimated (BodyState_ plane estimate)
flat_ground_height_m: 0.0    # ground before any Terrain_ arrives
min_plane_quality: 0.5
initial_gait: stand
leap_landing_stance_s: 0.3
max_position_error_m: 0.1     # 0 (unset) in mpc_planner.yaml

footstep:                    # MIT's heuristic (docs/gait.md)
  lateral_offset_m: 0.065
  velocity_feedback_gain_s: 0.03
  max_correction_m: 0.3
  hip_offsets_body_m: [0.19, -0.049, 0.0,  0.19, 0.049, 0.0,  -0.19, -0.049, 0.0,  -0.19, 0.049, 0.0]

tv_mpc:                      # common/mpc (docs/mpc.md); horizon, dt, μ and f_z,max come from above
  mass_kg: 9.0
  inertia_body_kg_m2: [0.07, 0.26, 0.242]
  weights: {velocity: [20.0, 20.0, 1.0]}
  reference_blend: 0.6

convex_mpc:                  # baseline; uses tv_mpc's lumped body
  state_weights: [0.25, 0.25, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1]
  force_weight: 4.0e-5
  qp_max_iterations: 500
