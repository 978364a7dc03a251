"""Child processes that cannot outlive their parent, and whose output is forwarded by line.

`spawn()` starts a child in its own process group (so a signal reaches everything it forks) with
`PR_SET_PDEATHSIG = SIGKILL` (so it dies if the launcher dies without tearing down, even from
SIGKILL). Output is read by one thread per stream and handed to a callback line by line.
`stop_groups()` is the teardown: SIGTERM to every group, a grace period, then SIGKILL.

PR_SET_PDEATHSIG fires when the *thread* that forked the child exits, so spawn children from a
thread that lives as long as they should (the launcher uses its main thread).
"""

import ctypes
import errno
import os
import shutil
import signal
import subprocess
import threading
import time

_PR_SET_PDEATHSIG = 1
try:
    _prctl = ctypes.CDLL(None, use_errno=True).prctl
except (OSError, AttributeError):
    _prctl = None
_STDBUF = shutil.which("stdbuf")


def _child_setup():
    # Runs in the forked child before exec: nothing here may allocate locks or raise.
    if _prctl is not None:
        _prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        if os.getppid() == 1:
            os.kill(os.getpid(), signal.SIGKILL)


def describe_status(returncode):
    """Human text for a Popen return code: 'exited with code 3' / 'killed by signal 9 (SIGKILL)'."""
    if returncode is None:
        return "is running"
    if returncode < 0:
        number = -returncode
        try:
            name = signal.Signals(number).name
        except ValueError:
            name = "unknown"
        return f"killed by signal {number} ({name})"
    return f"exited with code {returncode}"


def exit_code_of(returncode):
    """A shell-style exit code: the code itself, or 128 + signal number."""
    return 128 - returncode if returncode < 0 else returncode


class Child:
    """A spawned process: `popen`, its process group id, and the threads forwarding its output."""

    def __init__(self, popen, threads):
        self.popen = popen
        self.pid = popen.pid
        self.pgid = popen.pid
        self.started_at = time.monotonic()
        self._threads = threads

    def poll(self):
        return self.popen.poll()

    def signal_group(self, number):
        """Sends `number` to the child's whole process group; False if nothing was left."""
        try:
            os.killpg(self.pgid, number)
            return True
        except ProcessLookupError:
            return False
        except PermissionError:
            return False

    def join_output(self, timeout):
        """Waits (bounded) until the output threads saw end-of-file."""
        deadline = time.monotonic() + timeout
        for thread in self._threads:
            thread.join(max(0.0, deadline - time.monotonic()))


def _forward(stream, on_line, kind):
    try:
        for raw in iter(stream.readline, b""):
            on_line(kind, raw.decode("utf-8", errors="replace").rstrip("\r\n"))
    except (OSError, ValueError):
        pass
    finally:
        stream.close()


def spawn(argv, env, on_line, line_buffered=True, cwd=None):
    """Starts `argv` in a new process group; on_line(kind, text) gets every output line, kind is
    'stdout' or 'stderr', from reader threads. With line_buffered, C stdio in the child is made
    line-buffered through stdbuf (the pid stays the child's own, stdbuf execs it). Raises OSError
    if the program cannot be started."""
    command = list(argv)
    if line_buffered and _STDBUF:
        command = [_STDBUF, "-oL", "-eL"] + command
    popen = subprocess.Popen(command, env=env, cwd=cwd, stdin=subprocess.DEVNULL,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             process_group=0, preexec_fn=_child_setup, close_fds=True)
    threads = []
    for kind, stream in (("stdout", popen.stdout), ("stderr", popen.stderr)):
        thread = threading.Thread(target=_forward, args=(stream, on_line, kind), daemon=True,
                                  name=f"output-{popen.pid}-{kind}")
        thread.start()
        threads.append(thread)
    return Child(popen, threads)


def _group_alive(pgid):
    try:
        os.killpg(pgid, 0)
        return True
    except ProcessLookupError:
        return False
    except PermissionError:
        return True


def stop_groups(children, grace_s, on_kill=None):
    """Teardown: SIGTERM to every child's group (in the given order), wait up to `grace_s` for
    the children and their groups to be gone, then SIGKILL what is left. Reaps every child.
    on_kill(child) is called for each child that needed SIGKILL."""
    for child in children:
        if child.poll() is None or _group_alive(child.pgid):
            child.signal_group(signal.SIGTERM)
    deadline = time.monotonic() + grace_s
    while time.monotonic() < deadline:
        if all(c.poll() is not None and not _group_alive(c.pgid) for c in children):
            break
        time.sleep(0.02)
    for child in children:
        leader_alive = child.poll() is None
        if leader_alive or _group_alive(child.pgid):
            if leader_alive and on_kill is not None:
                on_kill(child)
            child.signal_group(signal.SIGKILL)
    for child in children:
        try:
            child.popen.wait(timeout=5.0)
        except subprocess.TimeoutExpired:
            pass
        child.join_output(1.0)


def pid_alive(pid):
    """True if `pid` exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii") as stat:
            state = stat.read().rsplit(")", 1)[1].split()[0]
        return state not in ("Z", "X")
    except (FileNotFoundError, ProcessLookupError, IndexError):
        return False
    except OSError as error:
        return error.errno != errno.ENOENT
