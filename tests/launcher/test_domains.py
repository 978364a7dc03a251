#!/usr/bin/env python3
"""Domain leases: tests running at the same time never get the same DDS domain id."""

import os
import socket
import subprocess
import sys
import tempfile
import unittest

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(REPO, "deploy", "lib"))
from tvmpc_launch import domains  # noqa: E402


class DomainLeases(unittest.TestCase):
    def setUp(self):
        folder = tempfile.TemporaryDirectory()
        self.addCleanup(folder.cleanup)
        os.environ["TVMPC_DOMAIN_LOCK_DIR"] = folder.name
        self.addCleanup(os.environ.pop, "TVMPC_DOMAIN_LOCK_DIR")

    def test_same_seed_gives_distinct_domains_while_held(self):
        leases = [domains.lease_domain("tests.same_id") for _ in range(20)]
        ids = [lease.domain for lease in leases]
        self.assertEqual(len(set(ids)), 20)
        self.assertTrue(all(domains.DOMAIN_MIN <= d <= domains.DOMAIN_MAX for d in ids))
        first = ids[0]
        for lease in leases:
            lease.release()
        # Released, the seed maps to the same first choice again (reruns reuse their domain).
        with domains.lease_domain("tests.same_id") as again:
            self.assertEqual(again.domain, first)

    def test_lease_held_by_another_process_is_skipped(self):
        with domains.lease_domain("tests.other_process") as mine:
            code = ("import sys; sys.path.insert(0, sys.argv[1]);"
                    "from tvmpc_launch import domains;"
                    "print(domains.try_lease(int(sys.argv[2])) is None)")
            result = subprocess.run([sys.executable, "-c", code,
                                     os.path.join(REPO, "deploy", "lib"), str(mine.domain)],
                                    capture_output=True, text=True, timeout=30, check=True)
            self.assertEqual(result.stdout.strip(), "True")

    def test_domain_with_bound_discovery_port_is_skipped(self):
        with domains.lease_domain("tests.port") as lease:
            domain = lease.domain
        port = 7400 + 250 * domain + 10  # Cyclone's unicast discovery port, participant 0
        blocker = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.addCleanup(blocker.close)
        blocker.bind(("", port))
        self.assertIsNone(domains.try_lease(domain))
        with domains.lease_domain("tests.port") as other:
            self.assertNotEqual(other.domain, domain)


if __name__ == "__main__":
    unittest.main(verbosity=2)
