"""The docs side of scripts/results.py: rewrites the generated blocks of docs/results.md
and README.md from results/data/ (docs/results-data.md).

A generated block is

    <!-- results: KIND ARG... -->
    ...anything, replaced...
    <!-- /results -->

with KIND one of
    seed_table FAMILY [ENTRY...]  one row per entry: the command, the seed's result, ours
    seeds FAMILY ENTRY...     one row per (entry, seed): rotation, error, outcome, times
    face_switches FAMILY ENTRY...  switches completed, each bracket's contact motion
    sweeps FAMILY [ENTRY...]  one row per entry over its seeds: success, drops, errors
    runs FAMILY [ENTRY...]    one row per single-seed entry: rotation, rolls, drops, times
    calibration FAMILY ENTRY  the touch calibration's accuracy
    families                  every family: entries, seeds, wall time, commits
    readme                    the README's table of results (results/families.yaml `readme`)
Every table says the commit its figures were measured at. A number in prose is

    <!-- r: KIND FAMILY/ENTRY -->360.5°<!-- /r -->

with KIND, for a single-seed entry: rot, rot2 (the rotation about the axis to one
or two decimals), err, off_axis, sim (sim time), turned (the object's whole
turn), moved_m (its whole translation), offset_in (where it ended against where
the supervisor expects it), lifted, pad_force, tip_force (the largest),
belief_err (the orientation belief's error), compliance (measured), touches and
ball_moved (the calibration's); for an entry's seeds: successes, wilson, dropped,
mean, sd, range, abs_median, abs_p95 (of the error), rot_range, compliance_range.
Every page of docs/ and the README is rendered.
"""
import json
import math
import os
import re
import sys

import seed_tables  # the command and the seed's result, read from the scenario file

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEG = 180.0 / math.pi
INCH = 0.0254
BLOCK = re.compile(r"(<!-- results: ([^>]*?) -->\n)(.*?)(<!-- /results -->)", re.S)
INLINE = re.compile(r"(<!-- r: ([^>]*?) -->)(.*?)(<!-- /r -->)")
FENCE = re.compile(r"(^```.*?^```[^\n]*$)", re.M | re.S)


def load(data_dir, family, eid):
    """An entry's data, its aggregate recomputed from its runs."""
    import results  # scripts/results.py, which imports this module only when rendering
    path = os.path.join(data_dir, family, eid + ".json")
    try:
        with open(path) as f:
            doc = json.load(f)
    except FileNotFoundError:
        return None
    if not doc.get("runs"):
        return None
    doc["aggregate"] = results.aggregate(doc["runs"], len(results.parse_seeds(doc["seeds"], path)))
    return doc


def commits(docs):
    revs = []
    for d in docs:
        for r in (d or {}).get("runs", []):
            rev = r.get("git_revision") or "unknown"
            if rev not in revs:
                revs.append(rev)
    return revs


def provenance(docs, family):
    docs = [d for d in docs if d]
    if not docs:
        return f"*Not measured yet: `make results FAMILY={family}`.*"
    revs = commits(docs)
    m = docs[0]["measured"]
    wall = sum(d["aggregate"]["wall_time_s"].get("total", 0) for d in docs)
    dates = sorted({r.get("measured_on", "?") for d in docs for r in d["runs"]})
    return (f"*Measured at {', '.join('`' + r[:12] + '`' for r in revs)} "
            f"({m['build_type']}, {m['machine']['cores']} cores, {dates[0]}"
            f"{'' if len(dates) == 1 else ' to ' + dates[-1]}); "
            f"`make results FAMILY={family}`, {fmt_minutes(wall)} of run time.*")


def fmt_minutes(s):
    return f"{s:.0f} s" if s < 120 else f"{s / 60:.0f} min" if s < 7200 else f"{s / 3600:.1f} h"


def deg(rad, digits=1):
    return "—" if rad is None else f"{rad * DEG:.{digits}f}°"


def signed_deg(rad, digits=2):
    return "—" if rad is None else f"{rad * DEG:+.{digits}f}°"


def label(eid, e):
    return e.get("title") or eid


