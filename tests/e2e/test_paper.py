#!/usr/bin/env python3
"""The paper's terrain and body-roll motions on the whole Simbody stack over DDS (issue 9): each
composition deploy/compositions/paper_<name>.yaml in lockstep with its scenario, asserted on the
commander's summary: success, no fall, and the tracking bounds stated per class (orientation RMS
against the plane-aligned or commanded roll/pitch, body-frame velocity RMS against the command,
distance against the integral of the commanded speed). Select one class per CTest entry:
test_paper.py Slope25, Slope20, Slope20Estimated, VValley35, Roll30, FastTurn, Leap, PaperConfigs."""

import json
import math
import os
import subprocess
import tempfile
import unittest

import yaml

import terrain_family
from e2e_support import REPO, SCENARIOS, harness, print_figures, run_scenario
from test_configs import differences, load
from tvmpc_launch import variants  # noqa: E402


class PaperCase(unittest.TestCase):
    composition = ""
    # Bounds (each class states its own): RMS of the roll/pitch error [rad], of the body-frame
    # horizontal velocity error [m/s], and |distance - commanded| / commanded.
    max_rms_orientation_rad = 0.0
    max_rms_velocity_m_s = 0.0
    max_distance_error_fraction = 0.0  # None: not checked (the class checks its own distance)
    max_mean_lateral_drift_m = None     # None: not checked

    def run_and_check(self, composition=None, scenario=None):
        s = run_scenario(self, composition or self.composition, scenario or self.composition, timeout_s=300)
        self.assertEqual(s["planner"], "tv_mpc")
        self.assertTrue(s["completed"], f"scenario did not complete: {s['end_reason']}")
        self.assertEqual(s["falls"], 0, f"fell at {s['first_fall_time_s']:.2f} s")
        self.assertEqual(s["safety_events"], 0)
        self.assertGreater(s["measured_samples"], 1000)
        self.assertLess(s["rms_orientation_error_rad"], self.max_rms_orientation_rad)
        self.assertLess(s["rms_velocity_error_m_s"], self.max_rms_velocity_m_s)
        commanded = s["commanded_distance_m"]
        self.assertGreater(commanded, 0.5)
        if self.max_distance_error_fraction is not None:
            self.assertLess(abs(s["distance_m"] - commanded) / commanded, self.max_distance_error_fraction,
                            f"moved {s['distance_m']:.2f} m of {commanded:.2f} m")
        if self.max_mean_lateral_drift_m is not None:
            self.assertLess(s["mean_lateral_drift_m"], self.max_mean_lateral_drift_m)
        self.assertTrue(s["success"])
        self.assertEqual(s["launcher_exit_code"], 0)
        return s


class Slope25(PaperCase):
    """Trot up, across and down the 25 deg slope (mu 0.6), body aligned to the plane, with the slope planner config
    (configs/mpc_planner_slope.yaml). The summary's distance is the net displacement, in which up and down cancel:
    the speed in each direction is bounded through the body-frame velocity RMS, and the net displacement must be the
    across leg's. Measured (docs/results.md): velocity RMS 0.052-0.055 m/s, orientation RMS 0.014-0.017 rad."""
    composition = "paper_slope25"
    max_rms_orientation_rad = 0.04
    max_rms_velocity_m_s = 0.09
    max_distance_error_fraction = None

    def test_up_across_down(self):
        s = self.run_and_check()
        # The across leg: 0.3 m/s for 3 s with a 0.5 s ramp (0.825 m along the plane), +-30 %.
        self.assertGreater(s["distance_m"], 0.58)
        self.assertLess(s["distance_m"], 1.3)


