"""tactus.log: an LCM log of a tactus session (lcm-logger) as pandas DataFrames.

    frames = tactus.log.read_log("session.lcmlog")
    frames.status[["time_s", "state", "q1_1_rad"]]
    frames.events.text

One DataFrame per channel kind: `status`, `events`, `acks`, `commands`, `trajectories`:
every released plan, reassembled from its chunks, a row per sample (`plan_id`, `kind`, `t_s`
from the plan's start, `q{f}_{j}_rad`; a plan with a chunk missing is left out and counted
in `other`), and what comes with every status (docs/interfaces.md, "What the hand is
doing"): `objects`, the controller's estimate (`obj_x_m`.., `obj_qw`.., per finger
`tip{f}_*_m`, `in_contact{f}`, `contact{f}_*_m`, `normal{f}_*`, `force{f}_n`), `skills`
(`skill`, `phase`, `progress`, `plan_progress`, `steps`, `rotated_rad`, `regrasps`) and, from
the simulator only, `truth` (the same object and fingertip names, `touching{f}`,
`normal_force{f}_n`). The status columns
use the names of a scenario's trajectory.csv where the two carry the same thing (`time_s`,
`state`, `faults`, `q{f}_{j}_rad`, `counts{f}_{j}`, `pad{f}_{k}_v`; docs/scenarios.md), then
what only status has. `log_utime` is when lcm-logger received the message [µs].

  tactus-log FILE [--prefix P] [--out DIR] [--report DIR]
                   the frames' sizes; CSVs in --out; a report folder in --report

`write_report(frames, DIR)` makes the report folder `tactus scenario --report` makes from a
run (tactus.report), from what the log holds: trajectory.csv with the status columns of the
same names, summary.json (the final state and faults, the loop's timing, each command as a
step with its answer), and the plots of the pads, joints, states and timing; there is no
ground truth in a log, so no object or fingertip plots.
"""
import argparse
import dataclasses
import json
import pathlib
import re
import sys

import lcm
import pandas as pd

from . import types
from .types import COMMAND_KINDS, STATES, channels, text


@dataclasses.dataclass
class LogFrames:
    status: pd.DataFrame
    events: pd.DataFrame
    acks: pd.DataFrame
    commands: pd.DataFrame
    trajectories: pd.DataFrame
    other: dict  # channel -> message count, for channels that are not tactus's
    objects: pd.DataFrame = dataclasses.field(default_factory=pd.DataFrame)
    skills: pd.DataFrame = dataclasses.field(default_factory=pd.DataFrame)
    truth: pd.DataFrame = dataclasses.field(default_factory=pd.DataFrame)

    def __iter__(self):
        return iter([("status", self.status), ("events", self.events), ("acks", self.acks),
                     ("commands", self.commands), ("trajectories", self.trajectories),
                     ("objects", self.objects), ("skills", self.skills), ("truth", self.truth)])


def _state(i):
    return STATES[i] if 0 <= i < len(STATES) else f"state {i}"


def _status_row(m, log_utime):
    row = {"time_s": m.sim_time, "state": text(m.state_name), "faults": m.faults}
    for f in range(4):
        for j in range(6):
            row[f"q{f + 1}_{j + 1}_rad"] = m.joints[f][j]
    for f in range(4):
        for j in range(6):
            row[f"counts{f + 1}_{j + 1}"] = m.motor_counts[f][j]
    for f in range(4):
        for k in range(6):
            row[f"pad{f + 1}_{k + 1}_v"] = m.pad_volts[f][k]
    for f in range(4):
        row[f"max_force{f + 1}_n"] = m.max_force[f]
        row[f"in_contact{f + 1}"] = bool(m.in_contact[f])
    row.update(utime=m.utime, log_utime=log_utime, tick=m.tick, fault_text=text(m.fault_text),
               lease_client=m.lease_client, loop_ticks=m.loop_ticks,
               loop_overruns=m.loop_overruns, wake_p99_ns=m.wake_p99_ns,
               compute_p99_ns=m.compute_p99_ns)
    return row


