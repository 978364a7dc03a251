"""The run itself: start processes in order, wait for their heartbeats, apply restart and stop
policies, and tear everything down on every way out.

`Supervisor(composition, plans, settings).run()` returns the launcher's exit code:
  0    success (duration reached, all processes ended cleanly, or a terminal process exited 0)
  1    a failure: a required process died, a heartbeat did not come, a process could not start
  C    a terminal process's own non-zero exit code (128 + N if it was killed by signal N)
  124  the --timeout for the whole run was reached
  130 / 143 / 129  stopped by SIGINT / SIGTERM / SIGHUP (after a full teardown)
Everything the launcher says is one line on stderr prefixed `[launch]`; the processes' lines are
forwarded prefixed `[<name>]` (stdout to stdout, stderr to stderr).
"""

import dataclasses
import json
import os
import signal
import sys
import threading
import time

from tvmpc_launch import probe, processes

_POLL_S = 0.05
_RESTART_DELAY_S = 0.5
EXIT_FAILURE = 1
EXIT_TIMEOUT = 124


@dataclasses.dataclass
class Settings:
    """Run-wide choices resolved from the command line and the composition."""

    build_dir: str
    domain: int
    robot: str
    time_mode: str
    env: dict
    stop_grace_s: float
    duration_s: float | None = None
    timeout_s: float | None = None
    summary_path: str | None = None


class _Managed:
    """Book-keeping for one process of the composition."""

    def __init__(self, plan):
        self.plan = plan
        self.spec = plan.spec
        self.child = None
        self.state = "pending"  # pending, starting, ready, waiting-restart, exited
        self.restarts = 0
        self.restart_at = 0.0
        self.pids = []
        self.returncodes = []
        self.ready_after_s = None
        self.last_heartbeat = None
        self.note = ""


class Output:
    """Serialises lines from many threads onto stdout/stderr."""

    def __init__(self):
        self._lock = threading.Lock()

    def line(self, kind, text):
        stream = sys.stdout if kind == "stdout" else sys.stderr
        with self._lock:
            try:
                stream.write(text + "\n")
                stream.flush()
            except (OSError, ValueError):
                pass

    def say(self, text):
        self.line("stderr", f"[launch] {text}")


