# Planner for the leap (configs/scenarios/paper_leap.yaml): configs/mpc_planner.yaml with a 32-step horizon and
# fz_max_n 90 (docs/results.md).
# Every key is described in docs/gait.md; units are in the key names.
planner: tv_mpc              # tv_mpc (the paper's time-varying MPC) | convex_mpc (MIT's baseline [16])
control_rate_hz: 500.0       # body_state tick rate
mpc_period_ticks: 13         # one plan every 13 ticks: dt_MPC = 13 / 500 = 0.026 s
horizon: 32                  # N = 32 (0.83 s): the landing is inside the horizon at the leap trigger
friction_mu: 0.4             # used where the terrain gives no μ
fz_max_n: 90.0               # 120 pushed at the bound in the last step, where the front knees' torque-speed limit cut
                             # their force by half and the trunk left at +2 rad/s nose-down (docs/results.md)
default_body_height_m: 0.29
late_solve_ms: 26.0          # slower solves publish the shifted previous plan, flagged degraded (N = 32 solves in < 1 ms, docs/mpc.md)
                             # solves take up to 40 ms idle and 160 ms under load here, and in lockstep a degraded
                             # plan during the push-off changed the leap (flight pitch 0.34 rad, fall; docs/results.md)
terrain_source: known        # known (Terrain_ topic) | estimated (BodyState_ plane estimate)
flat_ground_height_m: 0.0    # ground before any Terrain_ arrives
min_plane_quality: 0.5
initial_gait: stand
leap_landing_stance_s: 0.3

footstep:                    # MIT's heuristic (docs/gait.md)
  lateral_offset_m: 0.065
  velocity_feedback_gain_s: 0.03
  max_correction_m: 0.3
  hip_offsets_body_m: [0.19, -0.049, 0.0,  0.19, 0.049, 0.0,  -0.19, -0.049, 0.0,  -0.19, 0.049, 0.0]

tv_mpc:                      # common/mpc (docs/mpc.md); horizon, dt, μ and f_z,max come from above
  mass_kg: 9.0
  inertia_body_kg_m2: [0.07, 0.26, 0.242]

convex_mpc:                  # baseline; uses tv_mpc's lumped body
  state_weights: [0.25, 0.25, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1]
  force_weight: 4.0e-5
  qp_max_iterations: 500