def _xyz(row, name, v):
    for axis, x in zip("xyz", v):
        row[f"{name}_{axis}_m"] = x


def _pose_row(m, log_utime):
    row = {"time_s": m.sim_time, "tick": m.tick}
    _xyz(row, "obj", m.position)
    for c, q in zip("wxyz", m.orientation):
        row[f"obj_q{c}"] = q
    for f in range(4):
        _xyz(row, f"tip{f + 1}", m.fingertip[f])
        _xyz(row, f"contact{f + 1}", m.contact_point[f])
    row.update(utime=m.utime, log_utime=log_utime)
    return row


def _object_row(m, log_utime):
    row = _pose_row(m, log_utime)
    row.update(holding=bool(m.holding), object=text(m.object), size_m=m.size)
    for f in range(4):
        row[f"in_contact{f + 1}"] = bool(m.in_contact[f])
        for axis, x in zip("xyz", m.contact_normal[f]):
            row[f"normal{f + 1}_{axis}"] = x
        row[f"force{f + 1}_n"] = m.force[f]
    return row


def _truth_row(m, log_utime):
    row = _pose_row(m, log_utime)
    for f in range(4):
        row[f"touching{f + 1}"] = bool(m.touching[f])
        row[f"normal_force{f + 1}_n"] = m.normal_force[f]
    row["support_contacts"] = m.support_contacts
    return row


def _skill_row(m, log_utime):
    return {"time_s": m.sim_time, "tick": m.tick, "state": _state(m.state),
            "skill": text(m.skill), "phase": text(m.phase), "progress": m.progress,
            "plan_progress": m.plan_progress, "steps": m.steps, "rotated_rad": m.rotated,
            "regrasps": m.regrasps, "utime": m.utime, "log_utime": log_utime}


def _kind(i):
    return COMMAND_KINDS[i] if 0 <= i < len(COMMAND_KINDS) else str(i)