class Supervisor:
    def __init__(self, composition, plans, settings, output=None):
        self.composition = composition
        self.settings = settings
        self.output = output or Output()
        self.managed = [_Managed(p) for p in plans]
        self._by_name = {m.spec.name: m for m in self.managed}
        self._stop_signal = None
        self._board = None
        self._start_order = []
        self._started_at = time.monotonic()
        self._all_ready_at = None
        self.exit_code = None
        self.reason = ""

    # -- signals -------------------------------------------------------------------------------
    def _on_signal(self, number, _frame):
        if self._stop_signal is None:
            self._stop_signal = number

    def _install_signal_handlers(self):
        for number in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(number, self._on_signal)

    # -- the run -------------------------------------------------------------------------------
    def run(self):
        self._install_signal_handlers()
        self._started_at = time.monotonic()
        names = ", ".join(m.spec.name for m in self.managed)
        self.output.say(f"composition '{self.composition.name}' on domain {self.settings.domain} "
                        f"(robot '{self.settings.robot}', {self.settings.time_mode}): {names}")
        try:
            if any(m.spec.ready == "heartbeat" for m in self.managed):
                self._board = probe.HeartbeatBoard(
                    self.settings.build_dir, self.settings.domain, self.settings.robot,
                    env=self.settings.env,
                    on_text=lambda kind, text: self.output.line(kind, f"[launch:probe] {text}"))
            while self.exit_code is None:
                self._tick()
                if self.exit_code is None:
                    time.sleep(_POLL_S)
        except OSError as error:
            self._finish(EXIT_FAILURE, f"cannot start the heartbeat probe: {error}")
        except Exception as error:  # any launcher bug must still tear everything down
            self._finish(EXIT_FAILURE, f"internal launcher error: {error!r}")
        finally:
            self._teardown()
        self._write_summary()
        return self.exit_code

    def _finish(self, code, reason):
        if self.exit_code is None:
            self.exit_code = code
            self.reason = reason
            self.output.say(reason)

    def _tick(self):
        now = time.monotonic()
        if self._stop_signal is not None:
            name = signal.Signals(self._stop_signal).name
            self._finish(128 + self._stop_signal, f"received {name}; stopping everything")
            return
        if self.settings.timeout_s is not None and now - self._started_at > self.settings.timeout_s:
            self._finish(EXIT_TIMEOUT, f"run timeout of {self.settings.timeout_s:g} s reached; "
                                       "stopping everything")
            return
        if self._board is not None and not self._board.stream.running():
            status = processes.describe_status(self._board.stream.child.poll())
            self._finish(EXIT_FAILURE, f"the heartbeat probe {status}; cannot watch heartbeats")
            return
        self._start_due(now)
        for managed in self.managed:
            if self.exit_code is not None:
                return
            if managed.state in ("starting", "ready"):
                self._check_process(managed, now)
        if self.exit_code is not None:
            return
        if self._all_ready_at is None and all(m.state in ("ready", "exited")
                                              for m in self.managed):
            self._all_ready_at = now
            self.output.say(f"all {len(self.managed)} processes up after "
                            f"{now - self._started_at:.1f} s")
        if all(m.state == "exited" for m in self.managed):
            failed = [m.spec.name for m in self.managed if m.returncodes and m.returncodes[-1]]
            if failed:
                self._finish(EXIT_FAILURE, f"every process has ended; failed: {', '.join(failed)}")
            else:
                self._finish(0, "every process has ended cleanly")
            return
        if (self.settings.duration_s is not None and self._all_ready_at is not None
                and now - self._all_ready_at >= self.settings.duration_s):
            self._finish(0, f"duration of {self.settings.duration_s:g} s reached; stopping")

    def _dependencies_ready(self, managed):
        return all(self._by_name[d].state == "ready" for d in managed.spec.after)

    def _start_due(self, now):
        for managed in self.managed:
            if managed.state == "waiting-restart" and now >= managed.restart_at:
                self._spawn(managed)
        for managed in self.managed:
            if managed.state != "pending":
                continue
            if not self._dependencies_ready(managed):
                return  # keep the file's start order: nothing overtakes a waiting process
            self._spawn(managed)
            if self.exit_code is not None:
                return

    def _spawn(self, managed):
        spec = managed.spec
        env = dict(self.settings.env)
        env.update(managed.plan.env)
        prefix = f"[{spec.name}] "
        try:
            managed.child = processes.spawn(
                managed.plan.argv, env,
                lambda kind, text: self.output.line(kind, prefix + text))
        except OSError as error:
            managed.state = "exited"
            managed.note = f"could not be started: {error}"
            self._on_failure(managed, f"process {spec.name} could not be started: {error}")
            return
        managed.pids.append(managed.child.pid)
        if managed.child not in self._start_order:
            self._start_order.append(managed.child)
        managed.last_heartbeat = None
        if spec.ready == "none":
            managed.state = "ready"
            managed.ready_after_s = 0.0
            self.output.say(f"started {spec.name} (pid {managed.child.pid})")
        else:
            managed.state = "starting"
            self.output.say(f"started {spec.name} (pid {managed.child.pid}); waiting up to "
                            f"{spec.heartbeat_timeout_s:g} s for the heartbeat of service "
                            f"'{spec.service}'")

    def _heartbeat_of(self, managed):
        """(arrival time, sample) of the newest heartbeat of this instance of the process (the
        pid in the heartbeat must be the process or in its process group), or (None, None)."""
        if self._board is None:
            return None, None
        latest = self._board.latest(managed.spec.service)
        if latest is None:
            return None, None
        arrival, sample = latest
        if arrival < managed.child.started_at:
            return None, None
        pid = sample.get("pid")
        if isinstance(pid, int) and pid > 0 and pid != managed.child.pid:
            try:
                if os.getpgid(pid) != managed.child.pgid:
                    return None, None
            except OSError:
                return None, None
        return arrival, sample

    def _check_process(self, managed, now):
        spec = managed.spec
        returncode = managed.child.poll()
        if returncode is not None:
            managed.returncodes.append(returncode)
            self._on_exit(managed, returncode)
            return
        arrival, sample = self._heartbeat_of(managed)
        if managed.state == "starting":
            if arrival is not None:
                managed.state = "ready"
                managed.last_heartbeat = arrival
                managed.ready_after_s = arrival - managed.child.started_at
                state = probe.lifecycle_name(sample) or "unknown"
                error = sample.get("last_error") or ""
                self.output.say(f"{spec.name} is up (heartbeat after "
                                f"{managed.ready_after_s:.1f} s, state {state}"
                                + (f", last error: {error}" if error else "") + ")")
            elif now - managed.child.started_at > spec.heartbeat_timeout_s:
                managed.note = "no heartbeat"
                self._finish(EXIT_FAILURE,
                             f"process {spec.name} did not come up: no heartbeat from service "
                             f"'{spec.service}' within {spec.heartbeat_timeout_s:g} s; "
                             "stopping everything")
            return
        if arrival is not None:
            managed.last_heartbeat = arrival
        if (spec.liveness_timeout_s and managed.last_heartbeat is not None
                and now - managed.last_heartbeat > spec.liveness_timeout_s):
            self.output.say(f"process {spec.name} sent no heartbeat for "
                            f"{now - managed.last_heartbeat:.1f} s (limit "
                            f"{spec.liveness_timeout_s:g} s); stopping it")
            processes.stop_groups([managed.child], self.settings.stop_grace_s)
            returncode = managed.child.poll()
            managed.returncodes.append(returncode)
            managed.note = "heartbeat lost"
            self._on_exit(managed, returncode, forced=True)

    def _on_exit(self, managed, returncode, forced=False):
        spec = managed.spec
        status = processes.describe_status(returncode)
        if forced:
            status = f"lost its heartbeat and was stopped ({status})"
        managed.state = "exited"
        if spec.terminal:
            code = processes.exit_code_of(returncode)
            self._finish(code, f"terminal process {spec.name} {status}; ending the run")
            return
        failed = forced or returncode != 0
        if failed and managed.restarts < spec.max_restarts:
            managed.restarts += 1
            managed.state = "waiting-restart"
            managed.restart_at = time.monotonic() + _RESTART_DELAY_S
            self.output.say(f"process {spec.name} {status}; restarting "
                            f"({managed.restarts}/{spec.max_restarts}, policy "
                            f"{spec.restart_policy})")
            return
        if failed:
            self._on_failure(managed, f"process {spec.name} {status}")
        elif spec.required:
            self._finish(EXIT_FAILURE, f"required process {spec.name} {status} before the end of "
                                       "the run; stopping everything")
        else:
            self.output.say(f"process {spec.name} {status}")

    def _on_failure(self, managed, text):
        if managed.spec.required:
            self._finish(EXIT_FAILURE, f"{text}; it is required, stopping everything")
        else:
            self.output.say(f"{text}; it is not required, the run continues")

    # -- teardown ------------------------------------------------------------------------------
    def _teardown(self):
        live = [c for c in reversed(self._start_order)]
        if live:
            running = [m.spec.name for m in self.managed
                       if m.child is not None and m.child.poll() is None]
            if running:
                self.output.say(f"stopping {', '.join(running)} (SIGTERM, then SIGKILL after "
                                f"{self.settings.stop_grace_s:g} s)")
            names = {m.child.pid: m.spec.name for m in self.managed if m.child is not None}
            processes.stop_groups(
                live, self.settings.stop_grace_s,
                on_kill=lambda c: self.output.say(
                    f"{names.get(c.pid, c.pid)} ignored SIGTERM for "
                    f"{self.settings.stop_grace_s:g} s; sent SIGKILL"))
            for managed in self.managed:
                if managed.child is not None and managed.state in ("starting", "ready"):
                    managed.returncodes.append(managed.child.poll())
                    managed.state = "exited"
        if self._board is not None:
            self._board.stop()
        self.output.say(f"run ended after {time.monotonic() - self._started_at:.1f} s "
                        f"with exit code {self.exit_code}")

    def summary(self):
        """The launcher's run summary (what --summary writes when no process takes it)."""
        return {
            "composition": self.composition.name,
            "composition_file": self.composition.path,
            "domain": self.settings.domain,
            "robot": self.settings.robot,
            "time_mode": self.settings.time_mode,
            "duration_s": round(time.monotonic() - self._started_at, 3),
            "exit_code": self.exit_code,
            "reason": self.reason,
            "processes": [{
                "name": m.spec.name,
                "pids": m.pids,
                "exit_codes": [processes.exit_code_of(rc) if rc is not None else None
                               for rc in m.returncodes],
                "status": [processes.describe_status(rc) for rc in m.returncodes],
                "restarts": m.restarts,
                "ready_after_s": (round(m.ready_after_s, 3) if m.ready_after_s is not None
                                  else None),
                "note": m.note,
            } for m in self.managed],
        }

    def _write_summary(self):
        path = self.settings.summary_path
        if not path:
            return
        try:
            os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
            with open(path, "w", encoding="utf-8") as stream:
                json.dump(self.summary(), stream, indent=2)
                stream.write("\n")
            self.output.say(f"summary written to {path}")
        except OSError as error:
            self.output.say(f"cannot write the summary {path}: {error.strerror}")
            if self.exit_code == 0:
                self.exit_code = EXIT_FAILURE
