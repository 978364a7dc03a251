"""Reading and writing DDS topics from Python through the `tvmpc_probe` executable.

`tvmpc_probe --domain N --robot R --topic T --json` prints one JSON object per sample on one
line; `ProbeStream` runs it as a child process and keeps the samples. `HeartbeatBoard` is a
ProbeStream on the `diagnostics` topic that remembers, per service name, the newest heartbeat and
when it arrived. The executable is `<build>/services/probe/tvmpc_probe` unless TVMPC_PROBE names
another one.
"""

import collections
import json
import os
import subprocess
import threading
import time

from tvmpc_launch import processes

PROBE_RELATIVE_PATH = os.path.join("services", "probe", "tvmpc_probe")


def probe_path(build_dir):
    return os.environ.get("TVMPC_PROBE") or os.path.join(build_dir, PROBE_RELATIVE_PATH)


# tvmpc::msg::Lifecycle values, in wire order (common/dds/messages.hpp).
LIFECYCLE_STATES = ("starting", "inactive", "active", "degraded", "error", "stopping")


def lifecycle_name(sample):
    """The lifecycle state of a Diagnostics_ sample as text (the probe may print the number or
    the name); None if absent."""
    state = sample.get("lifecycle_state")
    if isinstance(state, int) and 0 <= state < len(LIFECYCLE_STATES):
        return LIFECYCLE_STATES[state]
    return state if isinstance(state, str) else None


def heartbeat_service(sample):
    """The service name in a Diagnostics_ sample (None if it has none)."""
    return sample.get("service_name") or sample.get("service")


class ProbeStream:
    """A running `tvmpc_probe` subscription; samples are kept in arrival order (bounded).

    on_sample(sample, arrival_monotonic) runs on the reader thread for every parsed sample.
    Lines that are not JSON objects (probe chatter) go to on_text(kind, line) if given.
    """

    def __init__(self, build_dir, domain, robot, topic, env=None, keep=10000, on_sample=None,
                 on_text=None, extra_args=()):
        self.topic = topic
        self.samples = collections.deque(maxlen=keep)
        self.count = 0
        self._on_sample = on_sample
        self._on_text = on_text
        self._condition = threading.Condition()
        argv = [probe_path(build_dir), "--domain", str(domain), "--robot", robot,
                "--topic", topic, "--json", *extra_args]
        self.child = processes.spawn(argv, env if env is not None else dict(os.environ),
                                     self._on_line)

    def _on_line(self, kind, line):
        sample = None
        if kind == "stdout" and line.startswith("{"):
            try:
                sample = json.loads(line)
            except ValueError:
                sample = None
        if not isinstance(sample, dict):
            if self._on_text is not None and line:
                self._on_text(kind, line)
            return
        now = time.monotonic()
        with self._condition:
            self.samples.append((now, sample))
            self.count += 1
            if self._on_sample is not None:
                self._on_sample(sample, now)
            self._condition.notify_all()

    def wait_for(self, predicate, timeout):
        """The first kept sample for which predicate(sample) is true, waiting up to `timeout`
        seconds for one to arrive; None on timeout."""
        deadline = time.monotonic() + timeout
        with self._condition:
            while True:
                for _, sample in self.samples:
                    if predicate(sample):
                        return sample
                remaining = deadline - time.monotonic()
                if remaining <= 0 or self.child.poll() is not None:
                    return None
                self._condition.wait(min(remaining, 0.2))

    def snapshot(self):
        with self._condition:
            return list(self.samples)

    def running(self):
        return self.child.poll() is None

    def stop(self, grace_s=2.0):
        processes.stop_groups([self.child], grace_s)


class HeartbeatBoard:
    """Newest heartbeat per service name, from a ProbeStream on `diagnostics`."""

    def __init__(self, build_dir, domain, robot, env=None, on_text=None):
        self._lock = threading.Lock()
        self._latest = {}
        self.stream = ProbeStream(build_dir, domain, robot, "diagnostics", env=env, keep=1000,
                                  on_sample=self._record, on_text=on_text)

    def _record(self, sample, arrival):
        name = heartbeat_service(sample)
        if name:
            with self._lock:
                self._latest[name] = (arrival, sample)

    def latest(self, service):
        """(arrival_monotonic, sample) of the newest heartbeat of `service`, or None."""
        with self._lock:
            return self._latest.get(service)

    def stop(self):
        self.stream.stop()


def publish(build_dir, domain, robot, topic, sample, env=None, timeout=10.0):
    """Writes one sample with `tvmpc_probe --publish`; returns the probe's CompletedProcess."""
    argv = [probe_path(build_dir), "--domain", str(domain), "--robot", robot,
            "--publish", topic, "--json", json.dumps(sample)]
    return subprocess.run(argv, env=env, capture_output=True, text=True, timeout=timeout,
                          check=False)
