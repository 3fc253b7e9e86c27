"""tactus.report: a self-contained report folder from a scenario run or a recorded session.

  scripts/tactus_report.py DIR        (or: python -m tactus.report DIR)

A sweep's folder (sweep.json, from `tactus sweep ... --report` or sweep-merge) gets
sweep.png — the rotation error's histogram, success by seed, wall time per run — and an
index.html with the aggregate and every run.

Otherwise DIR holds what `tactus scenario FILE --out DIR --render DIR/frames` wrote:
summary.json, trajectory.csv and frames/*.png. This adds plots as PNG and an
index.html that shows the summary, the key frames and the plots together:
  fingertips.png  fingertip paths in the palm frame, top and side (seed Fig. 6.14)
  contacts.png    each finger's contact point on the object, object frame (Fig. 6.15)
  pads.png        pad voltages over time, a panel per finger where the fingers differ
                  (seed Fig. 6.18)
  object.png      the object's height, and its rotation about the scenario axis
                  against the commanded rotation (rotate steps of the summary)
  joints.png      joint angles, a panel per finger where the fingers differ
  states.png      the supervisor's state over time
  timing.png      histogram of control-tick compute time (summary loop.compute_histogram)
The time plots are banded by the skills' phases (approach, close, lift, step, regrasp,
roll, ...: trajectory.csv `phase`) where the CSV has them. Everything plotted is ground truth from the simulator except the pad volts and
joints (what the boards report). Older CSVs without the fingertip columns get
no fingertips.png / contacts.png, and a folder made from an LCM log (tactus.log.write_report:
no ground truth) no object.png either. Needs only matplotlib.
"""
import csv
import html
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .geometry import rotation_step  # noqa: E402

STATES = ["disabled", "idle", "moving", "holding", "stopping", "fault", "aborted"]


FINGER_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red"]


TEXT_COLUMNS = {"state", "skill", "phase"}


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = {k: [float(r[k]) if k not in TEXT_COLUMNS else (r[k] or "") for r in rows]
            for k in rows[0]} if rows else {}
    return cols


# Phase bands: one colour per phase of the skills (trajectory.csv `skill`, `phase`).
PHASE_COLOURS = {"approach": "#dbe9f6", "close": "#c6dbef", "lift": "#9ecae1",
                 "step": "#fdd0a2", "slip check": "#fee6ce", "secure": "#fde0dd",
                 "regrasp back-off": "#e5f5e0", "regrasp return": "#c7e9c0",
                 "regrasp close": "#a1d99b", "relax": "#f2f0f7", "roll": "#dadaeb",
                 "lower": "#fcbba1", "open": "#fc9272"}


def phase_spans(c):
    """The runs of one (skill, phase) in the CSV as (start_s, end_s, label), phases only."""
    if "phase" not in c:
        return []
    t, skill, phase = c["time_s"], c["skill"], c["phase"]
    spans, start = [], 0
    for i in range(1, len(t) + 1):
        if i == len(t) or (skill[i], phase[i]) != (skill[start], phase[start]):
            if phase[start]:
                spans.append((t[start], t[i - 1], phase[start]))
            start = i
    return spans


def shade_phases(axes, spans, legend_ax=None):
    """Phase bands behind every axis; a legend of the phases on `legend_ax`."""
    seen = {}
    for ax in axes:
        for t0, t1, label in spans:
            colour = PHASE_COLOURS.get(label, "#eeeeee")
            patch = ax.axvspan(t0, t1, color=colour, alpha=0.6, lw=0, zorder=0)
            seen.setdefault(label, patch)
    if legend_ax is not None and seen:
        legend_ax.legend(seen.values(), seen.keys(), fontsize=6, ncol=min(len(seen), 7),
                         loc="lower left", bbox_to_anchor=(0, 1.02), frameon=False)


def finger_groups(c, column, tolerance):
    """Fingers whose traces of `column` (a format of f and k, over k = 1..6) stay within
    `tolerance` of each other, as lists of 1-based fingers: one panel per group."""
    def trace(f):
        return [c[column.format(f=f, k=k)] for k in range(1, 7)]

    groups = []
    for f in range(1, 5):
        for g in groups:
            if all(abs(a - b) <= tolerance for ta, tb in zip(trace(g[0]), trace(f))
                   for a, b in zip(ta, tb)):
                g.append(f)
                break
        else:
            groups.append([f])
    return groups


def fingers_label(group):
    return ("finger " if len(group) == 1 else "fingers ") + ", ".join(map(str, group))


