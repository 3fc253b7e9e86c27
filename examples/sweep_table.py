#!/usr/bin/env python3
"""A seed sweep's runs as a table (pandas).

    build/apps/tactus/tactus sweep config/scenarios/rotate_ball_z.yaml --seeds 1-4 --out /tmp/sw
    .venv/bin/python examples/sweep_table.py /tmp/sw/sweep.json

Prints one row per seed (outcome, success, rotation about the axis and its error, drops,
sim and wall time) and the sweep's aggregate (success rate with its Wilson 95 % interval).
sweep.json's fields: docs/scenarios.md, "Sweeps".
"""
import argparse
import json
import math

import pandas as pd


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_json")
    a = ap.parse_args()
    with open(a.sweep_json) as f:
        sweep = json.load(f)
    runs = pd.DataFrame(sweep["runs"])
    deg = 180.0 / math.pi
    table = pd.DataFrame({
        "seed": runs.seed,
        "outcome": runs.outcome,
        "success": runs.success,
        "rotation_deg": runs.rotation_about_axis_rad.astype(float) * deg,
        "error_deg": runs.rotation_error_rad.astype(float) * deg,
        "dropped": runs.dropped,
        "sim_s": runs.sim_time_s,
        "wall_s": runs.wall_time_s,
    })
    pd.set_option("display.width", 120)
    print(table.to_string(index=False, float_format=lambda x: f"{x:.2f}"))
    g = sweep["aggregate"]
    lo, hi = g.get("success_wilson95", [math.nan, math.nan])
    print(f"\n{g['ran']} of {g['runs']} runs ran; success {g['successes']}/{g['ran']} "
          f"({g['success_rate']:.0%}, Wilson 95 % [{lo:.2f}, {hi:.2f}]); drops {g['drops']}")


if __name__ == "__main__":
    main()
