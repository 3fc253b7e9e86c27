"""tactus-view's log source: a lockstep run's LCM log replayed to any time, forward and back,
gives the bus as it was then; and `tactus-view --log` starts, serves and stops.

  python view_log_test.py TACTUS_CLI SCENARIO SOURCE_DIR
"""
import pathlib
import socket
import subprocess
import sys
import tempfile
import unittest

from tactus.view import Bench, LogCursor

TACTUS_CLI, SCENARIO, SOURCE = sys.argv[1], sys.argv[2], sys.argv[3]


class ViewLog(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.log = pathlib.Path(cls.tmp.name) / "run.lcmlog"
        subprocess.run([TACTUS_CLI, "scenario", SCENARIO, "--quiet", "--lcmlog", str(cls.log)],
                       check=True, stdout=subprocess.DEVNULL)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_seeking_gives_the_bus_as_it_was(self):
        cursor = LogCursor(self.log)
        self.assertGreater(cursor.duration_s, 3.0)
        late = cursor.seek(cursor.duration_s)
        self.assertAlmostEqual(late.status.sim_time, cursor.duration_s, delta=0.02)
        self.assertTrue(late.object.holding)  # the acquire is over: the ball is held
        early = cursor.seek(0.5)  # back: replayed from the start
        self.assertLessEqual(early.status.sim_time, 0.5)
        self.assertFalse(early.object.holding)
        again = cursor.seek(cursor.duration_s)
        self.assertEqual(again.status.tick, late.status.tick)
        self.assertEqual(again.messages, late.messages)

    def test_the_pads_sit_on_the_tip_ball(self):
        bench = Bench(SOURCE)
        import numpy as np
        X = np.eye(4)
        for p in bench.pad_points(X, 0):
            centre = X[:3, 3] - bench.tip_radius[0] * X[:3, 0]
            self.assertAlmostEqual(float(np.linalg.norm(p - centre)), bench.tip_radius[0], places=9)
        self.assertAlmostEqual(bench.pad_force_n(9.0), 13.26, delta=0.01)  # saturation, N

    def test_tactus_view_serves_a_log(self):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            port = s.getsockname()[1]
        view = pathlib.Path(sys.executable).parent / "tactus-view"
        run = subprocess.run([str(view), "--log", str(self.log), "--port", str(port),
                              "--data-dir", SOURCE, "--exit-after-s", "3"],
                             capture_output=True, text=True, timeout=60)
        self.assertEqual(run.returncode, 0, run.stderr[-2000:])
        self.assertIn(f"http://127.0.0.1:{port} (log ", run.stdout)


if __name__ == "__main__":
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(ViewLog)
    sys.exit(0 if unittest.TextTestRunner(verbosity=2).run(suite).wasSuccessful() else 1)