def read_log(path, prefix=""):
    """Reads an .lcmlog (lcm-logger) of a tactus session on channel prefix `prefix`."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such log")
    ch = channels(prefix)
    rows = {"status": [], "events": [], "acks": [], "commands": [], "objects": [], "skills": [],
            "truth": []}
    other = {}
    plans, whole = types.PlanChunks(), []  # the plans with every chunk, in arrival order
    log = lcm.EventLog(str(path), "r")
    try:
        for e in log:
            if e.channel == ch["status"]:
                rows["status"].append(_status_row(types.status_t.decode(e.data), e.timestamp))
            elif e.channel == ch["event"]:
                m = types.event_t.decode(e.data)
                rows["events"].append({"time_s": m.sim_time, "seq": m.seq,
                                       "from_state": _state(m.from_state),
                                       "to_state": _state(m.to_state), "text": text(m.text),
                                       "utime": m.utime, "log_utime": e.timestamp})
            elif e.channel == ch["command_ack"]:
                m = types.command_ack_t.decode(e.data)
                rows["acks"].append({"client_id": m.client_id, "seq": m.seq, "kind": _kind(m.kind),
                                     "accepted": bool(m.accepted), "code": m.code,
                                     "reason": text(m.reason), "utime": m.utime,
                                     "log_utime": e.timestamp})
            elif e.channel == ch["command"]:
                try:
                    m = types.command_t.decode(e.data)
                except ValueError:  # garbage on the command channel is logged too
                    other["undecodable " + e.channel] = other.get("undecodable " + e.channel, 0) + 1
                    continue
                rows["commands"].append({"client_id": m.client_id, "seq": m.seq,
                                         "kind": _kind(m.kind), "utime": m.utime,
                                         "log_utime": e.timestamp})
            elif e.channel == ch["object"]:
                rows["objects"].append(_object_row(types.object_estimate_t.decode(e.data),
                                                   e.timestamp))
            elif e.channel == ch["skill"]:
                rows["skills"].append(_skill_row(types.skill_t.decode(e.data), e.timestamp))
            elif e.channel == ch["sim_truth"]:
                rows["truth"].append(_truth_row(types.sim_truth_t.decode(e.data), e.timestamp))
            elif e.channel == ch["trajectory"]:
                m = types.trajectory_t.decode(e.data)
                chunks = plans.add(m)
                if chunks is not None:
                    whole.append(chunks)
            else:
                other[e.channel] = other.get(e.channel, 0) + 1
    finally:
        log.close()
    return LogFrames(**{k: pd.DataFrame(v) for k, v in rows.items()},
                     trajectories=_plans_frame(whole, plans, other), other=other)


def _plans_frame(whole, plans, other):
    if plans.pending:
        other["incomplete plans"] = other.get("incomplete plans", 0) + len(plans.pending)
    rows = []
    for chunks in sorted(whole, key=lambda c: c[0].plan_id):
        kind = text(chunks[0].kind)
        for m in chunks:
            for k in range(m.num_samples):
                row = {"plan_id": m.plan_id, "kind": kind, "sample": m.first_sample + k,
                       "t_s": m.time[k]}
                for f in range(4):
                    for j in range(6):
                        row[f"q{f + 1}_{j + 1}_rad"] = m.joints[k][f * 6 + j]
                rows.append(row)
    return pd.DataFrame(rows)


_CSV_COLUMN = re.compile(r"q\d_\d_rad|counts\d_\d|pad\d_\d_v")  # as trajectory.csv names them


def write_report(frames, out_dir, title="recorded session"):
    """The report folder of a logged session in `out_dir` (see the module's text); returns
    the path of its index.html."""
    from . import report  # matplotlib, only here

    status = frames.status
    if status.empty:
        raise ValueError("the log has no status messages: nothing to report")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    columns = ["time_s", "state", "faults"] + [c for c in status.columns if _CSV_COLUMN.fullmatch(c)]
    status[columns].to_csv(out / "trajectory.csv", index=False)
    last = status.iloc[-1]
    acks = frames.acks
    steps = []
    for i, a in enumerate(acks[acks.kind != "heartbeat"].itertuples()):
        sent = status.time_s[(status.log_utime <= a.log_utime)]
        steps.append({"index": i, "name": a.kind,
                      "result": "accepted" if a.accepted else f"refused ({a.code})",
                      "sent_s": float(sent.iloc[-1]) if len(sent) else None,
                      "completed_s": None, "detail": a.reason})
    from .types import FAULT_BITS
    summary = {"scenario": title, "outcome": "recorded",
               "reason": "an LCM log, not a scenario run",
               "final_state": last.state,
               "faults": [name for bit, name in FAULT_BITS.items() if int(last.faults) & bit],
               "sim_time_s": float(last.time_s), "ticks": int(last.tick), "steps": steps,
               "loop": {"ticks": int(last.loop_ticks), "overruns": int(last.loop_overruns),
                        "compute_p99_us": float(last.compute_p99_ns) / 1e3}}
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    if report.main([str(out)]) != 0:
        raise RuntimeError(f"tactus.report failed on {out}")
    return out / "index.html"


def main(argv=None):
    ap = argparse.ArgumentParser(prog="tactus-log", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("log")
    ap.add_argument("--prefix", default="")
    ap.add_argument("--out", help="write status.csv, events.csv, acks.csv, commands.csv here")
    ap.add_argument("--report", help="write a report folder here (as tactus scenario --report)")
    a = ap.parse_args(argv)
    try:
        frames = read_log(a.log, a.prefix)
    except (OSError, ValueError) as e:
        print(f"tactus-log: {e}", file=sys.stderr)
        return 1
    for name, df in frames:
        print(f"{name}: {len(df)} rows")
    for channel, n in sorted(frames.other.items()):
        print(f"{channel}: {n} messages (not read)")
    if a.out:
        out = pathlib.Path(a.out)
        out.mkdir(parents=True, exist_ok=True)
        for name, df in frames:
            df.to_csv(out / f"{name}.csv", index=False)
        print(f"tactus-log: CSVs in {out}")
    if a.report:
        try:
            print(f"tactus-log: report {write_report(frames, a.report, pathlib.Path(a.log).name)}")
        except (ValueError, RuntimeError) as e:
            print(f"tactus-log: {e}", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