def scenario_cell(e):
    cell = f"`{os.path.relpath(e['scenario'], 'config/scenarios')}`"
    notes = [f"{k} {v:g}" for k, v in e["options"].items()]
    notes += [f"{k} {yaml_text(v)}" for k, v in flatten(e.get("patch") or {}).items() if k != "steps"]
    if "steps" in (e.get("patch") or {}):
        notes.append("steps of the patch")
    for name, patch in (e.get("config_patch") or {}).items():
        notes += [f"{name} {k}: {yaml_text(v)}" for k, v in flatten(patch).items()]
    return cell + (f" ({', '.join(notes)})" if notes else "")


def yaml_text(v):
    return "true" if v is True else "false" if v is False else f"{v:g}" if isinstance(v, float) else str(v)


def flatten(d, prefix=""):
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def wilson_text(a):
    """An aggregate's Wilson 95 % interval, in per cent."""
    lo, hi = a["success_wilson95"]
    return f"{lo * 100:.0f}–{hi * 100:.0f} %"


def single(doc):
    return doc["runs"][0] if doc and doc.get("runs") else None


def outcome_text(run):
    o = run.get("object") or {}
    text = run.get("outcome", "?") + (f" ({run['reason']})" if run.get("reason") else "")
    if o.get("dropped") and run.get("outcome") == "completed":
        text = "dropped (every step ran)"
    return text


def entries_with_data(family, data_dir, fams, ids):
    """(id, entry, its data or None) for each of `ids`."""
    return [(eid, fams[family]["entries"][eid], load(data_dir, family, eid)) for eid in ids]


def table_with_provenance(rows, items, family):
    return "\n".join(rows) + "\n\n" + provenance([doc for _, _, doc in items], family) + "\n"


def seed_table(family, data_dir, fams, ids=()):
    """One row per entry (all of the family's, or `ids`): the command, the seed's
    result and ours; an entry with a title or patches is named by them."""
    rows = ["| scenario | command | seed | tactus | error to command | outcome | dropped | sim time |",
            "|---|---|---|---|---|---|---|---|"]
    items = entries_with_data(family, data_dir, fams, ids or list(fams[family]["entries"]))
    for eid, e, doc in items:
        path = os.path.join(ROOT, e["scenario"])
        name = f"`{os.path.basename(path)}`"
        if e.get("patch") or e.get("config_patch"):
            name = scenario_cell(e).replace(f"`{os.path.relpath(e['scenario'], 'config/scenarios')}`", name, 1)
        cmd = seed_tables.command(path)
        if cmd["kind"] == "rotate":
            c = (f"{cmd['angle_deg']:g}° about {cmd['axis']}, steps ≤ {cmd['step_deg']:g}°, "
                 f"{cmd['model']}, {cmd['loop']} loop")
        else:
            c = f"translate {cmd['displacement_in']} in, {cmd['model']}"
        run = single(doc)
        if run is None:
            rows.append(f"| {name} | {c} | {seed_tables.seed_result(path)} | not measured | | | | |")
            continue
        got, err = seed_tables.describe(cmd, run)
        o = run.get("object") or {}
        rows.append(f"| {name} | {c} | {seed_tables.seed_result(path)} | {got} | "
                    f"{err} | {outcome_text(run)} | {'yes' if o.get('dropped') else 'no'} | "
                    f"{run.get('sim_time_s', 0):.0f} s |")
    return table_with_provenance(rows, items, family)


def entry_table(family, data_dir, fams, ids, header, pick, row):
    """One row per entry (`ids`, or those `pick` selects), by `row(e, doc)`, with the
    provenance line; an entry without data says so."""
    fam = fams[family]
    rows = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    items = entries_with_data(family, data_dir, fams,
                              ids or [i for i, e in fam["entries"].items() if pick(e)])
    for eid, e, doc in items:
        cells = row(e, doc) if doc else ([str(len(e["seeds"]))] if len(e["seeds"]) > 1 else []) + ["not measured"]
        cells = [label(eid, e), scenario_cell(e)] + cells
        rows.append("| " + " | ".join(cells + [""] * (len(header) - len(cells))) + " |")
    return table_with_provenance(rows, items, family)


SWEEP_HEADER = ["entry", "scenario", "seeds", "success: completed, held, within the scenario's limit",
                "completed and held",
                "dropped", "other faults", "error of the completed, held runs (mean, s.d., range)",
                "their \\|error\\| median, p95",
                "sim time per run", "wall time per run"]


