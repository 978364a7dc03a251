# --record / --scenario / --summary pass-throughs: 'recorder' (record_arg) runs only with
# --record; 'commander' receives the scenario and writes the summary, and ends the run.
name: pass_through
description: launcher test - recorder, scenario and summary arguments
stop_grace_s: 2
processes:
  - name: sim
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, sim]
    heartbeat_timeout_s: 20
  - name: recorder
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, recorder]
    record_arg: --output
    required: false
    heartbeat_timeout_s: 20
  - name: commander
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, commander, --exit-after, "2"]
    after: sim
    scenario_arg: --scenario
    summary_arg: --summary
    terminal: true
    heartbeat_timeout_s: 20
