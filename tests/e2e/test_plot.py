#!/usr/bin/python3
"""deploy/plot on small synthetic recordings: it writes its five PNG files, and the leap figure (the paper's Figure 5
analogue) exactly when the log holds a leap trigger followed by a plan with a flight phase. Run with the Debian
interpreter (python3-matplotlib)."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
PLOT = os.path.join(REPO, "deploy", "plot")
BASE = ["velocity.png", "height.png", "orientation.png", "foot_forces.png", "com_trajectory.png"]


def write_log(path, with_leap):
    """A 1 s recording: ground truth and body state every tick, a plan every 13 ticks (a flight phase in the plans
    after the trigger when with_leap), the terrain, and a balance then leap HighCmd_."""
    rows = [{"format": "tvmpc-log", "version": 1, "robot": "mc", "topics": []}]
    quat = [1.0, 0.0, 0.0, 0.0]
    rows.append({"t": 0.0, "topic": "terrain", "data": {
        "num_planes": 2, "planes": [{"point": [0, 0, 0], "normal": [0, 0, 1], "mu": 0.6},
                                    {"point": [0.5, 0, 0.15], "normal": [-0.2588, 0, 0.9659], "mu": 0.42}]}})
    leap = {"position": [0.5, 0.0, 0.45], "quaternion": [0.99, 0.0, -0.13, 0.0], "t_liftoff_s": 0.3,
            "t_land_s": 0.664, "trigger": 1}
    rows.append({"t": 0.001, "topic": "high_cmd", "data": {"sequence": 1, "mode": 2, "velocity_body": [0, 0, 0],
                 "yaw_rate": 0, "body_height": 0.29, "roll": 0, "pitch": 0, "leap": dict(leap, trigger=0)}})
    if with_leap:
        rows.append({"t": 0.2, "topic": "high_cmd", "data": {"sequence": 2, "mode": 4, "velocity_body": [0, 0, 0],
                     "yaw_rate": 0, "body_height": 0.0, "roll": 0, "pitch": 0, "leap": leap}})
    for tick in range(500):
        t = tick * 0.002
        x, z = 0.5 * t, 0.29 + 0.1 * t
        gt = {"tick": tick, "sim_time_s": t, "position": [x, 0, z], "quaternion": quat, "velocity_world": [0.5, 0, 0.1],
              "omega_world": [0, 0, 0], "contact_force_world": [0, 0, 22] * 4, "contact": [1, 1, 1, 1],
              "foot_position_world": [0.19, -0.1, 0, 0.19, 0.1, 0, -0.19, -0.1, 0, -0.19, 0.1, 0]}
        rows.append({"t": t + 0.0005, "topic": "sim/ground_truth", "data": gt})
        rows.append({"t": t + 0.0006, "topic": "body_state", "data": {"tick": tick, "stamp_ns": tick * 2000000,
                     "position": [x, 0, z], "velocity": [0.5, 0, 0.1], "quaternion": quat,
                     "omega_world": [0, 0, 0]}})
        if tick % 13 == 0:
            horizon = 10
            flight = with_leap and t >= 0.2
            contact = [0 if (flight and 3 <= k <= 6) else 1 for k in range(horizon) for _ in range(4)]
            states = []
            for k in range(horizon + 1):
                states += [x + 0.013 * k, 0, z + 0.01 * k, 0.5, 0, 0.1, 0, 0, 0] + quat
            rows.append({"t": t + 0.0007, "topic": "mpc_plan", "data": {
                "tick": tick, "horizon": horizon, "dt": 0.026, "forces": [0, 0, 22] * 4 * horizon,
                "predicted_states": states, "contact_schedule": contact}})
    with open(path, "w", encoding="utf-8") as f:
        for r in rows:
            f.write(json.dumps(r) + "\n")


class Plot(unittest.TestCase):
    def run_plot(self, with_leap):
        with tempfile.TemporaryDirectory() as tmp:
            log = os.path.join(tmp, "run.jsonl")
            out = os.path.join(tmp, "plots")
            write_log(log, with_leap)
            result = subprocess.run([sys.executable, PLOT, log, "--out", out], capture_output=True, text=True,
                                    timeout=120, check=False)
            self.assertEqual(result.returncode, 0, result.stderr)
            files = sorted(os.listdir(out))
            for name in files:
                self.assertGreater(os.path.getsize(os.path.join(out, name)), 10000, name)
            return files

    def test_a_log_without_a_leap_gives_the_five_plots(self):
        self.assertEqual(self.run_plot(False), sorted(BASE))

    def test_a_leap_log_adds_the_figure_5_analogue(self):
        self.assertEqual(self.run_plot(True), sorted(BASE + ["leap_prediction.png"]))

    def test_a_file_that_is_not_a_log_is_an_error(self):
        with tempfile.NamedTemporaryFile("w", suffix=".jsonl", delete=False) as f:
            f.write('{"not": "a tvmpc log"}\n')
        try:
            result = subprocess.run([sys.executable, PLOT, f.name, "--out", tempfile.gettempdir()],
                                    capture_output=True, text=True, timeout=60, check=False)
        finally:
            os.unlink(f.name)
        self.assertEqual(result.returncode, 1)
        self.assertIn("not a tvmpc log", result.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
