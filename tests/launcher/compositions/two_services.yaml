# Two fake services that publish real Diagnostics_ heartbeats (through tvmpc_probe --publish);
# beta forks a helper process that the teardown must also stop.
name: two_services
description: launcher test - two heartbeating fake services, the second after the first
stop_grace_s: 3
processes:
  - name: alpha
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, alpha]
    heartbeat_timeout_s: 20
  - name: beta
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, beta, --helper]
    after: alpha
    heartbeat_timeout_s: 20
