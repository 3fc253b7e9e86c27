"""The Python client against a real tactusd over UDP multicast (run by
tests/apps/python_client_test.sh inside a private network namespace, with lcm-logger
recording): enable, acquire, a 30 deg rotate and release with the lease kept by the client,
a refusal raised with its code, e-stop, a client closed mid-motion (the daemon stops within
its lease and holds), and the log of it all read back as DataFrames.

  python client_e2e_test.py URL LCMLOG TACTUS_CLI session|log
"""
import json
import subprocess
import sys
import time
import unittest

import lcm
import tactus
import tactus.log

URL, LCMLOG, TACTUS_CLI, PART = sys.argv[1:5]


class ClientEndToEnd(unittest.TestCase):
    def test_1_names_match_the_daemons(self):
        # The CLI lists its kinds when given an unknown one: the client's table is the same.
        out = subprocess.run([TACTUS_CLI, "send", "no-such-kind", "--lcm-url", URL],
                             capture_output=True, text=True).stderr
        listed = out.split("(one of: ", 1)[1].split(")", 1)[0].split(", ")
        self.assertEqual(listed, tactus.COMMAND_KINDS[1:])

    def test_2_a_session_with_the_lease_kept(self):
        with tactus.Client(URL) as hand:
            self.assertEqual(hand.status().state, "disabled")
            self.assertTrue(hand.enable().accepted)
            s = hand.acquire(wait_s=60)
            self.assertEqual(s.state, "idle", s.fault_text)
            # A bad command raises with the daemon's code and reason; nothing moved.
            with self.assertRaises(tactus.CommandRefused) as refused:
                hand.move([9.0] * 6)
            self.assertEqual(refused.exception.code, 4)
            self.assertEqual(refused.exception.code_name, "out_of_range")
            self.assertIn("joints[0][0] = 9 rad", refused.exception.reason)
            # 30 deg in the daemon's steps (max_step 0: its manipulate.max_step_deg).
            s = hand.rotate(axis=(0, 0, 1), angle_deg=30, wait_s=120)
            self.assertEqual(s.state, "idle", s.fault_text)
            self.assertTrue(any("moving -> idle: rotation complete" in e.text
                                for e in hand.events()), [e.text for e in hand.events()])
            self.assertFalse(any("lease lost" in e.text for e in hand.events()))
            s = hand.release(wait_s=60)
            self.assertEqual(s.state, "idle", s.fault_text)
            hand.estop()
            s = hand.wait_for(state="fault", timeout_s=3)
            self.assertIn("e-stop", s.fault_names)
            with self.assertRaises(tactus.CommandRefused) as refused:
                hand.acquire()
            self.assertEqual(refused.exception.code, 10)  # fault latched
            self.assertTrue(hand.reset().accepted)
            hand.wait_for(state="idle", timeout_s=3)

    def test_3_closing_the_client_mid_motion_stops_within_the_lease(self):
        hand = tactus.Client(URL)
        watcher = tactus.Client(URL)
        try:
            hand.acquire(wait=False)
            watcher.wait_for(state="moving", timeout_s=3)
            time.sleep(0.5)  # heart-beating: still moving
            self.assertEqual(watcher.status().state, "moving")
            hand.close()
            closed = time.monotonic()
            event = watcher.wait_for(event="lease lost", timeout_s=2)
            self.assertIn("moving -> stopping: lease lost: no heartbeat", event.text)
            # the lease (0.25 s) plus one status period (50 ms) and the LCM hop
            self.assertLess(time.monotonic() - closed, 0.45)
            watcher.wait_for(state="holding", timeout_s=3)
        finally:
            hand.close()
            watcher.close()



class TheLogReadsBack(unittest.TestCase):
    """After the session, with tactusd and lcm-logger stopped: the whole log as DataFrames."""

    def test_the_log_reads_back(self):
        frames = tactus.log.read_log(LCMLOG)
        status = frames.status
        # Every status in the log is a row, and the daemon published them at its configured
        # lcm.status_rate_hz (100 Hz) within 2 %: one every 10 ticks of 1 ms.
        raw = sum(1 for e in lcm.EventLog(LCMLOG, "r") if e.channel == "TACTUS_STATUS")
        self.assertEqual(len(status), raw)
        span_s = (status.tick.iloc[-1] - status.tick.iloc[0]) / 1000.0
        rate_hz = (len(status) - 1) / span_s
        self.assertAlmostEqual(rate_hz, 100.0, delta=2.0)
        self.assertEqual(list(status.columns[:4]), ["time_s", "state", "faults", "q1_1_rad"])
        self.assertIn("moving", set(status.state))
        self.assertTrue((frames.events.text == "idle -> moving: rotate").any())
        self.assertTrue(((frames.acks.kind == "move") & (frames.acks.code == 4)).any())
        self.assertGreater(len(frames.commands), len(frames.acks) / 2)
        # Every released plan on TACTUS_TRAJECTORY, whole: the 30 deg rotation's samples span
        # what the daemon took to stream it (from its events), each message under 60 KiB.
        plans = frames.trajectories
        self.assertNotIn("incomplete plans", frames.other)
        rotate = plans[plans.kind == "rotate"]
        self.assertGreaterEqual(rotate.plan_id.nunique(), 1)
        for _, plan in rotate.groupby("plan_id"):
            self.assertEqual(list(plan["sample"]), list(range(len(plan))))
        streamed = rotate.groupby("plan_id").t_s.max().sum()
        start = frames.events[frames.events.text == "idle -> moving: rotate"].time_s.iloc[0]
        end = frames.events[frames.events.text == "moving -> idle: rotation complete"].time_s.iloc[0]
        self.assertLessEqual(streamed, end - start + 0.5)
        self.assertGreater(streamed, 0.5 * (end - start))
        self.assertTrue({"acquire", "move"} <= set(plans.kind), set(plans.kind))  # release plans moves
        sizes = [len(e.data) for e in lcm.EventLog(LCMLOG, "r") if e.channel == "TACTUS_TRAJECTORY"]
        self.assertLessEqual(max(sizes), 60 * 1024)
        print(f"log: {plans.plan_id.nunique()} plans in {len(sizes)} messages (largest "
              f"{max(sizes)} B), the rotation {len(rotate)} samples over {streamed:.1f} s")
        print(f"log: {len(status)} status rows over {span_s:.1f} s ({rate_hz:.2f} Hz), {len(frames.events)} events, "
              f"{len(frames.acks)} acks, {len(frames.commands)} commands")


if __name__ == "__main__":
    part = {"session": ClientEndToEnd, "log": TheLogReadsBack}[PART]
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(part)
    sys.exit(0 if unittest.TextTestRunner(verbosity=2).run(suite).wasSuccessful() else 1)