class SlopeVariant(Slope25):
    """The Slope25 motion (stand up, trot up, across, down; same planner, estimator and WBC configs, same bounds) on a
    slope laid at another angle, friction or compass direction (tests/e2e/terrain_family.py writes the terrain, start
    yaw, scenario plane and balance pitch from the three numbers; the robot starts facing uphill). The friction
    pyramids hold >= 0.9 mu in every direction of the plane, so the fall line along a world axis is no harder than the
    diagonal (the former 4-sided pyramid allowed 0.42 < tan 25 deg along an axis).
    Velocity bound 0.11 m/s (the scenario's is 0.12): two of these tests side by side (ctest -j2) measured 0.068-0.093
    m/s against 0.062-0.072 alone, with the former simulator step as with today's (the tick at which a velocity
    command takes effect depends on process scheduling, docs/architecture.md); 0.09 failed on a loaded run."""
    angle_deg, mu, azimuth_deg = 25.0, 0.6, 0.0
    estimated = False
    max_rms_velocity_m_s = 0.11

    def test_up_across_down(self):
        out = tempfile.mkdtemp(prefix="tvmpc-e2e-slope-variant-")
        comp = terrain_family.write_slope_variant(out, self.angle_deg, self.mu, self.azimuth_deg, estimated=self.estimated)
        s = self.run_and_check(comp, os.path.join(out, "scenario.yaml"))
        self.assertGreater(s["distance_m"], 0.58)
        self.assertLess(s["distance_m"], 1.3)


class Slope25PlusX(SlopeVariant):
    """25 deg, mu 0.6, rising towards +x. Measured: velocity RMS 0.062-0.077 m/s, orientation RMS 0.014-0.015 rad."""
    azimuth_deg = 0.0


class Slope25MinusX(SlopeVariant):
    """25 deg, mu 0.6, rising towards -x (the robot starts facing -x). Measured: velocity RMS 0.066, orientation
    0.014 rad."""
    azimuth_deg = 180.0


class Slope25PlusY(SlopeVariant):
    """25 deg, mu 0.6, rising towards +y. Measured: velocity RMS 0.065, orientation 0.013 rad."""
    azimuth_deg = 90.0


class Slope25MinusY(SlopeVariant):
    """25 deg, mu 0.6, rising towards -y. Measured: velocity RMS 0.073, orientation 0.015 rad."""
    azimuth_deg = -90.0


class Slope30PlusX(SlopeVariant):
    """30 deg, mu 0.8 (tan 30 deg = 0.58), rising towards +x. Measured: velocity RMS 0.041, orientation 0.011 rad."""
    angle_deg, mu, azimuth_deg = 30.0, 0.8, 0.0


class Slope30Diagonal(SlopeVariant):
    """30 deg, mu 0.8, rising towards the world diagonal. Measured: velocity RMS 0.042, orientation 0.011 rad."""
    angle_deg, mu, azimuth_deg = 30.0, 0.8, 45.0


class Slope25EstimatedPlusX(SlopeVariant):
    """Slope25PlusX with the plane from the estimator's fit only (terrain_source estimated; mu still the terrain's).
    An open acceptance criterion (label known_failing): it completes without a fall but misses the velocity bound
    (measured velocity RMS 0.166 m/s here, 0.140 on the diagonal, bound 0.12 in the scenario and 0.09 here)."""
    estimated = True


class Slope20(Slope25):
    """The same motion on a 20 deg slope (mu 0.6, laid and started like the 25 deg one) with the default planner
    config. Measured: velocity RMS 0.060-0.061 m/s, orientation RMS 0.010 rad."""
    composition = "paper_slope20"
    max_rms_orientation_rad = 0.04
    max_rms_velocity_m_s = 0.09


class Slope20Estimated(Slope25):
    """Slope20 with the plane from the estimator's stance-feet fit only (planner terrain_source estimated, body aligned
    to the estimated plane); the orientation error is still taken against the true plane. Measured: velocity RMS
    0.072-0.074 m/s, orientation RMS 0.025-0.026 rad (the fit lags the trunk by a few stance phases)."""
    composition = "paper_slope20_estimated"
    max_rms_orientation_rad = 0.06
    max_rms_velocity_m_s = 0.12


