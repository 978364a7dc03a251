"""A composition run driven from Python: `deploy/launch` on a leased DDS domain, topics read
with `tvmpc_probe`, and a teardown that always happens. Used by the test harness
(`tests/harness`) and by `deploy/demo`.

    with Session("sim_idle", seed="demo", args=["--duration", "10"]) as run:
        run.wait_ready(timeout=30)
        state = run.subscribe("low_state")
        sample = state.wait_for(lambda s: s["tick"] > 100, timeout=10)

`default_build_dir()` is $TVMPC_BUILD_DIR or <repo>/build. The domain is leased from
`tvmpc_launch.domains` (a lock file per domain), starting from a hash of `seed`, so two sessions
running at the same time never share one. Teardown happens on `__exit__`, at interpreter exit
(atexit) and on SIGTERM/SIGHUP to this process; the launcher also dies with this process
(PR_SET_PDEATHSIG), and its children die with it.
"""

import atexit
import os
import re
import signal
import subprocess
import sys
import threading
import time

from tvmpc_launch import composition as comp
from tvmpc_launch import domains, probe, processes

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))

LAUNCH = os.path.join(REPO, "deploy", "launch")
_STARTED = re.compile(r"^\[launch\] started (\S+) \(pid (\d+)\)")
_ALL_UP = re.compile(r"^\[launch\] all \d+ processes up")
_live = set()
_handlers_installed = False


def default_build_dir():
    return os.path.abspath(os.environ.get("TVMPC_BUILD_DIR") or os.path.join(REPO, "build"))


def wait_for(predicate, timeout, interval=0.05):
    """Polls predicate() until it returns something truthy (returned) or `timeout` seconds pass
    (returns the last falsy value)."""
    deadline = time.monotonic() + timeout
    while True:
        value = predicate()
        if value or time.monotonic() >= deadline:
            return value
        time.sleep(interval)


def _teardown_all():
    for run in list(_live):
        run.close()


def _on_fatal_signal(number, _frame):
    _teardown_all()
    signal.signal(number, signal.SIG_DFL)
    os.kill(os.getpid(), number)


def _install_handlers():
    global _handlers_installed
    if _handlers_installed:
        return
    _handlers_installed = True
    atexit.register(_teardown_all)
    for number in (signal.SIGTERM, signal.SIGHUP):
        if signal.getsignal(number) in (signal.SIG_DFL, None):
            signal.signal(number, _on_fatal_signal)


