#!/usr/bin/env python3
"""Runs the seed-table scenarios and prints their tables, uncached: a quick look.
docs/results.md's tables are rendered from recorded runs by `make results`
(scripts/results.py, docs/results-data.md), which reads the command and the
seed's result from the scenario files through this module.

    scripts/seed_tables.py [--tactus build/apps/tactus/tactus] [--jobs 2] [--out DIR]
                           [DIR_OR_YAML ...]   (default: config/scenarios/table6_*)

Each scenario file names its seed result in its first comment line
("Seed result: ..."); the command is read from its rotate/translate step. The
achieved motion is the summary's ground truth: the unwrapped rotation about the
scenario's report axis, or the translation with the 5 in lift removed.
Runs one `tactus scenario` process per file, `--jobs` at a time.
"""
import argparse
import concurrent.futures as cf
import glob
import json
import math
import os
import re
import subprocess
import sys

INCH = 0.0254


def seed_result(path):
    with open(path) as f:
        text = f.read()
    m = re.search(r"Seed result: (.*?)\.?\n", text)
    return m.group(1) if m else "—"


def command(path):
    with open(path) as f:
        text = f.read()
    m = re.search(r"- (rotate|translate): \{(.*)\}", text)
    kind, body = m.group(1), m.group(2)
    if kind == "rotate":
        angle = float(re.search(r"angle_deg: ([-0-9.]+)", body).group(1))
        step = re.search(r"max_step_deg: ([0-9.]+)", body)
        model = re.search(r"finger_model: (\w+)", body).group(1)
        loop = "open" if "closed_loop: false" in body else "closed"
        axis = [float(x) for x in re.search(r"axis: \[([^\]]*)\]", body).group(1).split(",")]
        axis = "(" + ", ".join(f"{x:.3g}" for x in axis) + ")"
        return {"kind": kind, "angle_deg": angle, "step_deg": float(step.group(1)) if step else angle,
                "model": model, "loop": loop, "axis": axis}
    disp = [float(x) for x in re.search(r"displacement_in: \[([^\]]*)\]", body).group(1).split(",")]
    model = re.search(r"finger_model: (\w+)", body).group(1)
    return {"kind": kind, "displacement_in": disp, "model": model}


def run(tactus, path, out):
    name = os.path.splitext(os.path.basename(path))[0]
    d = os.path.join(out, name)
    p = subprocess.run([tactus, "scenario", path, "--json", "--out", d], capture_output=True, text=True)
    try:
        return name, json.loads(p.stdout)
    except json.JSONDecodeError:
        return name, {"outcome": "crashed", "reason": p.stderr.strip().splitlines()[-1:] or ["?"]}


def describe(cmd, summary):
    o = summary.get("object", {})
    if not o:
        return "—", "—"
    if cmd["kind"] == "rotate":
        got = math.degrees(o["rotation_about_axis_rad"])
        return f"{got:.1f}°", f"{abs(got - cmd['angle_deg']):.1f}°"
    t = [x / INCH for x in o["translation_m"]]
    t[2] -= 5.0  # the acquire's lift
    want = cmd["displacement_in"]
    along = sum(a * b for a, b in zip(t, want)) / math.sqrt(sum(w * w for w in want))
    err = math.sqrt(sum((a - b) ** 2 for a, b in zip(t, want)))
    return f"{along:.2f} in", f"{err:.2f} in"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("paths", nargs="*")
    ap.add_argument("--tactus", default="build/apps/tactus/tactus")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", default="build/seed_tables")
    a = ap.parse_args()
    paths = []
    for p in a.paths or sorted(glob.glob("config/scenarios/table6_*")):
        paths += sorted(glob.glob(os.path.join(p, "*.yaml"))) if os.path.isdir(p) else [p]
    if not paths:
        sys.exit("seed_tables: no scenario files")
    if not os.access(a.tactus, os.X_OK):
        sys.exit(f"seed_tables: {a.tactus} is not an executable (build first)")
    results = {}
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        futs = {ex.submit(run, a.tactus, p, a.out): p for p in paths}
        for i, f in enumerate(cf.as_completed(futs), 1):
            name, s = f.result()
            results[futs[f]] = s
            print(f"[{i}/{len(paths)}] {name}: {s.get('outcome')}", file=sys.stderr)
    table = None
    for p in paths:
        t = os.path.basename(os.path.dirname(p))
        if t != table:
            table = t
            print(f"\n### {t.replace('table', 'Table ').replace('_', '.')}\n")
            print("| scenario | command | seed | tactus | error to command | outcome | dropped | sim time |")
            print("|---|---|---|---|---|---|---|---|")
        s, cmd = results[p], command(p)
        got, err = describe(cmd, s)
        if cmd["kind"] == "rotate":
            c = f"{cmd['angle_deg']:g}° about {cmd['axis']}, steps ≤ {cmd['step_deg']:g}°, {cmd['model']}, {cmd['loop']} loop"
        else:
            c = f"translate {cmd['displacement_in']} in, {cmd['model']}"
        o = s.get("object", {})
        outcome = s.get("outcome", "?") + (f" ({s.get('reason')})" if s.get("reason") else "")
        if o.get("dropped") and s.get("outcome") == "completed":
            outcome = "dropped (every step ran)"
        print(f"| `{os.path.basename(p)}` | {c} | {seed_result(p)} | {got} | {err} | {outcome} | "
              f"{'yes' if o.get('dropped') else 'no'} | {s.get('sim_time_s', 0):.0f} s |")


if __name__ == "__main__":
    main()
