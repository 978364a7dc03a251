"""DDS domain ids that no other run on this machine is using.

Two runs on the same domain would see each other's topics, so every launcher run and every test
holds a `DomainLease`: an exclusive `flock` on `<lock dir>/domain-<id>.lock` (released by the
kernel when the holder dies, so a crashed run never leaks its domain). A domain whose Cyclone
discovery port for participant index 0 is already bound is also skipped, which catches runs
that did not take a lease (a service started by hand).
"""

import fcntl
import hashlib
import os
import socket
import tempfile

DOMAIN_MIN = 1
DOMAIN_MAX = 230
# Cyclone DDS default port mapping (DDSI spec): PB + DG * domain + d1 + PG * participant index.
_PORT_BASE, _DOMAIN_GAIN, _UNICAST_OFFSET, _PARTICIPANT_GAIN = 7400, 250, 10, 2


def lock_dir():
    """Shared folder for domain locks (override with TVMPC_DOMAIN_LOCK_DIR)."""
    path = os.environ.get("TVMPC_DOMAIN_LOCK_DIR") or os.path.join(tempfile.gettempdir(),
                                                                   "tvmpc-domains")
    os.makedirs(path, mode=0o777, exist_ok=True)
    return path


def _port_in_use(domain):
    port = _PORT_BASE + _DOMAIN_GAIN * domain + _UNICAST_OFFSET
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        probe.bind(("", port))
        return False
    except OSError:
        return True
    finally:
        probe.close()


class DomainLease:
    """An exclusive claim on one domain id for the lifetime of this object (or process)."""

    def __init__(self, domain, handle):
        self.domain = domain
        self._handle = handle

    def release(self):
        if self._handle is not None:
            self._handle.close()
            self._handle = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()


def try_lease(domain):
    """A DomainLease on `domain`, or None if another holder has it or it is in use."""
    handle = open(os.path.join(lock_dir(), f"domain-{domain}.lock"), "a+")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        handle.close()
        return None
    if _port_in_use(domain):
        handle.close()
        return None
    handle.seek(0)
    handle.truncate()
    handle.write(f"{os.getpid()}\n")
    handle.flush()
    return DomainLease(domain, handle)


def lease_domain(seed=None):
    """Leases a free domain in DOMAIN_MIN..DOMAIN_MAX; the search starts at a position derived
    from `seed` (e.g. a test id) so that reruns tend to reuse the same id. Raises RuntimeError
    if every domain is taken."""
    if seed is None:
        seed = f"{os.getpid()}"
    digest = hashlib.sha256(str(seed).encode()).digest()
    count = DOMAIN_MAX - DOMAIN_MIN + 1
    start = int.from_bytes(digest[:4], "little") % count
    for step in range(count):
        lease = try_lease(DOMAIN_MIN + (start + step) % count)
        if lease is not None:
            return lease
    raise RuntimeError(f"no free DDS domain in {DOMAIN_MIN}..{DOMAIN_MAX} (locks in {lock_dir()})")
