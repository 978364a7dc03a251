# sim_trot.yaml on the robot: the hardware bridge (SPIne boards + IMU, configs/hw_bridge.yaml)
# replaces the simulator bridge and the run is real time (no lockstep on hardware). The commander
# takes its clock and metrics from body_state (configs/commander_hw.yaml: no ground truth here).
# Everything else is the sim_trot stack. docs/hardware.md: bring-up before the first run.
#   deploy/launch hw_trot --scenario configs/scenarios/stand_balance.yaml --record out/hw.jsonl
name: hw_trot
description: hardware bridge + estimator + TV-MPC planner + WBC + commander (real time) [+ recorder]
robot: mc
dds_profile: configs/dds/loopback.xml
domain: auto
time_mode: realtime
stop_grace_s: 5
heartbeat_timeout_s: 30
processes:
  - name: hw_bridge
    executable: services/hw_bridge/tvmpc_hw_bridge
    config: configs/hw_bridge.yaml
  - name: state_estimator
    executable: services/state_estimator/tvmpc_state_estimator
    config: configs/state_estimator.yaml
    after: hw_bridge
  - name: mpc_planner
    executable: services/mpc_planner/tvmpc_mpc_planner
    config: configs/mpc_planner.yaml
    after: state_estimator
  - name: wbc
    executable: services/wbc/tvmpc_wbc_service
    config: configs/wbc_with_planner.yaml
    after: [state_estimator, mpc_planner]
  - name: recorder
    executable: services/recorder/tvmpc_recorder
    record_arg: --output
    after: hw_bridge
    required: false
  - name: commander
    executable: services/commander/tvmpc_commander
    config: configs/commander_hw.yaml
    args: [--scenario, "{repo}/configs/scenarios/walk_demo.yaml"]
    after: [wbc, mpc_planner, state_estimator, hw_bridge]
    scenario_arg: --scenario
    summary_arg: --summary
    terminal: true
