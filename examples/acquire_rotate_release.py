#!/usr/bin/env python3
"""Drive tactusd through acquire, a rotation and release, and plot what the hand did.

Start the daemon first (simulated bench, real time):

    build/apps/tactusd/tactusd &
    .venv/bin/python examples/acquire_rotate_release.py --angle-deg 30 --out rotate.png

The plot: each finger's wrist joint over the session, and the rotation as the controller
planned it, step by step (its events "rotation step k: ... of ... deg done"), with the
state changes marked.
The ball's true angle is the simulator's, not the daemon's: `tactus scenario` writes it in
trajectory.csv (obj_qw..obj_qz).
"""
import argparse
import re
import threading

import tactus


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--url", default=tactus.DEFAULT_URL)
    ap.add_argument("--angle-deg", type=float, default=30.0)
    ap.add_argument("--axis", type=float, nargs=3, default=(0.0, 0.0, 1.0))
    ap.add_argument("--out", default="acquire_rotate_release.png")
    a = ap.parse_args()

    samples = []
    with tactus.Client(a.url) as hand:
        recording = threading.Event()
        recording.set()

        def record():
            for s in hand.statuses():
                if not recording.is_set():
                    return
                samples.append(s)

        recorder = threading.Thread(target=record, daemon=True)
        recorder.start()
        if hand.status().state == "disabled":
            hand.enable()
        for step, run in [("acquire", lambda: hand.acquire()),
                          ("rotate", lambda: hand.rotate(axis=a.axis, angle_deg=a.angle_deg)),
                          ("release", lambda: hand.release())]:
            s = run()
            print(f"{step}: {s.state} at t = {s.time_s:.2f} s {s.fault_text}")
            if s.state != "idle":
                break
        recording.clear()
        events = hand.events()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = [s.time_s for s in samples]
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(9, 6))
    for f in range(4):
        top.plot(t, [s.joints_rad[f][5] for s in samples], label=f"finger {f + 1} joint 6")
    top.set_ylabel("joint angle [rad]")
    top.legend(loc="best", fontsize="small")
    # Each step as planned: from its event ("rotation step k: X deg (Y of Z deg done)") to the
    # next event that starts a step or leaves `moving`, Y to Y + X.
    step = re.compile(r"rotation step \d+: ([-\d.]+) deg \(([-\d.]+) of [-\d.]+ deg done\)")
    for i, e in enumerate(events):
        m = step.search(e.text)
        if not m:
            continue
        size, before = float(m.group(1)), float(m.group(2))
        end = next((n.time_s for n in events[i + 1:]
                    if step.search(n.text) or n.from_state == "moving"), t[-1] if t else e.time_s)
        bottom.plot([e.time_s, end], [before, before + size], color="tab:blue",
                    label="rotation as planned, per step" if before == 0 else None)
    for e in events:
        if e.from_state != e.to_state:
            for ax in (top, bottom):
                ax.axvline(e.time_s, color="0.8", lw=0.8)
            bottom.annotate(e.to_state, (e.time_s, 0), fontsize="x-small", rotation=90)
    bottom.set_ylabel("rotation [deg]")
    bottom.set_xlabel("daemon time [s]")
    bottom.legend(loc="best", fontsize="small")
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)
    print(f"{len(samples)} statuses, {len(events)} events: {a.out}")


if __name__ == "__main__":
    main()
