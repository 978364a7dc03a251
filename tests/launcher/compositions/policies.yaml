# Restart and terminal policies: 'flaky' fails twice and is restarted once, a non-required
# 'optional' exits early, and 'finisher' ends the run with its exit code.
name: policies
description: launcher test - restart, required and terminal policies
stop_grace_s: 2
processes:
  - name: flaky
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, flaky, --exit-after, "1.5", --exit-code, "3"]
    restart: on-failure:1
    required: false
    heartbeat_timeout_s: 20
  - name: optional
    executable: /bin/sh
    args: ["-c", "exit 4"]
    common_args: false
    ready: none
    required: false
  - name: finisher
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, finisher, --exit-after, "6", --exit-code, "5"]
    terminal: true
    after: flaky
