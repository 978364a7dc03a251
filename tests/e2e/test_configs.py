#!/usr/bin/env python3
"""The configs the e2e compositions use instead of the services' own: each differs from its
original in exactly the documented key (so the two cannot drift apart), and every shipped
composition of the e2e engineer validates (deploy/launch --check with a stand-in build tree)."""

import glob
import os
import subprocess
import sys
import tempfile
import unittest

import yaml

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def load(name):
    with open(os.path.join(REPO, "configs", name), encoding="utf-8") as f:
        return yaml.safe_load(f)


def differences(a, b, path=""):
    """Key paths where two parsed YAML trees differ."""
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for key in sorted(set(a) | set(b), key=str):
            out += differences(a.get(key), b.get(key), f"{path}.{key}" if path else str(key))
        return out
    return [] if a == b else [path]


class DerivedConfigs(unittest.TestCase):
    def test_wbc_with_planner_only_expects_the_planner(self):
        base, derived = load("wbc.yaml"), load("wbc_with_planner.yaml")
        self.assertEqual(differences(base, derived), ["planner.expected"])
        self.assertIs(derived["planner"]["expected"], True)

    def test_convex_planner_only_swaps_the_planner(self):
        base, derived = load("mpc_planner.yaml"), load("mpc_planner_convex.yaml")
        self.assertEqual(differences(base, derived), ["planner"])
        self.assertEqual(derived["planner"], "convex_mpc")

    def test_slope_estimator_only_drops_the_foot_height(self):
        base, derived = load("state_estimator.yaml"), load("state_estimator_slope.yaml")
        self.assertEqual(differences(base, derived), ["kalman.use_foot_height"])

    def test_hw_commander_only_swaps_the_motion_source(self):
        base, derived = load("commander.yaml"), load("commander_hw.yaml")
        self.assertEqual(differences(base, derived), ["motion_source"])


class Compositions(unittest.TestCase):
    EXECUTABLES = ("sim_bridge/tvmpc_sim_bridge", "services/hw_bridge/tvmpc_hw_bridge",
                   "services/state_estimator/tvmpc_state_estimator",
                   "services/mpc_planner/tvmpc_mpc_planner", "services/wbc/tvmpc_wbc_service",
                   "services/recorder/tvmpc_recorder", "services/commander/tvmpc_commander",
                   "services/probe/tvmpc_probe")

    def test_every_shipped_yaml_file_parses(self):
        """A YAML syntax error in a scenario or composition shows only when that run starts: parse them all here."""
        files = (glob.glob(os.path.join(REPO, "configs", "**", "*.yaml"), recursive=True) +
                 glob.glob(os.path.join(REPO, "deploy", "compositions", "*.yaml")))
        self.assertGreater(len(files), 40)
        for path in files:
            with self.subTest(path=os.path.relpath(path, REPO)):
                with open(path, encoding="utf-8") as f:
                    self.assertIsInstance(yaml.safe_load(f), dict)

    def test_compositions_validate(self):
        with tempfile.TemporaryDirectory() as build:
            for rel in self.EXECUTABLES:  # stand-in executables: --check validates, runs nothing
                path = os.path.join(build, rel)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w", encoding="utf-8") as f:
                    f.write("#!/bin/sh\nexit 0\n")
                os.chmod(path, 0o755)
            for name in ("sim_stand", "sim_trot", "sim_trot_convex", "sim_slope", "sim_leap", "hw_trot"):
                result = subprocess.run(
                    [sys.executable, os.path.join(REPO, "deploy", "launch"), name, "--check", "--lockstep"
                     if name != "hw_trot" else "--domain=7", "--build-dir", build, "--record", "/tmp/x.jsonl",
                     "--scenario", os.path.join(REPO, "configs", "scenarios", "trot_turn.yaml")],
                    capture_output=True, text=True, timeout=30, check=False)
                self.assertEqual(result.returncode, 0, f"{name}: {result.stderr}")
                self.assertIn("trot_turn.yaml", result.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
