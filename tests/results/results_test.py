#!/usr/bin/env python3
"""Tests of scripts/results.py: the cache key, the data files, and that the CI
guard fails on a changed result.

    tests/results/results_test.py TACTUS_BINARY
"""
import contextlib
import copy
import io
import json
import math
import os
import shutil
import subprocess
import struct
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import results  # noqa: E402

TACTUS = None
SCRIPT = os.path.join(ROOT, "scripts", "results.py")


def fake_binary(path, revision, code=b"code", debug=b"/work/a/src/x.cc"):
    """A minimal ELF64 file: .text and .rodata (with the revision field) and a build id
    are allocated, .debug_str and the section names are not."""
    field = revision.encode().ljust(results.REVISION_WIDTH, b"\0")
    sections = [(".text", 1, 0x6, code), (".rodata", 1, 0x2, results.REVISION_MARKER + field),
                (".note.gnu.build-id", 7, 0x2, os.urandom(36)), (".debug_str", 1, 0x0, debug)]
    names = b"\0" + b"".join(n.encode() + b"\0" for n, *_ in sections) + b".shstrtab\0"
    body, heads, name_off, off = b"", [bytes(64)], 1, 64
    for n, typ, flags, data in sections:
        heads.append(struct.pack("<IIQQQQIIQQ", name_off, typ, flags, 0x1000 + off, off, len(data), 0, 0, 1, 0))
        name_off += len(n) + 1
        body += data
        off += len(data)
    heads.append(struct.pack("<IIQQQQIIQQ", name_off, 3, 0, 0, off, len(names), 0, 0, 1, 0))
    shoff = off + len(names)
    header = bytearray(64)
    header[:6] = b"\x7fELF\x02\x01"
    struct.pack_into("<Q", header, 0x28, shoff)
    struct.pack_into("<HHH", header, 0x3A, 64, len(heads), len(heads) - 1)
    with open(path, "wb") as f:
        f.write(bytes(header) + body + names + b"".join(heads))


class BinaryHashTest(unittest.TestCase):
    def test_same_code_at_two_commits_hashes_the_same(self):
        with tempfile.TemporaryDirectory() as d:
            a, b, c = (os.path.join(d, n) for n in "abc")
            fake_binary(a, "988384c7998d")
            fake_binary(b, "0123456789ab-dirty")
            fake_binary(c, "988384c7998d", code=b"Code")
            self.assertEqual(results.binary_hash(a), results.binary_hash(b))
            self.assertNotEqual(results.binary_hash(a), results.binary_hash(c))

    def test_where_it_was_built_does_not_change_the_hash(self):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a"), os.path.join(d, "b")
            fake_binary(a, "988384c7998d", debug=b"/work/main/src/x.cc")
            fake_binary(b, "988384c7998d", debug=b"../src/x.cc and more")
            self.assertEqual(results.binary_hash(a), results.binary_hash(b))

    def test_a_file_that_is_not_elf_is_refused_by_name(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "tactus")
            with open(p, "wb") as f:
                f.write(b"#!/bin/sh\n" + results.REVISION_MARKER + bytes(results.REVISION_WIDTH))
            with self.assertRaises(SystemExit) as e:
                results.binary_hash(p)
            self.assertIn(p, str(e.exception))
            self.assertIn("ELF", str(e.exception))

    def test_the_real_binary_has_its_revision_field(self):
        h = results.binary_hash(TACTUS)
        self.assertEqual(len(h), 64)

    def test_a_key_changes_with_seed_options_and_inputs(self):
        e = {"scenario": "config/scenarios/acquire_ball.yaml", "options": {}}
        k = results.run_key("b", "i", e, 1)
        self.assertNotEqual(k, results.run_key("b", "i", e, 2))
        self.assertNotEqual(k, results.run_key("b", "j", e, 1))
        self.assertNotEqual(k, results.run_key("c", "i", e, 1))
        self.assertNotEqual(k, results.run_key("b", "i", {**e, "options": {"zero_offset_deg": 0.5}}, 1))


