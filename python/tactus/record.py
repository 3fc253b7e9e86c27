"""tactus-record: a tactus session's LCM bus as an MCAP file with Foxglove schemas.

    tactus-record --out session.mcap                 # the daemon on tactus's URL, until Ctrl-C
    tactus-record --out session.mcap --duration-s 60 --lcm-url URL --prefix P
    tactus-record --from-log run.lcmlog --out run.mcap   # convert a recorded log
    tactus scenario FILE --mcap run.mcap             # a lockstep run (runs the conversion)

Foxglove and Lichtblick open the file with the 3D panel and plots; config/foxglove/tactus.json
is a layout for them (`tactus-record --layout FILE` writes it, from foxglove-sdk's layouts). Topics, all stamped with the message's
time (a log's own stamps: sim time for a scenario, receipt time for lcm-logger):

  /tf                      foxglove.FrameTransforms: palm → arm{f}/station → arm{f}/link1 ...
                           → arm{f}/fingertip for every status (the controller's joints), and
                           palm → object (the estimate) and palm → object_truth (simulator)
  /tactus/object           foxglove.PoseInFrame: the controller's estimate of the object
  /tactus/object_truth     foxglove.PoseInFrame: the simulator's truth (simulator only)
  /tactus/scene            foxglove.SceneUpdate: the object (estimate solid, truth wireframe
                           colour), each fingertip ball coloured by force, contact points and
                           normals where the pads feel contact
  /tactus/plan             foxglove.SceneUpdate: each released plan's fingertip paths
  /tactus/arms             foxglove.SceneUpdate, once: the PUMAs' meshes (models/), each
                           locked to its link's frame
  /tactus/events           foxglove.Log: state changes and notable events
  /tactus/status           JSON: state, faults, joints, pad volts, forces, contacts, timing
  /tactus/skill            JSON: skill, phase, progress, plan progress, steps, rotation

trajectory.csv stays a scenario's default record; MCAP is opt-in. docs/python.md, "MCAP".
"""
import argparse
import math
import pathlib
import signal
import sys
import time

import lcm
import numpy as np

from . import types
from .geometry import ArmChain, planned_tip_paths, rotation_matrix, wxyz
from .types import PlanChunks, channels, text
from .view import Bench, find_data_dir, force_colour

STATUS_SCHEMA = {
    "type": "object",
    "properties": {
        "sim_time": {"type": "number"}, "tick": {"type": "integer"},
        "state": {"type": "string"}, "faults": {"type": "integer"},
        "fault_text": {"type": "string"},
        "joints": {"type": "array", "items": {"type": "array", "items": {"type": "number"}}},
        "pad_volts": {"type": "array", "items": {"type": "array", "items": {"type": "number"}}},
        "max_force": {"type": "array", "items": {"type": "number"}},
        "in_contact": {"type": "array", "items": {"type": "boolean"}},
        "compute_p99_ns": {"type": "integer"}, "loop_overruns": {"type": "integer"},
    },
}
SKILL_SCHEMA = {
    "type": "object",
    "properties": {
        "sim_time": {"type": "number"}, "skill": {"type": "string"}, "phase": {"type": "string"},
        "progress": {"type": "number"}, "plan_progress": {"type": "number"},
        "steps": {"type": "integer"}, "rotated_deg": {"type": "number"},
        "regrasps": {"type": "integer"},
    },
}