def plot_per_finger(c, column, tolerance, ylabel, label, scale, title, out):
    """One panel per group of fingers that differ (finger_groups), six traces each with
    their own style, phase bands behind."""
    groups = finger_groups(c, column, tolerance)
    fig, axes = plt.subplots(len(groups), 1, figsize=(8, 1.2 + 1.9 * len(groups)), sharex=True,
                             squeeze=False)
    axes = [a[0] for a in axes]
    styles = ["-", "--", "-.", ":", "-", "--"]
    for ax, g in zip(axes, groups):
        for k in range(1, 7):
            ax.plot(c["time_s"], [scale * v for v in c[column.format(f=g[0], k=k)]],
                    ls=styles[k - 1], lw=1.0, label=label.format(k=k), zorder=2)
        ax.set_ylabel(f"{fingers_label(g)}\n{ylabel}", fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend(ncol=6, fontsize=7, loc="upper left")
    shade_phases(axes, phase_spans(c), legend_ax=axes[0] if len(groups) > 0 else None)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(title + ("" if len(groups) == 4 else " (identical fingers share a panel)"),
                 y=0.995, fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def rotation_about(c, axis):
    """Unwrapped rotation of the object about a palm-frame axis [rad], per row:
    the sum of each row-to-row rotation vector (palm frame) dotted with the
    axis, like the summary's integral of ω·a (which it samples more finely)."""
    n = math.sqrt(sum(a * a for a in axis)) or 1.0
    a = [x / n for x in axis]
    q = list(zip(c["obj_qw"], c["obj_qx"], c["obj_qy"], c["obj_qz"]))
    out = [0.0]
    for prev, cur in zip(q, q[1:]):
        v = rotation_step(prev, cur)  # ΔR = R_k R_(k-1)ᵀ
        out.append(out[-1] + v[0] * a[0] + v[1] * a[1] + v[2] * a[2])
    return out


def commanded_rotation(summary, axis):
    """The rotate steps as (sent_s, completed_s or None, cumulative commanded
    angle about `axis` after the step [rad])."""
    n = math.sqrt(sum(a * a for a in axis)) or 1.0
    total, out = 0.0, []
    for s in summary.get("steps", []):
        cmd = s.get("command") or {}
        if "angle_rad" not in cmd or s.get("sent_s") is None:
            continue
        ack = s.get("ack") or {}
        if not ack.get("accepted", False):
            continue
        total += cmd["angle_rad"] * sum(u * v for u, v in zip(cmd["axis"], axis)) / n
        out.append((s["sent_s"], s.get("completed_s"), total))
    return out


def has_fingertips(c):
    return all(k in c for k in ("tip1_x_m", "tip1_ox_m", "contact1", "contact1_ox_m"))


def plot_fingertips(c, summary, out):
    """Seed Fig. 6.14: the fingertip (tip-ball centre) paths in the palm frame."""
    fig, (top, side) = plt.subplots(1, 2, figsize=(10, 4.8))
    for f in range(1, 5):
        x = [1000 * v for v in c[f"tip{f}_x_m"]]
        y = [1000 * v for v in c[f"tip{f}_y_m"]]
        z = [1000 * v for v in c[f"tip{f}_z_m"]]
        col = FINGER_COLOURS[f - 1]
        for ax, h, v in ((top, x, y), (side, x, z)):
            ax.plot(h, v, color=col, lw=1.2, label=f"finger {f}")
            ax.plot(h[0], v[0], "o", color=col, ms=4)
            ax.plot(h[-1], v[-1], "x", color=col, ms=6)
    ox = [1000 * v for v in c["obj_x_m"]]
    oy = [1000 * v for v in c["obj_y_m"]]
    oz = [1000 * v for v in c["obj_z_m"]]
    top.plot(ox, oy, "k--", lw=1, label="object centre")
    side.plot(ox, oz, "k--", lw=1, label="object centre")
    radius = summary.get("object", {}).get("radius_m")  # spheres only
    if radius:
        for ax, (h, v) in ((top, (ox[-1], oy[-1])), (side, (ox[-1], oz[-1]))):
            ax.add_patch(plt.Circle((h, v), 1000 * radius, fill=False, color="0.5", lw=0.8))
    top.set(xlabel="palm x [mm]", ylabel="palm y [mm]", title="top view (o start, x end)")
    side.set(xlabel="palm x [mm]", ylabel="palm z [mm]", title="side view")
    for ax in (top, side):
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
    top.legend(fontsize=7, loc="best")
    fig.suptitle("Fingertip paths, palm frame (ground truth)")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def plot_contacts(c, out):
    """Seed Fig. 6.15: where each finger touches the object, in the object
    frame: longitude/latitude of the contact point, and how far it has moved
    over the object's surface since that finger first touched."""
    fig, (sph, dist) = plt.subplots(1, 2, figsize=(10, 4.4))
    t = c["time_s"]
    any_contact = False
    for f in range(1, 5):
        col = FINGER_COLOURS[f - 1]
        pts = [(t[i], c[f"contact{f}_ox_m"][i], c[f"contact{f}_oy_m"][i], c[f"contact{f}_oz_m"][i])
               for i in range(len(t)) if c[f"contact{f}"][i] == 1.0]
        if not pts:
            continue
        any_contact = True
        lon = [math.degrees(math.atan2(y, x)) for _, x, y, _ in pts]
        lat = [math.degrees(math.asin(max(-1.0, min(1.0, z / math.sqrt(x * x + y * y + z * z)))))
               for _, x, y, z in pts]
        sph.plot(lon, lat, ".", color=col, ms=2, label=f"finger {f}")
        sph.plot(lon[0], lat[0], "o", color=col, ms=5)
        sph.plot(lon[-1], lat[-1], "x", color=col, ms=7)
        x0 = pts[0][1:]
        dist.plot([p[0] for p in pts], [1000 * math.dist(x0, p[1:]) for p in pts], color=col, label=f"finger {f}")
    sph.set(xlabel="longitude atan2(y, x) [deg]", ylabel="latitude [deg]", xlim=(-195, 195), ylim=(-95, 95),
            title="contact point, object frame (o first, x last)")
    sph.set_xticks(range(-180, 181, 90))
    shade_phases([dist], phase_spans(c))
    dist.set(xlabel="time [s]", ylabel="distance from first contact [mm]",
             title="contact point travel on the object")
    for ax in (sph, dist):
        ax.grid(alpha=0.3)
    if any_contact:
        sph.legend(fontsize=7, loc="best")
    else:
        sph.text(0, 0, "no finger touched the object", ha="center")
    fig.suptitle("Contacts on the object (ground truth)")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def plot_pads(c, out):
    plot_per_finger(c, "pad{f}_{k}_v", 0.05, "[V]", "pad {k}", 1.0, "Fingertip pad voltages", out)


def plot_object(c, summary, out):
    t = c["time_s"]
    z0 = c["obj_z_m"][0]
    obj = summary.get("object", {})
    axis = obj.get("rotation_axis") or [0.0, 0.0, 1.0]
    achieved = rotation_about(c, axis)
    fig, (a, b) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    a.plot(t, [1000 * (z - z0) for z in c["obj_z_m"]])
    a.set_ylabel("height change [mm]")
    a.grid(alpha=0.3)
    axis_text = "(" + ", ".join(f"{v:g}" for v in axis) + ")"
    b.plot(t, [math.degrees(v) for v in achieved], label=f"achieved about {axis_text} (ground truth)")
    cmds = commanded_rotation(summary, axis)
    if cmds:
        # Commanded, cumulative: steps up when each rotate is sent (accepted
        # on the next tick); a dot where the motion completed.
        ts, vs, prev = [t[0]], [0.0], 0.0
        for sent, done, total in cmds:
            ts += [sent, sent]
            vs += [math.degrees(prev), math.degrees(total)]
            prev = total
        ts.append(t[-1])
        vs.append(math.degrees(prev))
        b.plot(ts, vs, "k--", lw=1, label="commanded (cumulative, from when sent)")
        done = [(d, math.degrees(v)) for _, d, v in cmds if d is not None]
        if done:
            b.plot([d for d, _ in done], [v for _, v in done], "ko", ms=4, label="rotate step completed")
    about = obj.get("rotation_about_axis_rad")
    title = f"Object ({obj.get('name', '?')})"
    if about is not None:
        title += f": {math.degrees(about):.2f}° about {axis_text}"
        if cmds:
            title += f" for {math.degrees(cmds[-1][2]):.2f}° commanded"
    shade_phases([a, b], phase_spans(c), legend_ax=a)
    b.set_ylabel("rotation [deg]")
    b.set_xlabel("time [s]")
    b.grid(alpha=0.3)
    b.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def plot_joints(c, out):
    plot_per_finger(c, "q{f}_{k}_rad", math.radians(0.5), "[deg]", "θ{k}", 180.0 / math.pi,
                    "Joint angles", out)


def plot_states(c, out):
    idx = [STATES.index(s) if s in STATES else -1 for s in c["state"]]
    fig, ax = plt.subplots(figsize=(8, 2.6))
    ax.step(c["time_s"], idx, where="post")
    ax.set_yticks(range(len(STATES)))
    ax.set_yticklabels(STATES)
    shade_phases([ax], phase_spans(c), legend_ax=ax)
    ax.set_xlabel("time [s]")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def plot_timing(summary, out):
    """Histogram of control-tick compute time, from the loop's own fixed bins."""
    loop = summary.get("loop", {})
    hist = loop.get("compute_histogram")
    fig, ax = plt.subplots(figsize=(8, 3.4))
    if hist and hist.get("counts"):
        e, n = hist["edges_us"], hist["counts"]
        ax.bar(e[:-1], n, width=[hi - lo for lo, hi in zip(e, e[1:])], align="edge", color="tab:blue",
               edgecolor="none")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(0.5, max(n) * 2)
        for key, style in (("compute_p50_us", ":"), ("compute_p99_us", "--"), ("compute_max_us", "-")):
            if key in loop:
                label = key.replace("compute_", "").replace("_us", "")
                ax.axvline(loop[key], color="k", ls=style, lw=0.8, label=f"{label} {loop[key]:.1f} µs")
        if hist.get("overflow"):
            ax.text(0.99, 0.9, f"{hist['overflow']} over {e[-1]:.0f} µs", transform=ax.transAxes, ha="right")
        ax.set_xlabel("control tick compute time [µs] (log)")
        ax.set_ylabel("ticks (log)")
        ax.legend(fontsize=8)
    else:  # a summary from before the histogram: its quantiles
        keys = [k for k in ("compute_p50_us", "compute_p99_us", "compute_max_us") if k in loop]
        ax.bar([k.replace("compute_", "").replace("_us", "") for k in keys], [loop[k] for k in keys])
        ax.set_ylabel("control tick [µs]")
    ax.set_title(f"Loop timing: {loop.get('ticks', 0)} ticks, {loop.get('overruns', 0)} overruns "
                 "(this machine; lockstep has no deadlines)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def key_frames(frames_dir):
    """The key frames in the order they were drawn: frames.json where the run wrote it,
    else start first, end last and the rest by name (stepNN_..., frameNNNN)."""
    if not os.path.isdir(frames_dir):
        return []
    pngs = {f for f in os.listdir(frames_dir) if f.endswith(".png")}
    index = os.path.join(frames_dir, "frames.json")
    if os.path.exists(index):
        with open(index) as f:
            listed = [e["file"] for e in json.load(f) if e.get("file") in pngs]
        return listed + sorted(pngs - set(listed))
    rank = {"start.png": 0, "end.png": 2}
    return sorted(pngs, key=lambda f: (rank.get(f, 1), f))


def fmt(v):
    if v is None:
        return "—"
    if isinstance(v, str):
        return v
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, list):
        return "[" + ", ".join(fmt(x) for x in v) + "]"
    return json.dumps(v)


def deg(v):
    return None if v is None else round(math.degrees(v), 3)


def plot_sweep(sweep, out):
    """A sweep at a glance: the rotation error's histogram, success by seed, wall time per run."""
    runs = sweep.get("runs", [])
    seeds = [r.get("seed") for r in runs]
    errors = [math.degrees(r["rotation_error_rad"]) for r in runs
              if isinstance(r.get("rotation_error_rad"), (int, float))]
    fig, (hist, ok, wall) = plt.subplots(3, 1, figsize=(8, 8.5))
    if errors:
        hist.hist(errors, bins=min(30, max(5, len(errors) // 2)), color="tab:blue")
        mean = sum(errors) / len(errors)
        hist.axvline(mean, color="k", ls="--", lw=0.8, label=f"mean {mean:.2f}°")
        hist.legend(fontsize=8)
    else:
        hist.text(0.5, 0.5, "no rotation error measured (no rotate steps with an axis)",
                  ha="center", transform=hist.transAxes)
    hist.set(xlabel="rotation error about the axis [deg]", ylabel="runs",
             title="Rotation error (measured − commanded, ground truth)")
    colours = ["tab:green" if r.get("success") else "tab:red" for r in runs]
    x = list(range(len(runs)))
    ok.bar(x, [1] * len(runs), color=colours, width=0.9)
    ok.set_yticks([])
    ok.set_xticks(x if len(x) <= 40 else x[::max(1, len(x) // 20)])
    ok.set_xticklabels([str(seeds[i]) for i in ok.get_xticks()], fontsize=7, rotation=90)
    n_ok = sum(1 for r in runs if r.get("success"))
    ok.set(xlabel="seed", title=f"Success by seed: {n_ok} of {len(runs)} (green: success, "
                                "red: not)")
    wall.bar(x, [r.get("wall_time_s") or 0.0 for r in runs], color="tab:gray", width=0.9)
    wall.set_xticks(ok.get_xticks())
    wall.set_xticklabels([str(seeds[i]) for i in ok.get_xticks()], fontsize=7, rotation=90)
    wall.set(xlabel="seed", ylabel="wall time [s]", title="Time per run (this machine)")
    for ax in (hist, wall):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def sweep_report(d):
    """sweep.json's folder: sweep.png and an index.html with the aggregate and the runs."""
    with open(os.path.join(d, "sweep.json")) as f:
        sweep = json.load(f)
    plot_sweep(sweep, os.path.join(d, "sweep.png"))
    head = sweep.get("sweep", {})
    agg = sweep.get("aggregate", {})
    name = html.escape(str(head.get("scenario", "?")))
    rows = "".join(
        f"<tr><td>{html.escape(str(r.get('seed')))}</td><td>{html.escape(str(r.get('status')))}"
        f"</td><td>{html.escape(str(r.get('outcome')))}</td><td>{fmt(r.get('success'))}</td>"
        f"<td>{fmt(deg(r.get('rotation_error_rad')))}</td><td>{fmt(r.get('wall_time_s'))}</td>"
        + (f"<td><a href='{html.escape(r['summary'])}'>summary</a></td>" if r.get("summary")
           else "<td></td>") + "</tr>"
        for r in sweep.get("runs", []))
    page = ["<!doctype html><html><head><meta charset='utf-8'><title>tactus sweep: "
            f"{name}</title><style>body{{font-family:sans-serif;max-width:1000px;margin:auto}} "
            "td,th{padding:2px 8px;border-bottom:1px solid #ddd;text-align:left} "
            "img{max-width:100%}</style></head><body>",
            f"<h1>Sweep {name}</h1><table>"]
    page += [f"<tr><th>{html.escape(str(k))}</th><td>{html.escape(fmt(v))}</td></tr>"
             for k, v in agg.items() if not isinstance(v, dict)]
    page.append("</table><img src='sweep.png'><h2>Runs</h2><table><tr><th>seed</th>"
                "<th>status</th><th>outcome</th><th>success</th><th>error [deg]</th>"
                "<th>wall [s]</th><th></th></tr>" + rows + "</table>"
                "<p><a href='sweep.json'>sweep.json</a></p></body></html>")
    with open(os.path.join(d, "index.html"), "w") as f:
        f.write("\n".join(page))
    print(os.path.join(d, "index.html"))
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1 or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 2
    d = argv[0]
    if os.path.exists(os.path.join(d, "sweep.json")) and not os.path.exists(
            os.path.join(d, "summary.json")):
        return sweep_report(d)
    summary_path, csv_path = os.path.join(d, "summary.json"), os.path.join(d, "trajectory.csv")
    for p in (summary_path, csv_path):
        if not os.path.exists(p):
            print(f"tactus_report: {p} is missing (run tactus scenario FILE --out {d})", file=sys.stderr)
            return 2
    with open(summary_path) as f:
        summary = json.load(f)
    c = read_csv(csv_path)
    if not c:
        print(f"tactus_report: {csv_path} has no rows", file=sys.stderr)
        return 2
    plots = []  # (file, title, caption), in page order

    def make(name, title, caption, fn, *args):
        fn(*args, os.path.join(d, name))
        plots.append((name, title, caption))

    if has_fingertips(c):
        make("fingertips.png", "Fingertip paths",
             "Tip-ball centres in the palm frame, from the simulator's ground truth (seed Fig. 6.14); "
             "the grey circle is the object at the end.", plot_fingertips, c, summary)
        make("contacts.png", "Contacts on the object",
             "Each finger's contact point in the object frame while it touches, ground truth (seed Fig. 6.15).",
             plot_contacts, c)
    if "obj_z_m" in c:  # ground truth: a scenario run, not a recorded session
        make("object.png", "Object height and rotation",
             "Ground-truth height change, and rotation about the scenario's axis against the rotate "
             "commands.", plot_object, c, summary)
    make("pads.png", "Pad voltages", "What the boards' analog inputs read (seed Fig. 6.18).", plot_pads, c)
    make("joints.png", "Joint angles", "As the controller computes them from the encoders.", plot_joints, c)
    make("states.png", "Supervisor state", "", plot_states, c)
    make("timing.png", "Loop timing", "Compute time of each control tick on this machine (machine-dependent).",
         plot_timing, summary)
    frames_dir = os.path.join(d, "frames")
    frames = key_frames(frames_dir)
    obj = summary.get("object", {})
    loop = summary.get("loop", {})
    axis = obj.get("rotation_axis") or [0.0, 0.0, 1.0]
    cmds = commanded_rotation(summary, axis)
    rows = [("scenario", summary.get("scenario")), ("outcome", summary.get("outcome")),
            ("reason", summary.get("reason")), ("final state", summary.get("final_state")),
            ("faults", summary.get("faults")), ("object", obj.get("name")), ("dropped", obj.get("dropped")),
            ("object translation [m]", obj.get("translation_m")),
            ("rotation angle [deg]", deg(obj.get("rotation_angle_rad"))),
            ("rotation axis", obj.get("rotation_axis")),
            ("rotation about axis [deg]", deg(obj.get("rotation_about_axis_rad"))),
            ("commanded about axis [deg]", deg(cmds[-1][2]) if cmds else None),
            ("max pad force [N]", summary.get("max_pad_force_n")),
            ("max finger normal force [N]", summary.get("max_finger_normal_force_n")),
            ("sim time [s]", summary.get("sim_time_s")), ("ticks", summary.get("ticks")),
            ("tick compute p50 / p99 / max [µs]",
             [loop.get("compute_p50_us"), loop.get("compute_p99_us"), loop.get("compute_max_us")]),
            ("wall time [s]", summary.get("wall_time_s")), ("ODE messages", summary.get("ode_messages")),
            ("git revision", summary.get("provenance", {}).get("git_revision")),
            ("seed", summary.get("provenance", {}).get("seed"))]

    def command_text(s):
        cmd = s.get("command") or {}
        if "angle_rad" in cmd:
            return f"rotate {math.degrees(cmd['angle_rad']):.3g}° about {fmt(cmd['axis'])}"
        if "displacement_m" in cmd:
            return f"translate {fmt(cmd['displacement_m'])} m"
        return ""

    steps = "".join(f"<tr><td>{s.get('index')}</td><td>{html.escape(str(s.get('name')))}</td>"
                    f"<td>{html.escape(command_text(s))}</td><td>{html.escape(str(s.get('result')))}</td>"
                    f"<td>{fmt(s.get('sent_s'))}</td><td>{fmt(s.get('completed_s'))}</td>"
                    f"<td>{html.escape(str(s.get('detail', '')))}</td></tr>"
                    for s in summary.get("steps", []))
    name = html.escape(str(summary.get("scenario")))
    page = ["<!doctype html><html><head><meta charset='utf-8'><title>tactus report: "
            f"{name}</title><style>body{{font-family:sans-serif;max-width:1000px;margin:auto}} "
            "td,th{padding:2px 8px;border-bottom:1px solid #ddd;text-align:left} img{max-width:100%} "
            "figure{display:inline-block;width:310px;margin:4px} figcaption{font-size:small}</style></head><body>",
            f"<h1>Scenario {name}</h1><table>"]
    page += [f"<tr><th>{html.escape(k)}</th><td>{html.escape(fmt(v))}</td></tr>" for k, v in rows]
    page.append("</table><h2>Steps</h2><table><tr><th>#</th><th>step</th><th>command</th><th>result</th>"
                "<th>sent [s]</th><th>done [s]</th><th>detail</th></tr>" + steps + "</table>")
    if frames:
        page.append("<h2>Key frames</h2><p>Drawn from the simulator's ground truth.</p>" + "".join(
            f"<figure><a href='frames/{f}'><img src='frames/{f}'></a><figcaption>{html.escape(f)}</figcaption>"
            "</figure>" for f in frames))
    page.append("<h2>Plots</h2>")
    page += [f"<h3>{html.escape(t)}</h3><p>{html.escape(cap)}</p><img src='{p}'>" for p, t, cap in plots]
    page.append("<p><a href='summary.json'>summary.json</a> · <a href='trajectory.csv'>trajectory.csv</a></p>"
                "</body></html>")
    with open(os.path.join(d, "index.html"), "w") as f:
        f.write("\n".join(page))
    print(os.path.join(d, "index.html"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
