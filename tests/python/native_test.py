"""The in-process bindings (tactus.native) against independent checks and the CLI: FK of
IK's every solution gives the pose back; the Jacobian against finite differences of FK; a
fuzzy controller gives what `tactus fuzzy --json` gives; plans are `tactus manip`'s and do what
was asked (the ball turned by the angle, the rolling contact at its target); a scenario's
summary is the CLI's.

  python native_test.py TACTUS_CLI SOURCE_DIR
"""
import json
import math
import subprocess
import sys
import unittest

import numpy as np

from tactus.native import Arm, FuzzyController, Manipulation, TactusError, run_scenario

TACTUS_CLI, SOURCE = sys.argv[1], sys.argv[2]


class Native(unittest.TestCase):
    def test_ik_of_fk_gives_the_pose_back_on_every_branch(self):
        arm = Arm()
        rng = np.random.default_rng(7)
        for _ in range(50):
            q = rng.uniform(-1.2, 1.2, 6)
            X = arm.fk(q)
            solutions = arm.ik(X)
            self.assertGreaterEqual(len(solutions), 1)
            self.assertTrue(any(np.allclose(s["q"], q, atol=1e-9) for s in solutions), q)
            for s in solutions:
                np.testing.assert_allclose(arm.fk(s["q"]), X, atol=1e-9)

    def test_the_jacobian_is_the_derivative_of_fk(self):
        arm = Arm()
        q = np.array([0.1, 0.4, -0.3, 0.2, 0.5, -0.1])
        J = arm.jacobian(q)
        X = arm.fk(q)
        h = 1e-6
        for i in range(6):
            dq = np.zeros(6)
            dq[i] = h
            dX = (arm.fk(q + dq) - arm.fk(q - dq)) / (2 * h)
            W = dX @ np.linalg.inv(X)  # the spatial twist's matrix: [w]x and v
            twist = np.array([W[0, 3], W[1, 3], W[2, 3], W[2, 1], W[0, 2], W[1, 0]])
            self.assertTrue(np.allclose(twist, J[:, i], atol=1e-6) or
                            np.allclose(np.r_[twist[3:], twist[:3]], J[:, i], atol=1e-6),
                            (i, twist, J[:, i]))

    def test_a_fuzzy_controller_gives_what_the_cli_gives(self):
        c = FuzzyController("slip_ball")
        self.assertEqual(sorted(c.inputs), ["force", "x"])
        for force, x in [(0.5, 0.72), (2.0, 0.70), (3.5, 0.75)]:
            got = c.evaluate({"force": force, "x": x})
            cli = json.loads(subprocess.run(
                [TACTUS_CLI, "--json", "fuzzy", "--controller", "slip_ball", "--input",
                 f"force={force}V", "--input", f"x={x}m"], capture_output=True, text=True,
                check=True).stdout)
            for name, value in got.items():
                self.assertAlmostEqual(value, cli["outputs"][name], places=12)
        with self.assertRaises(KeyError):
            c.evaluate({"force": 1.0, "y": 0.7})

    def cli(self, *args):
        return json.loads(subprocess.run([TACTUS_CLI, "--json", *args], capture_output=True,
                                         text=True, check=True).stdout)

    def test_a_fixed_point_rotation_is_the_clis_and_turns_the_ball(self):
        plan = Manipulation().rotate([0, 0, 1], math.radians(10))
        cli = self.cli("manip", "rotate", "--angle-deg", "10")
        for key in ("kind", "samples", "sample_period_s", "released"):
            self.assertEqual(plan[key], cli[key], key)
        self.assertEqual(plan["check"]["status"], cli["check"]["status"])
        self.assertAlmostEqual(plan["contact_error"]["centre_m"], cli["contact_error"]["centre_m"],
                               places=12)
        self.assertTrue(plan["released"])
        self.assertEqual(len(plan["fingers"]), 4)
        for f in plan["fingers"]:
            self.assertEqual(f["q"].shape, (plan["samples"], 6))
            self.assertEqual(f["contact"].shape, (plan["samples"], 5))
        # The object's last pose is its first turned by 10 degrees about the palm's z.
        X0, X1 = plan["X_PO"][0], plan["X_PO"][-1]
        c, s = math.cos(math.radians(10)), math.sin(math.radians(10))
        Rz = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        np.testing.assert_allclose(X1[:3, :3], Rz @ X0[:3, :3], atol=1e-9)
        np.testing.assert_allclose(X1[:3, 3], X0[:3, 3], atol=1e-12)
        with self.assertRaises(ValueError):
            Manipulation().rotate([0, 0, 0], 0.1)

    def test_a_reconfiguration_is_the_clis_and_reaches_its_target(self):
        m = Manipulation(sample_period_s=0.05)
        plan = m.reconfigure(1, np.radians([0, 0, 0, 0, -5]))
        cli = self.cli("manip", "reconfigure", "--finger", "1", "--delta-deg", "0,0,0,0,-5",
                       "--sample-period-s", "0.05")
        self.assertEqual(plan["kind"], "reconfiguration")
        for key in ("samples", "released"):
            self.assertEqual(plan[key], cli[key], key)
        self.assertAlmostEqual(plan["final_contact_error"], cli["final_contact_error"], places=12)
        np.testing.assert_allclose(plan["target"], cli["target"], atol=1e-12)
        rolling = [f for f in plan["fingers"] if f["moving"]]
        self.assertEqual([f["finger"] for f in rolling], [1])
        # The planned contact ends at the target (within the plan's own error, rad), psi by -5 deg.
        x = rolling[0]["contact"]
        np.testing.assert_allclose(x[-1], plan["target"], atol=max(plan["final_contact_error"], 1e-6) + 1e-3)
        self.assertAlmostEqual(x[-1][4] - x[0][4], math.radians(-5), delta=1e-3)
        for f in plan["fingers"]:
            if not f["moving"]:
                np.testing.assert_array_equal(f["q"], np.repeat(f["q"][:1], len(f["q"]), axis=0))
        with self.assertRaises(ValueError):
            m.reconfigure(2, [0, 0, 0, 0, 0.1], fingers=[1, 3])

    def test_a_scenario_in_process_is_the_clis(self):
        scenario = f"{SOURCE}/config/scenarios/acquire_ball.yaml"
        ours = json.loads(run_scenario(scenario, seed=1))
        cli = json.loads(subprocess.run([TACTUS_CLI, "--json", "scenario", scenario, "--seed", "1"],
                                        capture_output=True, text=True, check=True).stdout)
        for key in ("outcome", "final_state", "sim_time_s", "max_pad_force_n"):
            self.assertEqual(ours[key], cli[key], key)
        with self.assertRaises(TactusError):
            run_scenario(f"{SOURCE}/config/scenarios/no_such_file.yaml")


if __name__ == "__main__":
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(Native)
    sys.exit(0 if unittest.TextTestRunner(verbosity=2).run(suite).wasSuccessful() else 1)