def sweep_row(e, doc):
    a = doc["aggregate"]
    n = a["seeds"]
    part = "" if a["measured"] == n else f" (**{a['measured']} of {n} measured**)"
    err = a.get("error_deg")
    e1 = f"{err['mean']:+.2f}°, {err['sd']:.2f}°, {err['min']:+.2f}° … {err['max']:+.2f}°" if err else "—"
    e2 = f"{err['abs_median']:.2f}°, {err['abs_p95']:.2f}°" if err else "—"
    st, wt = a["sim_time_s"], a["wall_time_s"]
    crit = (doc["runs"][0].get("success") or {}).get("criterion") or {}
    within = f" within {crit['max_error_rad'] * DEG:.0f}°" if crit.get("max_error_rad") else ""
    return [f"{doc['seeds']}{part}",
            f"**{a['successes']}/{a['measured']}**{within} (Wilson {wilson_text(a)})",
            f"{a['completed_held']}/{a['measured']}", str(a["dropped"]), str(a["faulted"]), e1, e2,
            f"{st.get('p50', 0):.0f} s (max {st.get('max', 0):.0f} s)",
            f"{wt.get('p50', 0):.0f} s (max {wt.get('max', 0):.0f} s)"]


RUN_HEADER = ["entry", "scenario", "rotation", "error to command", "off the axis",
              "reconfigurations (rolled, regrasped, rolls refused)", "outcome", "dropped", "sim time",
              "wall time"]


def run_row(e, doc):
    run = single(doc)
    o = run.get("object") or {}
    rc = run.get("reconfigurations") or {}
    err = o.get("rotation_error_rad")
    return [deg(o.get("rotation_about_axis_rad"), 2), signed_deg(err),
            deg(o.get("off_axis_rotation_rad"), 2),
            f"{rc.get('rolled', 0)}, {rc.get('regrasped', 0)}, {rc.get('rolls_refused', 0)}",
            outcome_text(run), "yes" if o.get("dropped") else "no",
            f"{run.get('sim_time_s', 0):.0f} s", f"{run.get('wall_time_s', 0):.0f} s"]


def sweeps(family, data_dir, fams, ids):
    return entry_table(family, data_dir, fams, ids, SWEEP_HEADER, lambda e: len(e["seeds"]) > 1, sweep_row)


def runs(family, data_dir, fams, ids):
    return entry_table(family, data_dir, fams, ids, RUN_HEADER, lambda e: len(e["seeds"]) == 1, run_row)


def seed_rows(family, data_dir, fams, ids):
    """One row per (entry, seed): what each run did, for entries of a few seeds."""
    rows = ["| entry | scenario | seed | rotation | error to command | outcome | dropped | sim time |",
            "|---|---|---|---|---|---|---|---|"]
    items = entries_with_data(family, data_dir, fams, ids)
    for eid, e, doc in items:
        if doc is None:
            rows.append(f"| {label(eid, e)} | {scenario_cell(e)} | — | not measured | | | | |")
            continue
        for run in doc["runs"]:
            o = run.get("object") or {}
            err = o.get("rotation_error_rad")
            rows.append(f"| {label(eid, e)} | {scenario_cell(e)} | {run['seed']} | "
                        f"{deg(o.get('rotation_about_axis_rad'), 2)} | "
                        f"{signed_deg(err)} | {outcome_text(run)} | "
                        f"{'yes' if o.get('dropped') else 'no'} | {run.get('sim_time_s', 0):.0f} s |")
    return table_with_provenance(rows, items, family)


def mm_span(xs):
    """Millimetres of a list of metres: the value, or the range and the median (the
    nearest rank, as every median of these pages)."""
    xs = sorted(x * 1e3 for x in xs)
    if len(xs) == 1:
        return f"{xs[0]:+.2f} mm"
    import results  # scripts/results.py: the medians of the sweeps
    mid = results.nearest_rank(xs, 0.5)
    return f"{xs[0]:+.2f} … {xs[-1]:+.2f} mm (median {mid:+.2f})"