class VValley35(PaperCase):
    """Trot 5 s along the 35 deg V valley (mu 0.5 < tan 35 deg), body level, per-foot planes, then stop and stand
    still 3 s (no fall, no safety trip: the feet hold on the sides). Measured: mean lateral drift 0.004 m."""
    composition = "paper_v_valley35"
    max_rms_orientation_rad = 0.08
    max_rms_velocity_m_s = 0.12
    max_distance_error_fraction = 0.3
    max_mean_lateral_drift_m = 0.1

    def test_trot_along_the_valley(self):
        self.run_and_check()


class VValley30Mu04(VValley35):
    """The same motion in a V with 30 deg sides at mu 0.4 (tan 30 deg = 0.58 > mu: the paper's case), written by
    tests/e2e/terrain_family.py. Measured: 7 of 8 runs pass (mean lateral drift 0.013-0.038 m, final 0.04-0.085 m);
    one fell mid-trot at 8.6 s after a WBC safety trip, so it is labelled known_failing (not reliable enough for the
    gate)."""

    def test_trot_along_the_valley(self):
        out = tempfile.mkdtemp(prefix="tvmpc-e2e-valley-variant-")
        comp = terrain_family.write_valley_variant(out, 30.0, 0.4)
        self.run_and_check(comp, os.path.join(out, "scenario.yaml"))


class Roll30(PaperCase):
    """Trot at 0.3 m/s on flat ground with the body rolled +30 deg for 3 s, then -30 deg for 3 s, each
    ramped over 0.52 s. The orientation RMS is measured against the ramped command, so it includes the
    TV-MPC's lag on the ramps (it takes a new command in through its horizon's tail: docs/results.md);
    the held roll is tracked to ~0.004 rad."""
    composition = "paper_roll30"
    max_rms_orientation_rad = 0.22
    max_rms_velocity_m_s = 0.10
    max_distance_error_fraction = 0.2
    max_mean_lateral_drift_m = 0.1

    def test_trot_with_roll_plus_minus_30deg(self):
        s = self.run_and_check()
        self.assertGreater(s["max_tilt_rad"], 0.45)  # the roll was really held near 30 deg (0.524 rad)
        self.assertLess(s["max_tilt_rad"], 0.62)     # and did not overshoot it by more than 0.1 rad


class FastTurn(unittest.TestCase):
    """Trot turning in place at 3 rad/s for 4 s (ramped over 1 s), then in stance a roll oscillation of
    +-15 deg every 0.3 s (paper motion 4). The heading change is measured over the turn phase."""

    def test_turn_at_3_rad_s_then_roll_oscillation(self):
        s = run_scenario(self, "paper_fast_turn", "paper_fast_turn", timeout_s=300)
        self.assertEqual(s["planner"], "tv_mpc")
        self.assertTrue(s["completed"], f"scenario did not complete: {s['end_reason']}")
        self.assertEqual(s["falls"], 0, f"fell at {s['first_fall_time_s']:.2f} s")
        self.assertEqual(s["safety_events"], 0)
        commanded = s["commanded_heading_change_rad"]
        self.assertGreater(commanded, 10.0)  # 3 rad/s over 4 s less the 1 s ramp: 10.5 rad
        self.assertLess(abs(s["heading_change_rad"] - commanded) / commanded, 0.15,
                        f"turned {s['heading_change_rad']:.2f} rad of {commanded:.2f} rad")
        self.assertLess(s["rms_orientation_error_rad"], 0.05)  # roll/pitch held level while spinning
        self.assertLess(s["distance_m"], 0.2)                   # in place
        self.assertTrue(s["success"])
        self.assertEqual(s["launcher_exit_code"], 0)


