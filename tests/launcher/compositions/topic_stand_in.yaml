# Stand-in for sim_idle without the simulator: a heartbeating 'sim_bridge' fake plus probes
# publishing LowState_ at 200 Hz and GroundTruth_ at 100 Hz. Tests deploy/demo's measurement.
name: topic_stand_in
description: launcher test - fake sim_bridge heartbeat and publishers of low_state/ground truth
stop_grace_s: 2
processes:
  - name: sim_bridge
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, sim_bridge]
    heartbeat_timeout_s: 20
  - name: pub_low_state
    executable: services/probe/tvmpc_probe
    args: [--publish, low_state, --json, '{{"tick": 7}}', --repeat, "1000000", --rate, "200",
           --wait-readers, "0"]
    ready: none
  - name: pub_ground_truth
    executable: services/probe/tvmpc_probe
    args: [--publish, sim/ground_truth, --json, '{{"tick": 9}}', --repeat, "1000000",
           --rate, "100", --wait-readers, "0"]
    ready: none