def face_switches(family, data_dir, fams, ids):
    """Per entry: how many switches ended on their face, and each bracket's contact
    motion on the cube (ground truth) along the edge and off it, against the command."""
    rows = ["| entry | scenario | seeds | switches completed, finger on the new face | bracket | commanded | "
            "contact moved along the edge | off it, at most | cube turned |",
            "|---|---|---|---|---|---|---|---|---|"]
    items = entries_with_data(family, data_dir, fams, ids)
    for eid, e, doc in items:
        head = f"| {label(eid, e)} | {scenario_cell(e)} |"
        if doc is None:
            rows.append(head + " — | not measured | | | | | |")
            continue
        runs = doc["runs"]
        sw = [((r.get("object") or {}).get("face_switches") or [None])[0] for r in runs]
        done = sum(1 for x in sw if x and x.get("completed") and x.get("final_face") == x.get("to_face"))
        turned = [abs((r.get("object") or {}).get("rotation_angle_rad") or 0.0) * DEG for r in runs]
        turn = f"{turned[0]:.2f}°" if len(turned) == 1 else f"{min(turned):.2f}°–{max(turned):.2f}°"
        count = f"{done}/{len(runs)}"
        faces = []
        for x in sw:
            for b in (x or {}).get("brackets") or []:
                if b["face"] not in faces:
                    faces.append(b["face"])
        if not faces:
            rows.append(head + f" {doc['seeds']} | {count} | none | | | | {turn} |")
        for k, face in enumerate(faces):
            bs = [b for x in sw for b in (x or {}).get("brackets") or [] if b["face"] == face]
            along = [b["along_edge_m"] for b in bs if b.get("along_edge_m") is not None]
            off = [abs(b["off_edge_m"]) for b in bs if b.get("off_edge_m") is not None]
            lost = len(bs) - len(along)
            cells = [f"face {face}", mm_span([bs[0]["commanded_m"]]),
                     (mm_span(along) if along else "—") + (f"; {lost} lost the face" if lost else ""),
                     f"{max(off) * 1e3:.1f} mm" if off else "—"]
            first = [f" {doc['seeds']}", count] if k == 0 else ["", ""]
            rows.append((head if k == 0 else "| | |") + " | ".join(first + cells) + " | " + (turn if k == 0 else "") + " |")
    return table_with_provenance(rows, items, family)


def calibration(family, data_dir, fams, ids):
    eid = ids[0]
    doc = load(data_dir, family, eid)
    run = single(doc)
    if run is None or not run.get("calibration"):
        return provenance([doc], family) + "\n"
    c = run["calibration"]
    mm = lambda xs: f"{min(xs) * 1e3:.2f}–{max(xs) * 1e3:.2f} mm"
    rows = ["| touches | rms residual (nominal model) | finger-centre error (uncalibrated) | "
            "grasp-shape error (uncalibrated) | joints 1–5 rms error (uncalibrated) | ball moved |",
            "|---|---|---|---|---|---|",
            f"| {c['touches']} | {c['rms_residual_m'] * 1e3:.3f} mm ({c['rms_residual_before_m'] * 1e3:.1f} mm) | "
            f"{mm(c['fingertip_error_m'])} ({mm(c['fingertip_error_uncalibrated_m'])}) | "
            f"{mm(c['grasp_shape_error_m'])} ({mm(c['grasp_shape_error_uncalibrated_m'])}) | "
            f"{c['rms_error_j1_5_rad'] * DEG:.2f}° ({c['rms_uncalibrated_j1_5_rad'] * DEG:.2f}°) | "
            f"{c['max_object_displacement_m'] * 1e3:.2f} mm |"]
    return (f"`{fams[family]['entries'][eid]['scenario']}`, sim seed {run['seed']}:\n\n"
            + "\n".join(rows) + "\n\n" + provenance([doc], family) + "\n")


def families_table(data_dir, fams):
    rows = ["| family | what | entries | runs recorded | run time recorded | measured at |",
            "|---|---|---|---|---|---|"]
    for name, fam in fams.items():
        docs = [load(data_dir, name, eid) for eid in fam["entries"]]
        want = sum(len(e["seeds"]) for e in fam["entries"].values())
        have = sum(len(d["runs"]) for d in docs if d)
        wall = sum(d["aggregate"]["wall_time_s"].get("total", 0) for d in docs if d)
        revs = commits(docs)
        rows.append(f"| `{name}` | {fam['title']} | {len(fam['entries'])} | {have} of {want} | "
                    f"{fmt_minutes(wall)} | {', '.join('`' + r[:12] + '`' for r in revs) or '—'} |")
    return "\n".join(rows) + "\n"


def readme(data_dir, fams, spec):
    rows = ["| capability | scenario file | measured result (commit) |", "|---|---|---|"]
    for i, r in enumerate(spec):
        family, eid = r["entry"].split("/")
        e = fams[family]["entries"][eid]
        doc = load(data_dir, family, eid)
        link = f"[`{os.path.relpath(e['scenario'], 'config/scenarios')}`]({e['scenario']})"
        text = readme_result(r["show"], doc, e)
        rev = ", ".join(x[:7] for x in commits([doc])) or "not measured"
        anchor = r.get("anchor", "")
        rows.append(f"| {r['capability']} | {link} | {text} ([results](docs/results.md{anchor}), {rev}) |")
    return "\n".join(rows) + "\n"


