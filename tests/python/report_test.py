"""The report a person reads: `tactus scenario FILE --report DIR` on a short rotation with
regrasps. The human summary gives the rotation about the commanded axis in degrees, progress
is by simulated time and never goes back, the key frames come in the order they were drawn
(start first, end last) from the close camera, every time plot has the phases to band it,
identical fingers share a panel, and no contact point sits off the ball.

A sweep with --report gets its aggregate figure and page.

  python report_test.py TACTUS_CLI SCENARIO SWEEP_SCENARIO
"""
import json
import math
import pathlib
import re
import subprocess
import sys
import tempfile
import unittest

from tactus import report

TACTUS_CLI, SCENARIO, SWEEP_SCENARIO = sys.argv[1], sys.argv[2], sys.argv[3]


class Report(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = pathlib.Path(cls.tmp.name) / "report"
        cls.result = subprocess.run([TACTUS_CLI, "scenario", SCENARIO, "--report", str(cls.dir)],
                                 capture_output=True, text=True)
        cls.summary = json.loads((cls.dir / "summary.json").read_text())

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_run_completed(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr[-2000:])
        self.assertEqual(self.summary["outcome"], "completed")

    def test_the_human_summary_gives_the_rotation_about_the_axis_in_degrees(self):
        m = re.search(r"rotation (-?[\d.]+)° about \(0, 0, 1\) \(net ([\d.]+)°\)", self.result.stdout)
        self.assertIsNotNone(m, self.result.stdout)
        about = math.degrees(self.summary["object"]["rotation_about_axis_rad"])
        self.assertAlmostEqual(float(m.group(1)), about, delta=0.01)
        self.assertGreater(abs(float(m.group(1))), 20.0)  # it turned, about the axis

    def test_progress_is_by_simulated_time_and_never_goes_back(self):
        pct = [int(p) for p in re.findall(r"^scenario: \[ *[\d.]+ s\] +(\d+)% ", self.result.stderr,
                                          re.M)]
        self.assertGreater(len(pct), 5)
        self.assertEqual(pct, sorted(pct), pct)
        self.assertEqual(pct[-1], 100)
        # The rotate step moves the percentage while it runs, not only when it ends.
        during = [p for p in pct if 0 < p < 100]
        self.assertGreater(len(set(during)), 3, pct)

    def test_key_frames_in_the_order_drawn_from_the_close_camera(self):
        index = json.loads((self.dir / "frames" / "frames.json").read_text())
        self.assertEqual(index[0]["label"], "start")
        self.assertEqual(index[-1]["label"], "end")
        self.assertEqual({e["camera"] for e in index}, {"finger1"})  # the close view by default
        times = [e["time_s"] for e in index]
        self.assertEqual(times, sorted(times))
        page = (self.dir / "index.html").read_text()
        shown = re.findall(r"<img src='frames/([^']+)'>", page)
        self.assertEqual(shown, [e["file"] for e in index])
        self.assertEqual(report.key_frames(str(self.dir / "frames")), shown)

    def test_every_time_plot_can_band_the_phases(self):
        c = report.read_csv(self.dir / "trajectory.csv")
        spans = report.phase_spans(c)
        labels = [label for _, _, label in spans]
        for phase in ("approach", "close", "lift", "step", "regrasp back-off"):
            self.assertIn(phase, labels)
        self.assertLess(labels.index("lift"), labels.index("step"))
        starts = [t0 for t0, _, _ in spans]
        self.assertEqual(starts, sorted(starts))
        for t0, t1, _ in spans:
            self.assertLessEqual(t0, t1)

    def test_identical_fingers_share_a_panel_and_different_ones_do_not(self):
        t = [0.0, 1.0, 2.0]
        c = {"time_s": t}
        for f in range(1, 5):
            for k in range(1, 7):
                c[f"pad{f}_{k}_v"] = [0.1 * k, 0.2 * k, 0.3 * k]
        self.assertEqual(report.finger_groups(c, "pad{f}_{k}_v", 0.05), [[1, 2, 3, 4]])
        c["pad3_2_v"] = [0.2, 1.5, 0.6]
        self.assertEqual(report.finger_groups(c, "pad{f}_{k}_v", 0.05), [[1, 2, 4], [3]])

    def test_no_contact_point_off_the_ball(self):
        c = report.read_csv(self.dir / "trajectory.csv")
        r_o = self.summary["object"]["radius_m"]
        for f in range(1, 5):
            for i, touching in enumerate(c[f"contact{f}"]):
                p = [c[f"contact{f}_o{a}_m"][i] for a in "xyz"]
                if touching == 1.0:
                    self.assertAlmostEqual(math.dist(p, (0, 0, 0)), r_o, delta=0.005,
                                           msg=f"finger {f} at {c['time_s'][i]} s")
                else:
                    self.assertTrue(all(math.isnan(x) for x in p))


class SweepReport(unittest.TestCase):
    def test_a_sweep_gets_its_aggregate_figure_and_page(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = subprocess.run([TACTUS_CLI, "sweep", SWEEP_SCENARIO, "--seeds", "1-2",
                                  "--jobs", "2", "--out", tmp, "--report", "--quiet"],
                                 capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stderr[-2000:])
            out = pathlib.Path(tmp)
            self.assertGreater((out / "sweep.png").stat().st_size, 5000)
            page = (out / "index.html").read_text()
            self.assertIn("<img src='sweep.png'>", page)
            self.assertEqual(page.count("<a href='seed-"), 2)  # a row per run, its summary


if __name__ == "__main__":
    loader = unittest.defaultTestLoader
    suite = unittest.TestSuite([loader.loadTestsFromTestCase(Report),
                                loader.loadTestsFromTestCase(SweepReport)])
    sys.exit(0 if unittest.TextTestRunner(verbosity=2).run(suite).wasSuccessful() else 1)
