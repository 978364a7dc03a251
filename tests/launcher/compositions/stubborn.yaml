# A heartbeating service that ignores SIGTERM (teardown must SIGKILL it after stop_grace_s), a
# second one with a helper process, and a non-heartbeat process.
name: stubborn
description: launcher test - teardown of a SIGTERM-ignoring process and of process groups
stop_grace_s: 1.5
processes:
  - name: stubborn
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, stubborn, --ignore-sigterm]
    heartbeat_timeout_s: 20
  - name: worker
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, worker, --helper]
    heartbeat_timeout_s: 20
  - name: sleeper
    executable: /bin/sleep
    args: ["600"]
    common_args: false
    ready: none
