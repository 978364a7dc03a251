#!/usr/bin/env python3
"""`--set KEY.PATH=VALUE` and `--check-config` on the real executables: each one that reads a config file refuses a misspelt key, a
wrong type and a bad value exactly as it refuses them in the file (exit status 1 or 2, the message naming the
file, the key and "(given with --set)"), the two that read none refuse --set, and an accepted override takes
effect: the simulator run by deploy/launch with `--set sim_bridge:time.tick_s=0.001` stamps its ground truth at
1 ms per tick."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import harness  # noqa: E402
from tvmpc_launch import domains  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("TVMPC_BUILD_DIR", os.path.join(REPO, "build"))
LIVENESS_S = 60

# executable, its shipped config, a key of that config with a value of the wrong type, one out of range.
SERVICES = [
    ("sim_bridge/tvmpc_sim_bridge", "configs/sim_bridge.yaml", "time.tick_s=fast", "time.tick_s=0.5"),
    ("services/state_estimator/tvmpc_state_estimator", "configs/state_estimator.yaml", "tick_s=[1, 2]",
     "tick_s=-0.002"),
    ("services/mpc_planner/tvmpc_mpc_planner", "configs/mpc_planner.yaml", "horizon=long", "horizon=0"),
    ("services/wbc/tvmpc_wbc_service", "configs/wbc_with_planner.yaml", "rate_hz=fast", "rate_hz=700"),
    ("services/commander/tvmpc_commander", "configs/commander.yaml", "progress_period_s=often",
     "progress_period_s=-1"),
    ("services/hw_bridge/tvmpc_hw_bridge", "configs/hw_bridge.yaml", None, None),
]


def run(argv, domain):
    return subprocess.run([os.path.join(BUILD, argv[0])] + argv[1:] + ["--domain", str(domain)],
                          capture_output=True, text=True, timeout=LIVENESS_S, check=False, cwd=REPO)


class ServiceOverrides(unittest.TestCase):
    def setUp(self):
        self.lease = domains.lease_domain()
        self.addCleanup(self.lease.release)

    def assert_refused(self, result, *fragments):
        self.assertIn(result.returncode, (1, 2), result.stdout + result.stderr)
        text = result.stdout + result.stderr
        for fragment in fragments:
            self.assertIn(fragment, text)

    def test_bad_overrides_are_refused_like_the_file(self):
        for executable, config, wrong_type, out_of_range in SERVICES:
            if not os.path.exists(os.path.join(BUILD, executable)):
                self.fail(f"{executable} is not built in {BUILD}")
            with self.subTest(executable=executable):
                base = [executable, "--config", config]
                self.assert_refused(run(base + ["--set", "no_such_key=1"], self.lease.domain),
                                    config, "no_such_key", "unknown key", "(given with --set)")
                self.assert_refused(run(base + ["--set", "no_equals_sign"], self.lease.domain),
                                    "--set", "expected key.path=value")
                if wrong_type:
                    key = wrong_type.split("=")[0]
                    self.assert_refused(run(base + ["--set", wrong_type], self.lease.domain), key,
                                        "(given with --set)")
                    self.assert_refused(run(base + ["--set", out_of_range], self.lease.domain), key,
                                        "(given with --set)")
        for executable in ("services/recorder/tvmpc_recorder", "services/probe/tvmpc_probe"):
            with self.subTest(executable=executable):
                self.assert_refused(run([executable, "--set", "a=1"], self.lease.domain), "reads no config file")


class LaunchCheck(unittest.TestCase):
    """deploy/launch --check runs every process with --check-config: bad overrides and bad scenario files are
    found before anything starts, in one error line naming the process."""

    def check(self, *args):
        return subprocess.run([sys.executable, os.path.join(REPO, "deploy", "launch"), "sim_trot", "--check",
                               "--build-dir", BUILD, "--domain", "5", *args],
                              capture_output=True, text=True, timeout=4 * LIVENESS_S, check=False)

    def test_check_loads_every_config_with_its_overrides(self):
        good = self.check("--set", "mpc_planner:horizon=16")
        self.assertEqual(good.returncode, 0, good.stderr)
        self.assertIn("--set horizon=16", good.stdout)
        bad = self.check("--set", "wbc:rate_hz=700")
        self.assertEqual(bad.returncode, 2, bad.stdout + bad.stderr)
        lines = [l for l in bad.stderr.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, bad.stderr)
        self.assertTrue(lines[0].startswith("deploy/launch: error: wbc: "), lines[0])
        self.assertIn("rate_hz", lines[0])
        self.assertIn("(given with --set)", lines[0])

    def test_check_loads_the_scenario(self):
        scenario = os.path.join(REPO, "configs", "scenarios", "trot_forward.yaml")
        with open(scenario, encoding="utf-8") as f:
            text = f.read()
        folder = tempfile.mkdtemp(prefix="tvmpc-check-scenario-")
        self.addCleanup(shutil.rmtree, folder, True)
        bad = os.path.join(folder, "bad.yaml")
        with open(bad, "w", encoding="utf-8") as f:
            f.write(text.replace("duration_s: 10.0", "duraton_s: 10.0", 1))
        self.assertNotEqual(text, open(bad, encoding="utf-8").read())
        self.assertEqual(self.check("--scenario", scenario).returncode, 0)
        result = self.check("--scenario", bad)
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertIn("commander: ", result.stderr)
        self.assertIn("bad.yaml: key 'phases[3].duration_s'", result.stderr)


class LaunchOverride(unittest.TestCase):
    def test_launch_set_changes_the_simulator_tick(self):
        with harness.Composition("sim_idle", test_id=self.id(),
                                 args=["--set", "sim_bridge:time.tick_s=0.001"], echo=False) as comp:
            self.assertTrue(comp.wait_ready(LIVENESS_S), "sim_idle never came up")
            stream = comp.subscribe("sim/ground_truth")
            first = stream.wait_for(lambda s: s.get("tick", 0) > 5, timeout=LIVENESS_S)
            self.assertIsNotNone(first, "no ground truth")
            later = stream.wait_for(lambda s, t=first["tick"]: s.get("tick", 0) > t + 20, timeout=LIVENESS_S)
            self.assertIsNotNone(later, "the tick does not advance")
            for sample in (first, later):
                self.assertAlmostEqual(sample["sim_time_s"], 0.001 * sample["tick"], places=9)


if __name__ == "__main__":
    unittest.main(verbosity=2)