class FamiliesTest(unittest.TestCase):
    def test_the_shipped_families_load_and_every_family_has_a_guard(self):
        fams, tol, _ = results.load_families(os.path.join(ROOT, "results/families.yaml"))
        self.assertIn("table6_1", fams)
        for name, fam in fams.items():
            self.assertTrue(fam["guard"], name)
        self.assertGreater(tol["rotation_deg"], 0)

    def test_bad_files_are_refused_with_the_field(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", dir=ROOT, delete=False) as f:
            f.write("families:\n  x:\n    entries:\n      - {scenario: no/such.yaml}\n")
        try:
            p = subprocess.run([sys.executable, SCRIPT, "status", "--families", f.name],
                               capture_output=True, text=True)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("families.x.entries[0]", p.stderr)
            self.assertIn("no/such.yaml", p.stderr)
        finally:
            os.unlink(f.name)

    def test_aggregate_counts_and_quantiles(self):
        run = lambda s, err, dropped=False, outcome="completed": {
            "seed": s, "outcome": outcome, "wall_time_s": s, "sim_time_s": 10.0 * s,
            "success": {"passed": outcome == "completed" and not dropped and abs(err) < 5},
            "object": {"rotation_error_rad": math.radians(err), "dropped": dropped}}
        a = results.aggregate([run(1, 1.0), run(2, -2.0), run(3, 7.0, dropped=True),
                               run(4, 0.5, outcome="failed")], 5)
        self.assertEqual((a["seeds"], a["measured"], a["successes"]), (5, 4, 2))
        self.assertEqual((a["dropped"], a["completed_held"], a["faulted"]), (1, 2, 1))
        # Errors over the runs that completed and held the ball: seeds 1 and 2.
        self.assertEqual(a["error_deg"]["n"], 2)
        self.assertAlmostEqual(a["error_deg"]["max"], 1.0)
        self.assertAlmostEqual(a["error_deg"]["min"], -2.0)
        self.assertAlmostEqual(a["error_deg"]["abs_median"], 1.0)
        self.assertEqual(a["wall_time_s"]["total"], 10)


class VariantAndShardTest(unittest.TestCase):
    def test_a_patch_makes_a_variant_that_still_finds_its_config(self):
        self.assertEqual(results.merged({"a": 1, "sim": {"x": 1, "y": 2}, "steps": [1, 2]},
                                        {"sim": {"y": 3}, "steps": [9]}),
                         {"a": 1, "sim": {"x": 1, "y": 3}, "steps": [9]})
        entry = {"family": "f", "id": "e", "scenario": "config/scenarios/rotate_ball_z_90.yaml",
                 "patch": {"sim": {"object_mass_kg": 2}}, "options": {}}
        with tempfile.TemporaryDirectory() as d:
            path = results.scenario_file(entry, d)
            with open(path) as f:
                doc = results.yaml.safe_load(f)
            self.assertEqual(doc["sim"]["object_mass_kg"], 2)
            self.assertTrue(os.path.isfile(doc["daemon_config"]), doc["daemon_config"])
        k = results.run_key("b", "i", entry, 1)
        self.assertNotEqual(k, results.run_key("b", "i", {**entry, "patch": {"sim": {"object_mass_kg": 3}}}, 1))

    def test_a_config_patch_runs_on_a_patched_copy_of_config(self):
        entry = {"family": "f", "id": "e", "scenario": "config/scenarios/table6_1/trial3_rotate_z_pcwf.yaml",
                 "patch": None, "options": {},
                 "config_patch": {"manipulation.yaml": {"sampling": {"fixed_point_no_rolling": False}}}}
        with tempfile.TemporaryDirectory() as d:
            with open(results.scenario_file(entry, d)) as f:
                doc = results.yaml.safe_load(f)
            daemon = doc["daemon_config"]
            self.assertTrue(daemon.startswith(d) and os.path.isfile(daemon), daemon)
            root = os.path.dirname(daemon)
            with open(os.path.join(root, "manipulation.yaml")) as f:
                m = results.yaml.safe_load(f)
            self.assertIs(m["sampling"]["fixed_point_no_rolling"], False)
            self.assertIn("hold_theta6", m["sampling"])  # the rest of the file kept
            self.assertFalse(os.path.exists(os.path.join(root, "scenarios")))
            # The copy's relative paths (testbed.yaml's ../models/...) still hold.
            self.assertTrue(os.path.isfile(os.path.join(root, "..", "models", "puma560.urdf")))
            with open(os.path.join(ROOT, "config", "manipulation.yaml")) as f:
                self.assertIs(results.yaml.safe_load(f)["sampling"]["fixed_point_no_rolling"], True)
        k = results.run_key("b", "i", entry, 1)
        self.assertNotEqual(k, results.run_key("b", "i", {**entry, "config_patch": None}, 1))

    def test_a_config_patch_must_name_a_file_of_config(self):
        with self.assertRaises(SystemExit) as e:
            results.expand_entry({"scenario": "config/scenarios/acquire_ball.yaml",
                                  "config_patch": {"no_such.yaml": {"a": 1}}}, "families.x.entries[0]")
        self.assertIn("families.x.entries[0].config_patch.no_such.yaml", str(e.exception))

    def test_shards_split_the_runs_whatever_is_fresh(self):
        fams, _, _ = results.load_families(os.path.join(ROOT, "results/families.yaml"))
        fams = results.select(fams, ["table6_1", "table6_4", "objects"])
        with tempfile.TemporaryDirectory() as d:
            every, _ = results.stale_tasks(fams, d, "b", "i", False)
            parts = [results.stale_tasks(fams, d, "b", "i", False, shard=(i, 3))[0] for i in (1, 2, 3)]
        ids = lambda ts: [(e["family"], e["id"], s) for e, s, _ in ts]
        self.assertEqual(sorted(sum((ids(p) for p in parts), [])), sorted(ids(every)))
        self.assertLessEqual(max(map(len, parts)) - min(map(len, parts)), 1)


class GuardTest(unittest.TestCase):
    """The guard itself: the recorded data passes, a changed figure fails."""

    def guard(self, data):
        return subprocess.run([sys.executable, SCRIPT, "guard", "--family", "table6_1",
                               "--tactus", TACTUS, "--data", data, "--jobs", "1"],
                              capture_output=True, text=True)

    def test_recorded_data_passes_and_a_changed_result_fails(self):
        with tempfile.TemporaryDirectory() as d:
            data = os.path.join(d, "data")
            shutil.copytree(os.path.join(ROOT, "results/data"), data)
            p = self.guard(data)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("as recorded", p.stderr)
            path = os.path.join(data, "table6_1", "trial3_rotate_z_pcwf.json")
            with open(path) as f:
                doc = json.load(f)
            for change, words in ((("object", "rotation_about_axis_rad"), "rotation_about_axis_rad"),
                                  (("object", "dropped"), "dropped"),
                                  (("outcome",), "outcome")):
                bad = copy.deepcopy(doc)
                run = bad["runs"][0]
                if change == ("object", "rotation_about_axis_rad"):
                    run["object"]["rotation_about_axis_rad"] += math.radians(0.1)
                elif change == ("object", "dropped"):
                    run["object"]["dropped"] = not run["object"]["dropped"]
                else:
                    run["outcome"] = "failed"
                with open(path, "w") as f:
                    json.dump(bad, f)
                p = self.guard(data)
                self.assertEqual(p.returncode, 1, p.stderr)
                self.assertIn("CHANGED", p.stderr)
                self.assertIn(words, p.stderr)
            # Within the tolerance is not a change.
            ok = copy.deepcopy(doc)
            ok["runs"][0]["object"]["rotation_about_axis_rad"] += math.radians(0.01)
            with open(path, "w") as f:
                json.dump(ok, f)
            self.assertEqual(self.guard(data).returncode, 0)

    def test_a_missing_record_is_an_error_that_names_the_command(self):
        with tempfile.TemporaryDirectory() as d:
            p = self.guard(d)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("make results FAMILY=table6_1", p.stderr)


class SweepCrossCheckTest(unittest.TestCase):
    def test_the_sweep_figures_equal_tactus_sweeps_over_the_same_runs(self):
        """results.py computes an entry's figures itself (it runs each seed on its own,
        to cache it); they must be tactus sweep's: successes, the Wilson interval, the
        |error| median and p95 (nearest rank) and the sim-time quantiles."""
        scenario = os.path.join(ROOT, "config/scenarios/table6_1/trial3_rotate_z_pcwf.yaml")
        with tempfile.TemporaryDirectory() as d:
            subprocess.run([TACTUS, "sweep", scenario, "--seeds", "1-4", "--jobs", "2",
                            "--zero-offset-deg", "0.5", "--out", d, "--quiet"], check=True,
                           capture_output=True, cwd=ROOT)
            with open(os.path.join(d, "sweep.json")) as f:
                sweep = json.load(f)
            runs = []
            for r in sweep["runs"]:
                with open(os.path.join(d, r["summary"])) as f:
                    fig = results.figures(json.load(f))
                runs.append({**fig, "seed": r["seed"], "wall_time_s": r["wall_time_s"]})
        a, c = results.aggregate(runs, 4), sweep["aggregate"]
        self.assertEqual(a["successes"], c["successes"])
        for x, y in zip(a["success_wilson95"], c["success_wilson95"]):
            self.assertAlmostEqual(x, y, places=12)
        e, deg = c["rotation_error"], 180.0 / math.pi
        self.assertEqual(a["error_deg"]["n"], e["n"])
        self.assertAlmostEqual(a["error_deg"]["abs_median"], e["median_abs_rad"] * deg, places=9)
        self.assertAlmostEqual(a["error_deg"]["abs_p95"], e["p95_abs_rad"] * deg, places=9)
        self.assertAlmostEqual(max(abs(a["error_deg"]["min"]), abs(a["error_deg"]["max"])),
                               e["max_abs_rad"] * deg, places=9)
        for k in ("p50", "p90", "max"):
            self.assertAlmostEqual(a["sim_time_s"][k], c["sim_time_s"][k], places=6)


class RenderTest(unittest.TestCase):
    def test_the_docs_are_rendered_from_the_data(self):
        p = subprocess.run([sys.executable, SCRIPT, "render", "--check"], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, "docs/ or README.md differ from results/data: "
                         "run scripts/results.py render\n" + p.stderr)

    def test_markers_in_fenced_code_are_left_alone_and_the_others_rendered(self):
        import results_render
        fams, _, _ = results.load_families(os.path.join(ROOT, "results/families.yaml"))
        text = ("a <!-- r: sim acquire/acquire_ball -->?<!-- /r --> b\n"
                "```\n<!-- results: KIND FAMILY -->\n...\n<!-- /results -->\n"
                "<!-- r: sim NO/SUCH -->x<!-- /r -->\n```\n")
        with tempfile.NamedTemporaryFile("w", suffix=".md", dir=ROOT, delete=False) as f:
            f.write(text)
        try:
            rel = os.path.relpath(f.name, ROOT)
            with contextlib.redirect_stderr(io.StringIO()):
                results_render.render(fams, os.path.join(ROOT, "results/data"), files=[rel])
            with open(f.name) as g:
                out = g.read()
        finally:
            os.unlink(f.name)
        first, rest = out.split("\n", 1)
        self.assertNotIn("?<!--", first)
        self.assertRegex(first, r"-->\d+ s<!-- /r -->")
        self.assertEqual(rest, text.split("\n", 1)[1])


if __name__ == "__main__":
    TACTUS = os.path.abspath(sys.argv.pop(1))
    unittest.main()
