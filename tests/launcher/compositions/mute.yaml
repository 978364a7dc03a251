# 'mute' starts but never sends a heartbeat: the launcher must fail naming it.
name: mute
description: launcher test - a process that never comes up
stop_grace_s: 2
processes:
  - name: talker
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, talker]
    heartbeat_timeout_s: 20
  - name: mute
    executable: "{repo}/tests/launcher/fakes/fake_service.py"
    args: [--name, mute, --silent, --helper]
    heartbeat_timeout_s: 4