def run_leap_scenario(test, composition, scenario_name, lockstep):
    """Runs `scenario_name` (configs/scenarios) on `composition` with a recording; asserts it completed without a
    fall or a safety event and returns (scenario, summary, ground-truth samples, platform geometry)."""
    with open(os.path.join(SCENARIOS, scenario_name + ".yaml"), encoding="utf-8") as f:
        scenario = yaml.safe_load(f)
    out_dir = tempfile.mkdtemp(prefix=f"tvmpc-e2e-{scenario_name}-")
    summary_path, record_path = os.path.join(out_dir, "summary.json"), os.path.join(out_dir, "run.jsonl")
    args = (["--lockstep"] if lockstep else []) + [
        "--scenario", os.path.join(SCENARIOS, scenario_name + ".yaml"), "--summary", summary_path,
        "--record", record_path, "--timeout", "280"]
    with harness.Composition(composition, test_id=test.id(), args=args, echo=False) as run:
        code = run.wait(300)
    test.assertTrue(os.path.exists(summary_path), f"no summary (launcher exit code {code})")
    with open(summary_path, encoding="utf-8") as f:
        s = json.load(f)
    s["launcher_exit_code"] = code
    print_figures(test, s)
    test.assertTrue(s["completed"], f"scenario did not complete: {s['end_reason']}")
    test.assertEqual(s["falls"], 0, f"fell at {s['first_fall_time_s']:.2f} s")
    test.assertEqual(s["safety_events"], 0)
    test.assertEqual(code, 0)
    truth = []
    with open(record_path, encoding="utf-8") as f:
        for line in f:
            if '"sim/ground_truth"' in line:
                sample = json.loads(line)
                if sample.get("topic") == "sim/ground_truth":
                    truth.append(sample["data"])
    test.assertGreater(len(truth), 1000)
    # The paper's Figure 5 from the recording: executed trunk path against the MPC's predictions at the trigger
    # and at lift-off (deploy/plot).
    plots = os.path.join(out_dir, "plots")
    plot = subprocess.run([os.path.join(REPO, "deploy", "plot"), record_path, "--out", plots],
                          capture_output=True, text=True, timeout=120, check=False)
    test.assertEqual(plot.returncode, 0, plot.stderr[-2000:])
    figure = os.path.join(plots, "leap_prediction.png")
    test.assertTrue(os.path.exists(figure), "deploy/plot wrote no leap_prediction.png")
    print(f"  predicted vs executed CoM (Figure 5): {figure}")
    return scenario, s, truth, PlatformTop(scenario)


class PlatformTop:
    """The leap platform's top face (configs/terrain/leap_platform.yaml) and the scenario's plane for it."""

    def __init__(self, scenario):
        plane = scenario["terrain"]["planes"][1]
        with open(os.path.join(REPO, "configs", "terrain", "leap_platform.yaml"), encoding="utf-8") as f:
            box = next(b for b in yaml.safe_load(f)["surfaces"] if b["name"] == "platform")
        n = [float(v) for v in plane["normal"]]
        norm = math.sqrt(sum(v * v for v in n))
        self.normal = [v / norm for v in n]
        # The top face: centre, its half-length along the slope (the box's x size) and half-width (y) with 2 cm
        # to spare.
        self.centre = [float(box["center_m"][i]) + 0.5 * float(box["size_m"][2]) * self.normal[i] for i in range(3)]
        self.half_length = 0.5 * float(box["size_m"][0]) - 0.02
        self.half_width = 0.5 * float(box["size_m"][1]) - 0.02
        self.along = [self.normal[2], 0.0, -self.normal[0]]  # the slope direction (the platform is tilted about y)
        # A plane rising towards +x: the aligned trunk pitches nose-up (< 0).
        self.pitch = -math.atan2(-self.normal[0], self.normal[2])

    def check_foot(self, test, leg, foot):
        """A stance foot on the top face: within 4 cm of its plane and inside its extents."""
        d = [foot[i] - self.centre[i] for i in range(3)]
        height = sum(self.normal[i] * d[i] for i in range(3))
        test.assertLess(abs(height), 0.04, f"leg {leg} is {height:.3f} m off the platform's top face")
        offset = sum(self.along[i] * d[i] for i in range(3))
        test.assertLess(abs(offset), self.half_length, f"leg {leg} is {offset:.3f} m from the top face's centre")
        test.assertLess(abs(d[1]), self.half_width, f"leg {leg} is {d[1]:.3f} m from the platform's centre line")


