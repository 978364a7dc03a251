#!/usr/bin/env python3
"""The paper's terrain and body-roll motions on the whole Simbody stack over DDS (issue 9): each
composition deploy/compositions/paper_<name>.yaml in lockstep with its scenario, asserted on the
commander's summary: success, no fall, and the tracking bounds stated per class (orientation RMS
against the plane-aligned or commanded roll/pitch, body-frame velocity RMS against the command,
distance against the integral of the commanded speed). Select one class per CTest entry:
test_paper.py Slope25, Slope20, Slope20Estimated, VValley35, Roll30, FastTurn, Leap, PaperConfigs."""

import unittest

from e2e_support import run_scenario
from test_configs import differences, load


class PaperCase(unittest.TestCase):
    composition = ""
    # Bounds (each class states its own): RMS of the roll/pitch error [rad], of the body-frame
    # horizontal velocity error [m/s], and |distance - commanded| / commanded.
    max_rms_orientation_rad = 0.0
    max_rms_velocity_m_s = 0.0
    max_distance_error_fraction = 0.0  # None: not checked (the class checks its own distance)
    max_mean_lateral_drift_m = None     # None: not checked

    def run_and_check(self):
        s = run_scenario(self, self.composition, self.composition, timeout_s=300)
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
    """Trot up, across and down the 25 deg slope (mu 0.6), body aligned to the plane. The summary's
    distance is the net displacement, in which up and down cancel: the speed in each direction is
    bounded through the body-frame velocity RMS, and the net displacement must be the across leg's.
    Not met (known_failing): going up, the TV-MPC plans every stance force at the pyramid corner (0.59 of
    f_n against tan 25 deg = 0.47 needed to stand) and the feet slip (docs/results.md)."""
    composition = "paper_slope25"
    max_rms_orientation_rad = 0.08
    max_rms_velocity_m_s = 0.12
    max_distance_error_fraction = None

    def test_up_across_down(self):
        s = self.run_and_check()
        # The across leg: 0.3 m/s for 3 s with a 0.5 s ramp (0.825 m along the plane), +-30 %.
        self.assertGreater(s["distance_m"], 0.58)
        self.assertLess(s["distance_m"], 1.3)


class Slope20(Slope25):
    """The same motion on a 20 deg slope (mu 0.6, laid and started like the 25 deg one): the steepest slope the trot
    holds in this stack (docs/results.md). Measured: velocity RMS 0.061-0.062 m/s, orientation RMS 0.015-0.016 rad."""
    composition = "paper_slope20"
    max_rms_orientation_rad = 0.04
    max_rms_velocity_m_s = 0.09


class Slope20Estimated(Slope25):
    """Slope20 with the plane from the estimator's stance-feet fit only (planner terrain_source estimated, body aligned
    to the estimated plane); the orientation error is still taken against the true plane. Measured: velocity RMS
    0.093-0.094 m/s, orientation RMS 0.038-0.040 rad (the fit lags the trunk by a few stance phases)."""
    composition = "paper_slope20_estimated"
    max_rms_orientation_rad = 0.06
    max_rms_velocity_m_s = 0.12


class VValley35(PaperCase):
    """Trot 5 s along the 35 deg V valley (mu 0.5 < tan 35 deg), body level, per-foot planes."""
    composition = "paper_v_valley35"
    max_rms_orientation_rad = 0.08
    max_rms_velocity_m_s = 0.12
    max_distance_error_fraction = 0.3
    max_mean_lateral_drift_m = 0.1

    def test_trot_along_the_valley(self):
        self.run_and_check()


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


class Leap(unittest.TestCase):
    """Leap from the floor onto the platform 0.2 m higher tilted 20 deg (paper motion 3): the target CoM
    is 0.29 m above the plane point (0.5, 0, 0.2), 0.40 m ahead of the start; then balance on it.
    Not met yet (known_failing): the push-off is torque/speed limited, the legs' swing in flight pitches
    the trunk nose-down (the SRBM has no leg inertia), and the landing fails (docs/results.md)."""

    def test_leap_onto_the_tilted_platform(self):
        s = run_scenario(self, "paper_leap", "paper_leap", timeout_s=300)
        self.assertTrue(s["completed"], f"scenario did not complete: {s['end_reason']}")
        self.assertEqual(s["falls"], 0, f"fell at {s['first_fall_time_s']:.2f} s")
        self.assertLess(abs(s["distance_m"] - 0.40), 0.1, f"moved {s['distance_m']:.2f} m of 0.40 m")
        self.assertTrue(s["success"])


class PaperConfigs(unittest.TestCase):
    """The configs the paper compositions use instead of the services' own differ from them in exactly the
    documented keys (configs/wbc_terrain.yaml, configs/sim_bridge_slope25.yaml)."""

    def test_wbc_terrain_changes_tilt_limit_and_mu_only(self):
        base, derived = load("wbc_with_planner.yaml"), load("wbc_terrain.yaml")
        self.assertEqual(differences(base, derived), ["balance.mu", "safety.max_tilt_rad"])
        self.assertEqual(derived["safety"]["max_tilt_rad"], 0.8)
        self.assertEqual(derived["balance"]["mu"], 0.42)  # 0.6 / sqrt(2), to two digits

    def test_mpc_planner_estimated_changes_the_terrain_source_only(self):
        base, derived = load("mpc_planner.yaml"), load("mpc_planner_estimated.yaml")
        self.assertEqual(differences(base, derived), ["terrain_source"])
        self.assertEqual(derived["terrain_source"], "estimated")

    def test_sim_bridge_slope25_changes_the_start_yaw_only(self):
        base, derived = load("sim_bridge.yaml"), load("sim_bridge_slope25.yaml")
        self.assertEqual(differences(base, derived), ["initial.yaw_rad"])
        self.assertAlmostEqual(derived["initial"]["yaw_rad"], 0.785398, places=6)  # 45 deg: up the diagonal slope


if __name__ == "__main__":
    unittest.main(verbosity=2)
