"""`tactus scenario FILE --mcap`: a lockstep run as MCAP with Foxglove schemas, read back
with the mcap reader: every topic with its schema, as many messages as the run's LCM log has
on the channel each comes from, log times that never go back, and the object's last pose on
/tactus/object_truth the summary's final position.

  python mcap_test.py TACTUS_CLI SCENARIO
"""
import collections
import json
import pathlib
import subprocess
import sys
import tempfile
import unittest

import lcm
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory

TACTUS_CLI, SCENARIO = sys.argv[1], sys.argv[2]

TOPICS = {  # topic: (schema name, the LCM channel it comes from, messages per LCM message)
    "/tactus/status": ("", "TACTUS_STATUS", 1),
    "/tactus/skill": ("", "TACTUS_SKILL", 1),
    "/tactus/object": ("foxglove.PoseInFrame", "TACTUS_OBJECT", 1),
    "/tactus/object_truth": ("foxglove.PoseInFrame", "TACTUS_SIM_TRUTH", 1),
    "/tactus/events": ("foxglove.Log", "TACTUS_EVENT", 1),
    "/tactus/scene": ("foxglove.SceneUpdate", None, None),
    "/tactus/plan": ("foxglove.SceneUpdate", None, None),
    "/tactus/arms": ("foxglove.SceneUpdate", None, None),
    "/tf": ("foxglove.FrameTransforms", None, None),
}


class Mcap(unittest.TestCase):
    def test_a_lockstep_run_as_mcap(self):
        with tempfile.TemporaryDirectory() as tmp:
            path, log = pathlib.Path(tmp) / "run.mcap", pathlib.Path(tmp) / "run.lcmlog"
            run = subprocess.run([TACTUS_CLI, "--json", "scenario", SCENARIO, "--quiet",
                                  "--mcap", str(path), "--lcmlog", str(log)],
                                 capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stderr[-2000:])
            summary = json.loads(run.stdout)
            lcm_counts = collections.Counter(e.channel for e in lcm.EventLog(str(log), "r"))
            counts, last_time, last_truth = collections.Counter(), {}, None
            with open(path, "rb") as f:
                reader = make_reader(f, decoder_factories=[DecoderFactory()])
                summary_mcap = reader.get_summary()
                schemas = {c.topic: summary_mcap.schemas[c.schema_id].name
                           for c in summary_mcap.channels.values()}
                for schema, channel, message, decoded in reader.iter_decoded_messages(
                        topics=["/tactus/object_truth"]):
                    last_truth = decoded
                f.seek(0)
                for schema, channel, message in make_reader(f).iter_messages():
                    counts[channel.topic] += 1
                    self.assertGreaterEqual(message.log_time, last_time.get(channel.topic, 0),
                                            channel.topic)
                    last_time[channel.topic] = message.log_time
        for topic, (schema, source, per) in TOPICS.items():
            self.assertIn(topic, schemas)
            if schema:
                self.assertEqual(schemas[topic], schema, topic)
            if source:
                self.assertEqual(counts[topic], lcm_counts[source] * per, topic)
        # /tf: the status's arm transforms, the estimate's and the truth's object frames.
        self.assertEqual(counts["/tf"], lcm_counts["TACTUS_STATUS"] + lcm_counts["TACTUS_OBJECT"] +
                         lcm_counts["TACTUS_SIM_TRUTH"])
        self.assertGreater(counts["/tactus/status"], 100)
        self.assertGreaterEqual(counts["/tactus/plan"], 1)  # the acquire's plans
        self.assertEqual(counts["/tactus/arms"], 1)  # the meshes, once
        final = summary["object"]["final_position_m"]
        got = last_truth.pose.position
        for axis, want in zip((got.x, got.y, got.z), final):
            self.assertAlmostEqual(axis, want, delta=1e-4)
        print(", ".join(f"{t} {n}" for t, n in sorted(counts.items())))


class Layout(unittest.TestCase):
    def test_the_shipped_layout_is_the_generated_one(self):
        record = pathlib.Path(sys.executable).parent / "tactus-record"
        out = subprocess.run([str(record), "--layout", "-"], capture_output=True, text=True,
                             check=True).stdout
        shipped = pathlib.Path(__file__).resolve().parents[2] / "config" / "foxglove" / "tactus.json"
        self.assertEqual(json.loads(out), json.loads(shipped.read_text()),
                         "regenerate it: tactus-record --layout config/foxglove/tactus.json")
        topics = {p["value"].split(".")[0] for p in _paths(json.loads(out))}
        self.assertLessEqual(topics, set(TOPICS))  # every plotted topic is recorded


def _paths(node):
    if isinstance(node, dict):
        if "value" in node and isinstance(node["value"], str):
            yield node
        for v in node.values():
            yield from _paths(v)
    elif isinstance(node, list):
        for v in node:
            yield from _paths(v)


if __name__ == "__main__":
    loader = unittest.defaultTestLoader
    suite = unittest.TestSuite([loader.loadTestsFromTestCase(Mcap),
                                loader.loadTestsFromTestCase(Layout)])
    sys.exit(0 if unittest.TextTestRunner(verbosity=2).run(suite).wasSuccessful() else 1)
