# 'fading' stops heartbeating 2 s after start while staying alive: with liveness_timeout_s the
# launcher stops it, restarts it once, and stops everything when it fades again.
name: liveness
description: launcher test - lost heartbeats with a restart policy
stop_grace_s: 2
processes:
  - name: steady
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, steady]
    heartbeat_timeout_s: 20
  - name: fading
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, fading, --heartbeat-for, "2"]
    heartbeat_timeout_s: 20
    liveness_timeout_s: 2
    restart: on-failure:1