def roll_pitch(quaternion):
    w, x, y, z = quaternion
    return (math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)),
            math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x)))))


class Leap(unittest.TestCase):
    """Leap from the floor onto the platform 0.15 m higher tilted 15 deg (paper motion 3; the issue's range is
    0.15-0.25 m and 15-20 deg), then balance on it aligned with the plane (configs/scenarios/paper_leap.yaml). Judged
    on the simulator's ground truth (recorded): over the last 0.5 s the trunk is within 0.1 m (horizontally) of the
    leap target, its roll/pitch within 0.05 rad of the plane's, it stands still, and all four feet rest on the
    platform's top face; no fall, no safety event. In lockstep."""
    lockstep = True

    def composition(self, out_dir):
        return "paper_leap"

    def test_leap_onto_the_tilted_platform(self):
        out_dir = tempfile.mkdtemp(prefix="tvmpc-e2e-paper_leap-variant-")
        scenario, _, truth, top = run_leap_scenario(self, self.composition(out_dir), "paper_leap", self.lockstep)
        leap = next(p["leap"] for p in scenario["phases"] if p.get("mode") == "leap")
        target = [float(v) for v in leap["position_m"]]
        for g in truth[-250:]:  # the last 0.5 s (2 ms ticks)
            p = g["position"]
            self.assertLess(math.hypot(p[0] - target[0], p[1] - target[1]), 0.1,
                            f"trunk at {p[0]:.3f}, {p[1]:.3f} m, target {target[0]:.3f}, {target[1]:.3f} m")
            roll, pitch = roll_pitch(g["quaternion"])
            self.assertLess(abs(roll), 0.05)
            self.assertLess(abs(pitch - top.pitch), 0.05, f"pitch {pitch:.3f} rad, plane {top.pitch:.3f} rad")
            self.assertLess(math.sqrt(sum(v * v for v in g["velocity_world"])), 0.1, "not standing still")
            for leg in range(4):
                top.check_foot(self, leg, g["foot_position_world"][3 * leg:3 * leg + 3])
                self.assertEqual(g["contact"][leg], 1, f"leg {leg} not in contact")


class LeapThenTrot(unittest.TestCase):
    """Leap onto the platform as in Leap and trot on from the landing without a stop
    (configs/scenarios/paper_leap_trot.yaml: the leap phase ends with the planner's landing stance and the next
    phase is a 0.2 m/s trot across the platform, then a trot in place). Judged on the ground truth: no fall or
    safety event; the trunk moved across the platform within 20 % of the commanded distance (the integral of the
    commanded speed over the trot and its ramp-down) and stayed on the platform; over the last 0.5 s its roll and
    its pitch relative to the plane within 0.05 rad, speed below 0.2 m/s (trotting in place), every stance foot on
    the platform's top face."""

    def test_leap_then_trot_across_the_platform(self):
        scenario, _, truth, top = run_leap_scenario(self, "paper_leap", "paper_leap_trot", True)
        phases = {p["name"]: p for p in scenario["phases"]}
        trot, stop = phases["trot_across_platform"], phases["stop"]
        speed = float(trot["velocity_body_m_s"][1])
        commanded = speed * (float(trot["duration_s"]) - 0.5 * float(trot["ramp_s"])) + 0.5 * speed * float(stop["ramp_s"])
        landed = next(i for i, g in enumerate(truth) if g["position"][0] > 0.3)  # the trunk is over the platform
        y_landing = truth[landed]["position"][1]
        final = truth[-1]["position"]
        moved = final[1] - y_landing
        print(f"  moved {moved:.3f} m across the platform (commanded {commanded:.3f} m), final trunk at "
              f"{final[0]:.3f}, {final[1]:.3f}, {final[2]:.3f} m")
        self.assertLess(abs(moved - commanded) / commanded, 0.2)
        for g in truth[-250:]:
            roll, pitch = roll_pitch(g["quaternion"])
            self.assertLess(abs(roll), 0.05)
            self.assertLess(abs(pitch - top.pitch), 0.05, f"pitch {pitch:.3f} rad, plane {top.pitch:.3f} rad")
            self.assertLess(math.sqrt(sum(v * v for v in g["velocity_world"])), 0.2)
            for leg in range(4):
                if g["contact"][leg]:
                    top.check_foot(self, leg, g["foot_position_world"][3 * leg:3 * leg + 3])


