# Paper motion (docs/results.md): trot up, across and down a 20 deg slope (mu 0.6), body aligned to the plane.
# Simulator on configs/terrain/slope20.yaml + estimator + TV-MPC planner + WBC + commander playing
# configs/scenarios/paper_slope20.yaml [+ recorder]. Same stack as sim_trot.yaml otherwise.
#   deploy/launch paper_slope20 --lockstep --summary out/paper_slope20.json
name: paper_slope20
description: trot up, across and down a 20 deg slope (mu 0.6), body aligned to the plane
robot: mc
dds_profile: configs/dds/loopback.xml
domain: auto
time_mode: realtime
stop_grace_s: 5
heartbeat_timeout_s: 30
processes:
  - name: sim_bridge
    executable: sim_bridge/tvmpc_sim_bridge
    config: configs/sim_bridge.yaml
    set: {initial.yaw_rad: 0.785398}   # 45 deg: facing up the slope, which rises towards the diagonal
    args: [--terrain, "{repo}/configs/terrain/slope20.yaml"]
    lockstep_args: [--lockstep]
  - name: state_estimator
    executable: services/state_estimator/tvmpc_state_estimator
    config: configs/state_estimator_slope.yaml
    lockstep_args: [--lockstep]
    after: sim_bridge
  - name: mpc_planner
    executable: services/mpc_planner/tvmpc_mpc_planner
    config: configs/mpc_planner.yaml
    lockstep_args: [--lockstep]
    after: state_estimator
  - name: wbc
    executable: services/wbc/tvmpc_wbc_service
    config: configs/wbc_terrain.yaml
    lockstep_args: [--lockstep]
    after: [state_estimator, mpc_planner]
  - name: recorder
    executable: services/recorder/tvmpc_recorder
    record_arg: --output
    after: sim_bridge
    required: false
  - name: commander
    executable: services/commander/tvmpc_commander
    config: configs/commander.yaml
    args: [--scenario, "{repo}/configs/scenarios/paper_slope20.yaml"]
    lockstep_args: [--lockstep]
    after: [wbc, mpc_planner, state_estimator, sim_bridge]
    scenario_arg: --scenario
    summary_arg: --summary
    terminal: true
