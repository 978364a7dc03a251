# The whole stack on the Simbody simulator: bridge, estimator, planner (TV-MPC), WBC, commander
# playing a scenario (default configs/scenarios/walk_demo.yaml: stand up, balance, trot 0.5 m/s,
# turn, stop, lie down), recorder with --record. The commander ends the run (terminal) and writes
# the summary (--summary). hw_trot.yaml is the same with the hardware bridge and real time.
#   deploy/launch sim_trot --lockstep --summary out/run.json --record out/run.jsonl
name: sim_trot
description: simulator + estimator + TV-MPC planner + WBC + commander (walk_demo scenario) [+ recorder]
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
    lockstep_args: [--lockstep]
  - name: state_estimator
    executable: services/state_estimator/tvmpc_state_estimator
    config: configs/state_estimator.yaml
    lockstep_args: [--lockstep]
    after: sim_bridge
  - name: mpc_planner
    executable: services/mpc_planner/tvmpc_mpc_planner
    config: configs/mpc_planner.yaml
    lockstep_args: [--lockstep]
    after: state_estimator
  - name: wbc
    executable: services/wbc/tvmpc_wbc_service
    config: configs/wbc_with_planner.yaml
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
    args: [--scenario, "{repo}/configs/scenarios/walk_demo.yaml"]
    lockstep_args: [--lockstep]
    after: [wbc, mpc_planner, state_estimator, sim_bridge]
    scenario_arg: --scenario
    summary_arg: --summary
    terminal: true