class LeapRealtime(Leap):
    """The same leap with the simulator in real time (nothing waits for the controllers) and the planner on its
    ordinary 26 ms late-solve budget: its 32-step horizon is solved by the stage-wise Riccati interior point in
    well under a millisecond (docs/mpc.md), where the condensed solver needed a lockstep-only 200 ms budget. Run
    with the real-time settings of tvmpc_launch.variants.RT_SCHED, as TrotRealtime; same judgement as Leap."""
    lockstep = False

    def composition(self, out_dir):
        return variants.write_variant("paper_leap", REPO, out_dir, realtime=variants.RT_SCHED)

class PaperConfigs(unittest.TestCase):
    """The configs the paper compositions use instead of the services' own differ from them in exactly the
    documented keys (configs/wbc_terrain.yaml, configs/wbc_leap.yaml), and the slope compositions' simulator override."""

    def test_wbc_terrain_changes_the_tilt_limit_only(self):
        base, derived = load("wbc_with_planner.yaml"), load("wbc_terrain.yaml")
        self.assertEqual(differences(base, derived), ["safety.max_tilt_rad"])
        self.assertEqual(derived["safety"]["max_tilt_rad"], 0.8)

    def test_mpc_planner_slope_changes_position_memory_velocity_weight_and_blend_only(self):
        base, derived = load("mpc_planner.yaml"), load("mpc_planner_slope.yaml")
        self.assertEqual(differences(base, derived),
                         ["max_position_error_m", "tv_mpc.reference_blend", "tv_mpc.weights"])
        self.assertEqual(derived["tv_mpc"]["weights"], {"velocity": [20.0, 20.0, 1.0]})

    def test_mpc_planner_estimated_changes_the_terrain_source_only(self):
        base, derived = load("mpc_planner.yaml"), load("mpc_planner_estimated.yaml")
        self.assertEqual(differences(base, derived), ["terrain_source"])
        self.assertEqual(derived["terrain_source"], "estimated")

    def test_wbc_leap_adds_the_flight_section_only(self):
        base, derived = load("wbc_with_planner.yaml"), load("wbc_leap.yaml")
        self.assertEqual(differences(base, derived), ["leap_flight"])
        self.assertTrue(derived["leap_flight"]["joint_space"])

    def test_slope_compositions_change_the_simulator_start_yaw_only(self):
        # The shipped simulator config with one override (no near-copy of the file): 45 deg, up the diagonal slope.
        for name in ("paper_slope25", "paper_slope20", "paper_slope20_estimated"):
            with open(os.path.join(REPO, "deploy", "compositions", name + ".yaml"), encoding="utf-8") as f:
                sim = next(p for p in yaml.safe_load(f)["processes"] if p["name"] == "sim_bridge")
            self.assertEqual(sim["config"], "configs/sim_bridge.yaml", name)
            self.assertEqual(sim["set"], {"initial.yaw_rad": 0.785398}, name)


if __name__ == "__main__":
    unittest.main(verbosity=2)
