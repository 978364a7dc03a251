# Paper motion (docs/results.md): leap onto a platform 0.15 m higher tilted 15 deg (planner horizon 32, WBC
# configs/wbc_leap.yaml: joint-space leg motion in flight).
# Simulator on configs/terrain/leap_platform.yaml + estimator + TV-MPC planner + WBC + commander playing
# configs/scenarios/paper_leap.yaml [+ recorder]. Same stack as sim_trot.yaml otherwise.
#   deploy/launch paper_leap --lockstep --summary out/paper_leap.json
name: paper_leap
description: leap onto a platform 0.15 m higher tilted 15 deg (planner horizon 32, WBC leap flight)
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
    args: [--terrain, "{repo}/configs/terrain/leap_platform.yaml"]
    lockstep_args: [--lockstep]
  - name: state_estimator
    executable: services/state_estimator/tvmpc_state_estimator
    config: configs/state_estimator_slope.yaml
    lockstep_args: [--lockstep]
    after: sim_bridge
  - name: mpc_planner
    executable: services/mpc_planner/tvmpc_mpc_planner
    config: configs/mpc_planner_leap.yaml
    lockstep_args: [--lockstep]
    after: state_estimator
  - name: wbc
    executable: services/wbc/tvmpc_wbc_service
    config: configs/wbc_leap.yaml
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
    args: [--scenario, "{repo}/configs/scenarios/paper_leap.yaml"]
    lockstep_args: [--lockstep]
    after: [wbc, mpc_planner, state_estimator, sim_bridge]
    scenario_arg: --scenario
    summary_arg: --summary
    terminal: true
