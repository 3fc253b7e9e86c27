"""`tactus scenario --lcmlog`: a lockstep run recorded as an LCM log, read back with
tactus.log: a status row per status period of the run's sim time (lcm.status_rate_hz, 100 Hz),
the run's events and acks, its plans whole, and sim-time stamps.

  python scenario_lcmlog_test.py TACTUS_CLI SCENARIO
"""
import json
import subprocess
import sys
import tempfile
import unittest
import pathlib

import lcm
import tactus.log

TACTUS_CLI, SCENARIO = sys.argv[1], sys.argv[2]


class ScenarioLcmlog(unittest.TestCase):
    def test_a_lockstep_run_reads_back(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = pathlib.Path(tmp) / "run.lcmlog"
            run = subprocess.run([TACTUS_CLI, "--json", "scenario", SCENARIO, "--seed", "1",
                                  "--lcmlog", str(path)], capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stderr[-2000:])
            summary = json.loads(run.stdout)
            self.assertRegex(run.stderr, r"scenario: LCM log .*, \d+ messages")
            frames = tactus.log.read_log(path)
            stamps = [e.timestamp for e in lcm.EventLog(str(path), "r")]
        sim_s = summary["sim_time_s"]
        status = frames.status
        self.assertAlmostEqual(len(status), sim_s * 100.0, delta=2)
        self.assertEqual(stamps, sorted(stamps))
        self.assertLessEqual(stamps[-1], sim_s * 1e6 + 1e4)
        self.assertEqual(status.state.iloc[-1], summary["final_state"])
        self.assertTrue(frames.events.text.str.contains("acquired: closed and lifted").any())
        self.assertTrue(frames.acks.accepted.all(), frames.acks[~frames.acks.accepted])
        self.assertGreater(len(frames.commands), 0)
        self.assertNotIn("incomplete plans", frames.other)
        self.assertIn("acquire", set(frames.trajectories.kind))
        # With every status: the estimate, the skill, the simulator's truth, tick for tick.
        for name in ("objects", "skills", "truth"):
            frame = getattr(frames, name)
            self.assertEqual(list(frame.tick), list(status.tick), name)
        self.assertEqual(frames.other, {})
        self.assertTrue({"approach", "close", "lift"} <=
                        set(frames.skills.phase[frames.skills.skill == "acquire"]))
        held = frames.objects[frames.objects.holding]
        self.assertGreater(len(held), 0)
        last_est, last_true = frames.objects.iloc[-1], frames.truth.iloc[-1]
        for axis in "xyz":  # the hand's centre estimate against the truth, 1 cm
            self.assertAlmostEqual(last_est[f"obj_{axis}_m"], last_true[f"obj_{axis}_m"], delta=0.01)
        for f in range(1, 5):  # no contact point where the pads feel nothing
            off = frames.objects[~frames.objects[f"in_contact{f}"]]
            self.assertTrue(off[f"contact{f}_x_m"].isna().all(), f)
        # The same log as a report folder (as --report makes from a run): pads, joints, states.
        with tempfile.TemporaryDirectory() as tmp:
            index = tactus.log.write_report(frames, tmp, "acquire_ball")
            page = index.read_text()
            self.assertIn("recorded", page)
            self.assertIn("Pad voltages", page)
            for png in ("pads.png", "joints.png", "states.png", "timing.png"):
                self.assertGreater((pathlib.Path(tmp) / png).stat().st_size, 5000, png)
            self.assertFalse((pathlib.Path(tmp) / "object.png").exists())  # no ground truth
            self.assertEqual(sum(1 for _ in open(pathlib.Path(tmp) / "trajectory.csv")) - 1,
                             len(status))
        print(f"{len(status)} status rows over {sim_s:.2f} s of sim time, {len(frames.events)} "
              f"events, {frames.trajectories.plan_id.nunique()} plans, {len(stamps)} messages")


if __name__ == "__main__":
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(ScenarioLcmlog)
    sys.exit(0 if unittest.TextTestRunner(verbosity=2).run(suite).wasSuccessful() else 1)