class Session:
    """A running `deploy/launch COMPOSITION --domain N [args]` and its probes.

    composition: a name in deploy/compositions/ or a path. seed (e.g. a test id) seeds the
    domain choice. Output lines of the launcher (both streams, in order) are kept in `lines` and
    echoed to `echo_stream` (default stderr) with `echo_prefix` unless echo=False.
    """

    def __init__(self, composition, seed=None, args=(), env=None, build_dir=None, echo=True,
                 echo_prefix="  | ", echo_stream=None, stop_timeout=20.0):
        self.composition = composition
        self.seed = seed or composition
        self.args = list(args)
        self.build_dir = os.path.abspath(build_dir or default_build_dir())
        self.env = dict(os.environ if env is None else env)
        self.echo = echo
        self.echo_prefix = echo_prefix
        self.echo_stream = echo_stream
        self.stop_timeout = stop_timeout
        self.lines = []
        self.domain = None
        self.robot = "mc"
        self.returncode = None
        self._lease = None
        self._launcher = None
        self._streams = []
        self._condition = threading.Condition()

    # -- lifecycle -----------------------------------------------------------------------------
    def __enter__(self):
        self.start()
        return self

    def __exit__(self, *exc):
        self.close()

    def start(self):
        _install_handlers()
        try:
            self.robot = comp.load_composition(comp.find_composition(self.composition,
                                                                     REPO)).robot
        except comp.FileError:
            pass  # the launcher reports the problem (exit 2); probes use the default robot
        self._lease = domains.lease_domain(self.seed)
        self.domain = self._lease.domain
        self.env["TVMPC_BUILD_DIR"] = self.build_dir
        dds = os.path.join(REPO, "configs", "dds", "loopback.xml")
        self.env.setdefault("CYCLONEDDS_URI", "file://" + dds)
        argv = [sys.executable, LAUNCH, self.composition, "--domain", str(self.domain),
                "--build-dir", self.build_dir, *self.args]
        _live.add(self)
        self._launcher = processes.spawn(argv, self.env, self._on_line, line_buffered=False)
        return self

    def _on_line(self, kind, text):
        with self._condition:
            self.lines.append((kind, text))
            self._condition.notify_all()
        if self.echo:
            stream = self.echo_stream or sys.stderr
            stream.write(f"{self.echo_prefix}{text}\n")
            stream.flush()

    def close(self):
        """Stops probes, then the launcher (SIGTERM, SIGKILL after stop_timeout), then anything
        the launcher started that is somehow still alive. Safe to call twice."""
        for stream in self._streams:
            stream.stop()
        self._streams = []
        if self._launcher is not None:
            if self._launcher.poll() is None:
                self._launcher.signal_group(signal.SIGTERM)
            try:
                self._launcher.popen.wait(self.stop_timeout)
            except subprocess.TimeoutExpired:
                self._launcher.signal_group(signal.SIGKILL)
                self._launcher.popen.wait(5.0)
            self.returncode = self._launcher.poll()
            self._launcher.join_output(2.0)
            for pid in self.all_pids():
                try:
                    os.killpg(pid, signal.SIGKILL)
                except OSError:
                    pass
        if self._lease is not None:
            self._lease.release()
            self._lease = None
        _live.discard(self)

    # -- the launcher --------------------------------------------------------------------------
    def output(self):
        with self._condition:
            return "\n".join(text for _, text in self.lines)

    def wait_for_line(self, pattern, timeout):
        """The first output line matching regex `pattern` (an re.Match), waiting up to
        `timeout` s; None on timeout or if the launcher ended without printing it."""
        regex = re.compile(pattern)
        deadline = time.monotonic() + timeout
        with self._condition:
            while True:
                for _, text in self.lines:
                    match = regex.search(text)
                    if match:
                        return match
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    return None
                if self._launcher.poll() is not None:
                    self._condition.wait(0.2)  # let the output threads drain once more
                    if not any(regex.search(t) for _, t in self.lines):
                        return None
                    continue
                self._condition.wait(min(remaining, 0.2))

    def wait_ready(self, timeout):
        """True once the launcher reports every process up."""
        return self.wait_for_line(_ALL_UP.pattern, timeout) is not None

    def pids(self):
        """{process name: [pid, ...]} from the launcher's 'started' lines (restarts append)."""
        result = {}
        with self._condition:
            for _, text in self.lines:
                match = _STARTED.match(text)
                if match:
                    result.setdefault(match.group(1), []).append(int(match.group(2)))
        return result

    def all_pids(self):
        return [pid for pids in self.pids().values() for pid in pids]

    def launcher_pid(self):
        return self._launcher.pid

    def send_signal(self, number):
        os.kill(self._launcher.pid, number)

    def wait(self, timeout):
        """The launcher's exit code (Popen style: -N for a signal), or None if still running."""
        try:
            self.returncode = self._launcher.popen.wait(timeout)
        except subprocess.TimeoutExpired:
            return None
        self._launcher.join_output(2.0)
        return self.returncode

    # -- topics --------------------------------------------------------------------------------
    def subscribe(self, topic, extra_args=()):
        """A probe.ProbeStream on rt/<robot>/<topic> of this run's domain (stopped on close)."""
        stream = probe.ProbeStream(self.build_dir, self.domain, self.robot, topic, env=self.env,
                                   extra_args=extra_args)
        self._streams.append(stream)
        return stream

    def heartbeat(self, service, timeout):
        """The first Diagnostics_ sample of `service` seen within `timeout` s, or None."""
        stream = next((s for s in self._streams if s.topic == "diagnostics"), None)
        if stream is None:
            stream = self.subscribe("diagnostics")
        return stream.wait_for(lambda s: probe.heartbeat_service(s) == service, timeout)