class McapRecorder:
    """Turns tactus's LCM messages into the MCAP topics above (foxglove-sdk's writer)."""

    def __init__(self, path, bench, prefix=""):
        import foxglove
        from foxglove import channels as fc

        self.bench, self.ch = bench, channels(prefix)
        self.chain = ArmChain(bench.urdf)
        self.context = foxglove.Context()
        self.writer = foxglove.open_mcap(str(path), allow_overwrite=True, context=self.context)
        ctx = self.context
        self.tf = fc.FrameTransformsChannel("/tf", context=ctx)
        self.object_pose = fc.PoseInFrameChannel("/tactus/object", context=ctx)
        self.truth_pose = fc.PoseInFrameChannel("/tactus/object_truth", context=ctx)
        self.scene = fc.SceneUpdateChannel("/tactus/scene", context=ctx)
        self.plan = fc.SceneUpdateChannel("/tactus/plan", context=ctx)
        self.arms = fc.SceneUpdateChannel("/tactus/arms", context=ctx)
        self.events = fc.LogChannel("/tactus/events", context=ctx)
        self.status = foxglove.Channel("/tactus/status", schema=STATUS_SCHEMA, context=ctx)
        self.skill = foxglove.Channel("/tactus/skill", schema=SKILL_SCHEMA, context=ctx)
        self.counts = {}
        self._plans = PlanChunks()
        self._object = None  # the latest estimate: its kind and size shape the truth's entity

    def close(self):
        self.writer.close()

    def feed(self, channel, data, t_ns):
        ch = self.ch
        if channel == ch["status"]:
            self._status(types.status_t.decode(data), t_ns)
        elif channel == ch["object"]:
            self._estimate(types.object_estimate_t.decode(data), t_ns)
        elif channel == ch["sim_truth"]:
            self._truth(types.sim_truth_t.decode(data), t_ns)
        elif channel == ch["skill"]:
            m = types.skill_t.decode(data)
            self._log(self.skill, {
                "sim_time": m.sim_time, "skill": text(m.skill), "phase": text(m.phase),
                "progress": m.progress, "plan_progress": m.plan_progress, "steps": m.steps,
                "rotated_deg": math.degrees(m.rotated), "regrasps": m.regrasps}, t_ns, "skill")
        elif channel == ch["event"]:
            from foxglove.messages import Log, LogLevel

            m = types.event_t.decode(data)
            self._log(self.events, Log(timestamp=_stamp(t_ns), level=LogLevel.Info,
                                       message=text(m.text), name="tactusd"), t_ns, "events")
        elif channel == ch["trajectory"]:
            self._trajectory(types.trajectory_t.decode(data), t_ns)

    def _log(self, chan, msg, t_ns, name):
        chan.log(msg, log_time=t_ns)
        self.counts[name] = self.counts.get(name, 0) + 1

    def _arms(self, t_ns):
        """The arms' meshes, once: each link's STL locked to its frame (/tf moves them)."""
        from foxglove.messages import Color, ModelPrimitive, SceneEntity, SceneUpdate, Vector3

        entities = []
        for f in range(len(self.bench.stations)):
            for link, origin, data, (r, g, b, a) in self.chain.meshes:
                entities.append(SceneEntity(
                    timestamp=_stamp(t_ns), frame_id=f"arm{f + 1}/{link}",
                    id=f"arm{f + 1}/{link}", frame_locked=True,
                    models=[ModelPrimitive(pose=_pose(origin), scale=Vector3(x=1, y=1, z=1),
                                           color=Color(r=r, g=g, b=b, a=a),
                                           override_color=True, media_type="model/stl",
                                           data=data)]))
        self._log(self.arms, SceneUpdate(entities=entities), t_ns, "arms")

    def _status(self, m, t_ns):
        from foxglove.messages import FrameTransform, FrameTransforms

        if "arms" not in self.counts:
            self._arms(t_ns)
        stamp = _stamp(t_ns)
        tfs = []
        for f, X_PS in enumerate(self.bench.stations):
            arm = f"arm{f + 1}"
            tfs.append(_transform(FrameTransform, stamp, "palm", f"{arm}/station", X_PS))
            for parent, child, T in self.chain.transforms(m.joints[f]):
                tfs.append(_transform(FrameTransform, stamp, f"{arm}/{parent}", f"{arm}/{child}", T))
        self._log(self.tf, FrameTransforms(transforms=tfs), t_ns, "tf")
        self._log(self.status, {
            "sim_time": m.sim_time, "tick": m.tick, "state": text(m.state_name),
            "faults": m.faults, "fault_text": text(m.fault_text),
            "joints": [list(j) for j in m.joints], "pad_volts": [list(p) for p in m.pad_volts],
            "max_force": list(m.max_force), "in_contact": [bool(c) for c in m.in_contact],
            "compute_p99_ns": m.compute_p99_ns, "loop_overruns": m.loop_overruns}, t_ns, "status")

    def _estimate(self, o, t_ns):
        from foxglove.messages import (ArrowPrimitive, Color, FrameTransform, FrameTransforms,
                                       PoseInFrame, SceneEntity, SceneUpdate, SpherePrimitive,
                                       Vector3)

        self._object = o
        stamp = _stamp(t_ns)
        X = _pose_matrix(o.position, o.orientation)
        self._log(self.tf, FrameTransforms(transforms=[
            _transform(FrameTransform, stamp, "palm", "object", X)]), t_ns, "tf_object")
        self._log(self.object_pose, PoseInFrame(timestamp=stamp, frame_id="palm",
                                                pose=_pose(X)), t_ns, "object")
        spheres, arrows = [], []
        for f in range(4):
            r, g, b = force_colour(o.force[f])
            d = 2 * self.bench.tip_radius[f]
            spheres.append(SpherePrimitive(pose=_pose(_pose_matrix(o.fingertip[f])),
                                           size=Vector3(x=d, y=d, z=d),
                                           color=Color(r=r / 255, g=g / 255, b=b / 255, a=0.8)))
            if o.in_contact[f]:
                p, n = np.asarray(o.contact_point[f]), np.asarray(o.contact_normal[f])
                spheres.append(SpherePrimitive(pose=_pose(_pose_matrix(p)),
                                               size=Vector3(x=0.012, y=0.012, z=0.012),
                                               color=Color(r=1, g=0, b=1, a=1)))
                arrows.append(ArrowPrimitive(pose=_pose(_arrow_pose(p, n)), shaft_length=0.04,
                                             shaft_diameter=0.004, head_length=0.012,
                                             head_diameter=0.01, color=Color(r=1, g=0, b=1, a=1)))
        entities = [self._object_entity(SceneEntity, stamp, "object", "palm", X,
                                        Color(r=0.35, g=0.55, b=0.9, a=0.6)),
                    SceneEntity(timestamp=stamp, frame_id="palm", id="fingertips",
                                spheres=spheres, arrows=arrows)]
        self._log(self.scene, SceneUpdate(entities=entities), t_ns, "scene")

    def _object_entity(self, SceneEntity, stamp, id_, frame, X, colour):
        from foxglove.messages import CubePrimitive, SpherePrimitive, Vector3

        o = self._object
        d = 2 * o.size
        size = Vector3(x=d, y=d, z=d)
        if text(o.object).startswith("cube"):
            return SceneEntity(timestamp=stamp, frame_id=frame, id=id_,
                               cubes=[CubePrimitive(pose=_pose(X), size=size, color=colour)])
        return SceneEntity(timestamp=stamp, frame_id=frame, id=id_,
                           spheres=[SpherePrimitive(pose=_pose(X), size=size, color=colour)])

    def _truth(self, m, t_ns):
        from foxglove.messages import (Color, FrameTransform, FrameTransforms, PoseInFrame,
                                       SceneEntity, SceneUpdate)

        stamp = _stamp(t_ns)
        X = _pose_matrix(m.position, m.orientation)
        self._log(self.tf, FrameTransforms(transforms=[
            _transform(FrameTransform, stamp, "palm", "object_truth", X)]), t_ns, "tf_truth")
        self._log(self.truth_pose, PoseInFrame(timestamp=stamp, frame_id="palm", pose=_pose(X)),
                  t_ns, "object_truth")
        if self._object is not None:
            self._log(self.scene, SceneUpdate(entities=[self._object_entity(
                SceneEntity, stamp, "object_truth", "palm", X,
                Color(r=0.2, g=0.2, b=0.2, a=0.25))]), t_ns, "scene_truth")

    def _trajectory(self, m, t_ns):
        from foxglove.messages import (Color, LinePrimitive, LinePrimitiveLineType, Point3,
                                       SceneEntity, SceneUpdate)

        chunks = self._plans.add(m)
        if chunks is None:
            return
        lines = []
        for path in planned_tip_paths(self.bench, self.chain, PlanChunks.joints(chunks), 200):
            points = [Point3(x=c[0], y=c[1], z=c[2]) for c in path]
            lines.append(LinePrimitive(type=LinePrimitiveLineType.LineStrip, thickness=3,
                                       scale_invariant=True, points=points,
                                       color=Color(r=1, g=0.55, b=0, a=1)))
        self._log(self.plan, SceneUpdate(entities=[SceneEntity(
            timestamp=_stamp(t_ns), frame_id="palm", id="plan", lines=lines)]), t_ns, "plan")