def readme_result(show, doc, e):
    if not doc or not doc.get("runs"):
        return "not measured yet"
    if show == "sweep":
        a = doc["aggregate"]
        part = "" if a["measured"] == a["seeds"] else f" (**{a['measured']} of {a['seeds']} seeds measured so far**)"
        return (f"{a['successes']}/{a['measured']} succeeded{part} (Wilson {wilson_text(a)}), "
                f"{a['dropped']} dropped")
    run = doc["runs"][0]
    o = run.get("object") or {}
    if show == "rotation":
        got = o.get("rotation_about_axis_rad")
        want = o.get("rotation_commanded_rad")
        return (f"{deg(got)} of {deg(want, 0)}, {'dropped' if o.get('dropped') else 'not dropped'}, "
                f"{run.get('outcome')}")
    if show == "seed_rotation":
        path = os.path.join(ROOT, e["scenario"])
        return (f"{deg(o.get('rotation_about_axis_rad'))} of {deg(o.get('rotation_commanded_rad'), 0)}; "
                f"the seed: {seed_tables.seed_result(path)}")
    if show == "lift":
        t = o.get("translation_m") or [0, 0, 0]
        return (f"lifted {t[2]:.3f} m [{t[2] / INCH:.2f} in], "
                f"{'dropped' if o.get('dropped') else 'not dropped'}")
    if show == "outcome":
        return (f"{run.get('outcome')}, {'dropped' if o.get('dropped') else 'not dropped'}, "
                f"the object turned {deg(o.get('rotation_angle_rad'), 2)}")
    if show == "calibration":
        c = run["calibration"]
        return (f"rms residual {c['rms_residual_m'] * 1e3:.3f} mm; finger-centre error "
                f"{min(c['fingertip_error_m']) * 1e3:.2f}–{max(c['fingertip_error_m']) * 1e3:.2f} mm, "
                f"uncalibrated {min(c['fingertip_error_uncalibrated_m']) * 1e3:.1f}–"
                f"{max(c['fingertip_error_uncalibrated_m']) * 1e3:.1f} mm")
    raise ValueError(f"readme: unknown show '{show}'")


def render_block(args, data_dir, fams, spec):
    kind, rest = args[0], args[1:]
    if kind == "seed_table":
        return seed_table(rest[0], data_dir, fams, rest[1:])
    if kind == "seeds":
        return seed_rows(rest[0], data_dir, fams, rest[1:])
    if kind == "face_switches":
        return face_switches(rest[0], data_dir, fams, rest[1:])
    if kind == "sweeps":
        return sweeps(rest[0], data_dir, fams, rest[1:])
    if kind == "runs":
        return runs(rest[0], data_dir, fams, rest[1:])
    if kind == "calibration":
        return calibration(rest[0], data_dir, fams, rest[1:])
    if kind == "families":
        return families_table(data_dir, fams)
    if kind == "readme":
        return readme(data_dir, fams, spec)
    raise ValueError(f"unknown block kind '{kind}'")


