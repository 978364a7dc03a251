"""Multi-process test harness: a composition run on a private DDS domain, topic probes, waits,
and a teardown that always happens (see docs/usage.md, "Test harness").

    import harness
    with harness.Composition("sim_idle", test_id=self.id(), args=["--lockstep"]) as run:
        self.assertTrue(run.wait_ready(timeout=30))
        state = run.subscribe("low_state")
        sample = state.wait_for(lambda s: s["tick"] > 100, timeout=10)

Tests find the build tree in $TVMPC_BUILD_DIR (CTest sets it; default <repo>/build). The domain
is leased from a hash of the test id, so two tests running in parallel never share one; the
launcher and everything it started are stopped on `__exit__`, at interpreter exit and on
SIGTERM/SIGHUP, and die with the test process if it is killed.
"""

import os
import sys

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(REPO, "deploy", "lib"))

from tvmpc_launch import processes, session  # noqa: E402
from tvmpc_launch.session import wait_for  # noqa: E402,F401  (re-exported for tests)

build_dir = session.default_build_dir


class Composition(session.Session):
    """session.Session with the test id as the domain seed."""

    def __init__(self, composition, test_id, **kwargs):
        super().__init__(composition, seed=test_id, **kwargs)


def alive(pid):
    """True if `pid` exists and is not a zombie."""
    return processes.pid_alive(pid)