def _stamp(t_ns):
    from foxglove.messages import Timestamp

    return Timestamp(t_ns // 1_000_000_000, t_ns % 1_000_000_000)


def _pose_matrix(p, q=(1.0, 0.0, 0.0, 0.0)):
    X = np.eye(4)
    X[:3, :3] = rotation_matrix(q)
    X[:3, 3] = p
    return X


def _arrow_pose(p, n):
    # Foxglove's arrow points along its pose's x: turn x onto n.
    x = np.asarray(n) / (np.linalg.norm(n) or 1.0)
    helper = np.array([0.0, 0.0, 1.0]) if abs(x[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    y = np.cross(helper, x)
    y /= np.linalg.norm(y)
    X = np.eye(4)
    X[:3, :3] = np.column_stack([x, y, np.cross(x, y)])
    X[:3, 3] = p
    return X


def _pose(X):
    from foxglove.messages import Pose, Quaternion, Vector3

    w, x, y, z = wxyz(X[:3, :3])
    return Pose(position=Vector3(x=X[0, 3], y=X[1, 3], z=X[2, 3]),
                orientation=Quaternion(x=x, y=y, z=z, w=w))


def _transform(FrameTransform, stamp, parent, child, X):
    from foxglove.messages import Quaternion, Vector3

    w, x, y, z = wxyz(X[:3, :3])
    return FrameTransform(timestamp=stamp, parent_frame_id=parent, child_frame_id=child,
                          translation=Vector3(x=X[0, 3], y=X[1, 3], z=X[2, 3]),
                          rotation=Quaternion(x=x, y=y, z=z, w=w))


def layout():
    """The Foxglove / Lichtblick layout for these files (config/foxglove/tactus.json): the 3D
    scene in the palm frame; the pad forces, the rotation and the skill's progress over time;
    the state's transitions; the events."""
    import foxglove.layouts as fl

    forces = [fl.PlotSeries(value=f"/tactus/status.max_force[{f}]", label=f"finger {f + 1} [N]")
              for f in range(4)]
    progress = [fl.PlotSeries(value="/tactus/skill.progress", label="command"),
                fl.PlotSeries(value="/tactus/skill.plan_progress", label="plan"),
                fl.PlotSeries(value="/tactus/skill.rotated_deg", label="rotated [deg]")]
    return fl.Layout(content=fl.SplitContainer(direction="row", items=[
        fl.SplitItem(proportion=3, content=fl.ThreeDeePanel(
            title="bench", config=fl.ThreeDeeConfig(follow_tf="palm"))),
        fl.SplitItem(proportion=2, content=fl.SplitContainer(direction="column", items=[
            fl.SplitItem(proportion=1, content=fl.PlotPanel(
                title="pad forces", config=fl.PlotConfig(paths=forces))),
            fl.SplitItem(proportion=1, content=fl.PlotPanel(
                title="skill", config=fl.PlotConfig(paths=progress))),
            fl.SplitItem(proportion=1, content=fl.StateTransitionsPanel(
                title="state", config=fl.StateTransitionsConfig(paths=[
                    fl.StateTransitionsSeries(value="/tactus/status.state", label="state"),
                    fl.StateTransitionsSeries(value="/tactus/skill.phase", label="phase")]))),
            fl.SplitItem(proportion=1, content=fl.LogPanel(title="events")),
        ])),
    ]))


def convert_log(log_path, out_path, bench, prefix=""):
    """An .lcmlog as MCAP, each message at its log time; returns the topics' message counts."""
    rec = McapRecorder(out_path, bench, prefix)
    log = lcm.EventLog(str(log_path), "r")
    try:
        for e in log:
            rec.feed(e.channel, e.data, e.timestamp * 1000)
    finally:
        log.close()
        rec.close()
    return rec.counts


def record_live(url, out_path, bench, prefix="", duration_s=0.0):
    """The bus at `url` as MCAP until `duration_s` passes (0: until SIGINT/SIGTERM)."""
    rec = McapRecorder(out_path, bench, prefix)
    lc = lcm.LCM(url)
    for name in ("status", "object", "skill", "sim_truth", "event", "trajectory"):
        lc.subscribe(rec.ch[name], lambda channel, data: rec.feed(channel, data, time.time_ns()))
    stop = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.append(True))
    start = time.monotonic()
    try:
        while not stop and (duration_s <= 0 or time.monotonic() - start < duration_s):
            lc.handle_timeout(100)
    finally:
        rec.close()
    return rec.counts


def main(argv=None):
    ap = argparse.ArgumentParser(prog="tactus-record", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", help="the MCAP file to write")
    ap.add_argument("--layout", help="write the Foxglove layout (JSON) here and exit ('-': stdout)")
    ap.add_argument("--from-log", help="convert this .lcmlog instead of listening")
    ap.add_argument("--lcm-url", default="udpm://239.255.76.67:7667?ttl=0")
    ap.add_argument("--prefix", default="", help="the daemon's lcm.channel_prefix")
    ap.add_argument("--duration-s", type=float, default=0.0, help="stop after this long (0: Ctrl-C)")
    ap.add_argument("--data-dir", help="the repository's root (config/, models/)")
    a = ap.parse_args(argv)
    if a.layout:
        text_ = layout().to_json()
        if a.layout == "-":
            print(text_)
        else:
            pathlib.Path(a.layout).write_text(text_ + "\n")
        return 0
    if not a.out:
        ap.error("--out FILE is required (or --layout)")
    try:
        bench = Bench(find_data_dir(a.data_dir))
        if a.from_log:
            counts = convert_log(a.from_log, a.out, bench, a.prefix)
        else:
            print(f"tactus-record: {a.lcm_url} -> {a.out} (Ctrl-C stops)", file=sys.stderr)
            counts = record_live(a.lcm_url, a.out, bench, a.prefix, a.duration_s)
    except (OSError, ValueError, KeyError) as e:
        print(f"tactus-record: {e}", file=sys.stderr)
        return 1
    print(f"tactus-record: {a.out}: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())),
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