def inline_value(args, data_dir, fams):
    kind, ref = args
    family, eid = ref.split("/")
    if family not in fams or eid not in fams[family]["entries"]:
        raise ValueError(f"no entry '{ref}'")
    doc = load(data_dir, family, eid)
    if not doc or not doc.get("runs"):
        return "(not measured)"
    a, run = doc["aggregate"], doc["runs"][0]
    o = run.get("object") or {}
    err = a.get("error_deg") or {}
    if kind == "rot":
        return deg(o.get("rotation_about_axis_rad"))
    if kind == "rot2":
        return deg(o.get("rotation_about_axis_rad"), 2)
    if kind == "turned":  # the object's whole rotation, when none was commanded
        return deg(o.get("rotation_angle_rad"), 2)
    if kind == "rot_range":  # the rotation about the axis over the entry's seeds
        rots = [(r.get("object") or {}).get("rotation_about_axis_rad") for r in doc["runs"]]
        rots = [x * DEG for x in rots if x is not None]
        return f"{min(rots):.2f}°–{max(rots):.2f}°" if rots else "—"
    if kind == "pad_force":
        return f"{run.get('max_pad_force_n', 0):.1f} N"
    if kind == "tip_force":
        return f"{run.get('max_finger_normal_force_n', 0):.0f} N"
    if kind == "belief_err":
        b = (o.get("orientation_estimate") or {}).get("belief_error_rad")
        return "—" if b is None else deg(b, 2)
    if kind == "compliance":
        c = (run.get("compliance") or {}).get("measured_m_per_v")
        return "—" if c is None else f"{c * 1e3:.1f} mm/V"
    if kind == "offset_in":  # where the object ended against where the supervisor expects it
        f, c = o.get("final_position_m"), o.get("expected_centre_m")
        if not f or not c:
            return "—"
        return "(" + ", ".join(f"{(a - b) / INCH:.2f}" for a, b in zip(f, c)) + ") in"
    if kind == "moved_m":  # the object's whole translation
        t = o.get("translation_norm_m")
        return "—" if t is None else f"{t:.3f} m"
    if kind == "ball_moved":  # how far the calibration's touches moved the ball
        c = run.get("calibration") or {}
        d = c.get("max_object_displacement_m")
        return "—" if d is None else f"{d * 1e3:.2f} mm"
    if kind == "touches":
        return str((run.get("calibration") or {}).get("touches", "—"))
    if kind == "compliance_range":  # the measured compliance over the entry's seeds
        cs = [(r.get("compliance") or {}) for r in doc["runs"]]
        got = [c["measured_m_per_v"] * 1e3 for c in cs if c.get("measured") and c.get("measured_m_per_v")]
        if not got:
            return "—"
        left = len(cs) - len(got)
        return (f"{min(got):.1f}–{max(got):.1f} mm/V"
                + (f" ({left} of {len(cs)} runs with too few samples, which keep the told value)" if left else ""))
    if kind == "lifted":
        h = o.get("lifted_height_m")
        return "—" if h is None else f"{h / INCH:.2f} in"
    if kind == "err":
        return signed_deg(o.get("rotation_error_rad"), 1)
    if kind == "off_axis":
        return deg(o.get("off_axis_rotation_rad"))
    if kind == "sim":
        return f"{run.get('sim_time_s', 0):.0f} s"
    if kind == "successes":
        return f"{a['successes']}/{a['measured']}"
    if kind == "wilson":
        return wilson_text(a)
    if kind == "dropped":
        return f"{a['dropped']}"
    if kind in ("mean", "sd", "abs_median", "abs_p95"):
        return f"{err[kind]:+.2f}°" if kind == "mean" else f"{err[kind]:.2f}°"
    if kind == "range":
        return f"{err['min']:+.2f}° … {err['max']:+.2f}°"
    raise ValueError(f"unknown value kind '{kind}'")


def doc_files():
    """Every page a generated value may be in: the README and docs/*.md."""
    docs = sorted(f for f in os.listdir(os.path.join(ROOT, "docs")) if f.endswith(".md"))
    return ["README.md"] + [os.path.join("docs", f) for f in docs]


def render(families, data_dir, check=False, readme_spec=None, files=None):
    changed = []
    for rel in files or doc_files():
        path = os.path.join(ROOT, rel)
        with open(path) as f:
            text = f.read()

        def sub(m):
            args = m.group(2).split()
            for a in args[1:2]:
                if args[0] not in ("families", "readme") and a not in families:
                    sys.exit(f"results: {rel}: block '{m.group(2)}': no family '{a}'")
            return m.group(1) + render_block(args, data_dir, families, readme_spec or []) + m.group(4)

        def sub_inline(m):
            try:
                return m.group(1) + inline_value(m.group(2).split(), data_dir, families) + m.group(4)
            except (ValueError, KeyError) as e:
                sys.exit(f"results: {rel}: '{m.group(1)}': {e}")

        # Markers inside fenced code (an example in the docs) are left alone.
        parts = FENCE.split(text)
        new = "".join(p if k % 2 else INLINE.sub(sub_inline, BLOCK.sub(sub, p)) for k, p in enumerate(parts))
        if new != text:
            changed.append(rel)
            if not check:
                with open(path, "w") as f:
                    f.write(new)
    verb = "would change" if check else "rewrote"
    print(f"results: {verb} {', '.join(changed) if changed else 'nothing'}", file=sys.stderr)
    return 1 if check and changed else 0
