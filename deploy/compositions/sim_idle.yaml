# The Simbody simulator bridge alone, idle (no controller sends low_cmd), plus probes that show
# what it publishes. Used by deploy/demo and by the sim_idle integration test.
name: sim_idle
description: simulator bridge alone (idle), with probes on low_state and sim/ground_truth
robot: mc
dds_profile: configs/dds/loopback.xml
domain: auto
time_mode: realtime
stop_grace_s: 5
processes:
  - name: sim_bridge
    executable: sim_bridge/tvmpc_sim_bridge
    config: configs/sim_bridge.yaml
    ready: heartbeat
    service: sim_bridge
    heartbeat_timeout_s: 30
    liveness_timeout_s: 10
    restart: never
    required: true
  - name: probe_low_state
    executable: services/probe/tvmpc_probe
    args: [--topic, low_state, --json, --count, "3", --timeout, "20"]
    after: sim_bridge
    ready: none
    required: false
  - name: probe_ground_truth
    executable: services/probe/tvmpc_probe
    args: [--topic, sim/ground_truth, --json, --count, "3", --timeout, "20"]
    after: sim_bridge
    ready: none
    required: false
