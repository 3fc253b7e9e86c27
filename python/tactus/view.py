"""tactus-view: the bench in the browser, live (viser).

    tactus-view                          # the daemon on tactus's LCM URL (udpm, ttl=0)
    tactus-view --lcm-url URL --prefix P
    tactus-view --log session.lcmlog     # a recorded session, with a time slider
    then open http://127.0.0.1:8080

It draws the four PUMAs from models/ with their meshes at the joints status reports, the six
pads of every fingertip coloured by their force (config/haptics.yaml's layout and curve) and
each fingertip ball by its largest, the object where the controller believes
it is (TACTUS_OBJECT) and, on the simulator, where it really is (TACTUS_SIM_TRUTH, drawn as a
wireframe), the contact points and normals the controller computes, and the planned
fingertip paths of the latest plan (TACTUS_TRAJECTORY); an overlay gives the supervisor's
state, the active skill, its phase and progress and the faults, and a plot the object's
rotation about the palm's z against the rotate commands. It only listens: it sends nothing
and adds nothing to the control tick. docs/python.md, "Live view".

The bench's geometry (station poses, the URDF) comes from the data folder: --data-dir, else
$TACTUS_DATA_DIR, else the first folder above the working directory that holds
config/testbed.yaml.
"""
import argparse
import math
import os
import pathlib
import sys
import threading
import time

import lcm
import numpy as np

from . import types
from .geometry import (ArmChain, planned_tip_paths, rotation_matrix, rotation_step,
                       tip_ball_centre, wxyz)
from .types import PlanChunks, channels, text

INCH = 0.0254
SATURATION_N = 13.3  # the pads' saturation (docs/haptics.md): the colour scale's top


# ---------------------------------------------------------------------------------------------
# The bench's geometry


class Bench:
    """Where the arms stand and what they are: from config/testbed.yaml and its URDF."""

    def __init__(self, data_dir):
        import yaml

        self.data_dir = pathlib.Path(data_dir)
        testbed = self.data_dir / "config" / "testbed.yaml"
        with open(testbed) as f:
            cfg = yaml.safe_load(f)
        self.urdf = (testbed.parent / cfg["model"]["urdf"]).resolve()
        self.base_link = cfg["model"].get("base_link", "station")
        self.tip_link = cfg["model"].get("tip_link", "fingertip")
        self.stations = []  # 4x4 X_PS per arm
        for i, s in enumerate(cfg["stations"]):
            X = np.eye(4)
            X[:3, :3] = np.array(s["rotation"], dtype=float)
            X[:3, 3] = _length(s, "position", f"{testbed}: stations[{i}]")
            self.stations.append(X)
        self.tip_radius = [float(_length(f, "tip_radius", f"{testbed}: fingers[{i}]"))
                           for i, f in enumerate(cfg["fingers"])]
        # The pads on each tip ball (config/haptics.yaml: (u, v) arc lengths on its chart) and
        # the sensors' curve, V = s (F / 1 N)^p up to saturation (docs/haptics.md).
        haptics = self.data_dir / "config" / "haptics.yaml"
        with open(haptics) as f:
            h = yaml.safe_load(f)
        self.pads = [(float(_length(p, "u", f"{haptics}: pads[{k}]")),
                      float(_length(p, "v", f"{haptics}: pads[{k}]")))
                     for k, p in enumerate(h["pads"])]
        cal = h["calibration"]
        self.pad_sensitivity_v = float(cal.get("sensitivity_v", 1.0))
        self.pad_exponent = float(cal.get("exponent", 1.0))

    def pad_force_n(self, volts):
        """A pad's force from its volts, by the sensors' curve [N]."""
        return (max(volts, 0.0) / self.pad_sensitivity_v) ** (1.0 / self.pad_exponent)

    def pad_points(self, X_Pf, finger):
        """The pads' centres on finger `finger`'s tip ball, palm frame, from its fingertip
        pose X_Pf: F = f − r_f x, p = F + r_f (cos u cos v, cos u sin v, sin u), with u, v
        the pads' arc lengths over r_f."""
        r = self.tip_radius[finger]
        F = tip_ball_centre(X_Pf, r)
        out = []
        for u_m, v_m in self.pads:
            u, v = u_m / r, v_m / r
            local = r * np.array([math.cos(u) * math.cos(v), math.cos(u) * math.sin(v), math.sin(u)])
            out.append(F + X_Pf[:3, :3] @ local)
        return out


def _length(d, key, where):
    if key + "_m" in d:
        return np.asarray(d[key + "_m"], dtype=float)
    if key + "_in" in d:
        return np.asarray(d[key + "_in"], dtype=float) * INCH
    raise ValueError(f"{where}: no {key}_m or {key}_in")


def find_data_dir(given=None):
    """--data-dir, $TACTUS_DATA_DIR, or the nearest folder above the working directory with
    config/testbed.yaml."""
    for d in (given, os.environ.get("TACTUS_DATA_DIR")):
        if d:
            if not (pathlib.Path(d) / "config" / "testbed.yaml").is_file():
                raise FileNotFoundError(f"{d}: no config/testbed.yaml (give the repository's root)")
            return pathlib.Path(d)
    here = pathlib.Path.cwd().resolve()
    for d in (here, *here.parents):
        if (d / "config" / "testbed.yaml").is_file():
            return d
    raise FileNotFoundError("no config/testbed.yaml above the working directory: "
                            "give --data-dir (the repository's root) or set TACTUS_DATA_DIR")


# ---------------------------------------------------------------------------------------------
# What the bus says: the latest of each message, the plan, the rotation's history


class BusState:
    """The latest message of each kind and what accumulates (plans, the rotation plot).
    Fed by one thread (the LCM loop or the log's cursor), read by the drawing thread."""

    def __init__(self, prefix=""):
        self.ch = channels(prefix)
        self.lock = threading.Lock()
        self.status = self.object = self.skill = self.truth = None
        self.plan = None          # (plan_id, kind, joints samples x 24)
        self._plans = PlanChunks()
        self.history = {"t": [], "truth": [], "estimate": [], "commanded": []}
        self._commanded = 0.0
        self._last_truth = None
        self._truth_about_z = 0.0
        self.messages = 0
        self.version = 0  # bumped with every message: the drawer redraws on change

    def feed(self, channel, data):
        ch = self.ch
        with self.lock:
            self.messages += 1
            self.version += 1
            if channel == ch["status"]:
                self.status = types.status_t.decode(data)
            elif channel == ch["object"]:
                self.object = types.object_estimate_t.decode(data)
                self._record()
            elif channel == ch["skill"]:
                self.skill = types.skill_t.decode(data)
            elif channel == ch["sim_truth"]:
                self.truth = types.sim_truth_t.decode(data)
                self._advance_truth(self.truth.orientation)
            elif channel == ch["command"]:
                try:
                    m = types.command_t.decode(data)
                except ValueError:
                    return
                if 0 <= m.kind < len(types.COMMAND_KINDS) and \
                        types.COMMAND_KINDS[m.kind] == "rotate":
                    n = math.sqrt(sum(v * v for v in m.vector)) or 1.0
                    self._commanded += m.angle * m.vector[2] / n
            elif channel == ch["trajectory"]:
                self._chunk(types.trajectory_t.decode(data))

    def _advance_truth(self, q):
        # Unwrapped rotation about palm z: the sum of each step's rotation vector's z.
        if self._last_truth is not None:
            self._truth_about_z += rotation_step(self._last_truth, q)[2]
        self._last_truth = tuple(q)

    def _record(self):
        o, h = self.object, self.history
        if h["t"] and o.sim_time <= h["t"][-1]:
            return
        R = rotation_matrix(o.orientation)
        h["t"].append(o.sim_time)
        h["estimate"].append(math.degrees(math.atan2(R[1, 0], R[0, 0])))
        h["truth"].append(math.degrees(self._truth_about_z) if self.truth is not None
                          else float("nan"))
        h["commanded"].append(math.degrees(self._commanded))
        for k in h:  # the last 60 s at most
            del h[k][:-6000]

    def _chunk(self, m):
        chunks = self._plans.add(m)
        if chunks is not None:
            self.plan = (m.plan_id, text(m.kind), PlanChunks.joints(chunks))


def force_colour(f):
    """Green at rest, through yellow, to red at the pads' saturation."""
    u = min(max(f / SATURATION_N, 0.0), 1.0)
    return (int(255 * min(1.0, 2 * u)), int(255 * min(1.0, 2 * (1 - u))), 40)


# ---------------------------------------------------------------------------------------------
# The scene


class View:
    """The viser scene and overlay of one BusState."""

    def __init__(self, server, bench):
        import yourdfpy
        from viser.extras import ViserUrdf

        self.server, self.bench = server, bench
        scene = server.scene
        scene.set_up_direction("+z")
        # The hand's middle: between the stations, at about the grasp's height.
        self.centre = np.mean([X[:3, 3] for X in bench.stations], axis=0) + (0.0, 0.0, 0.3)
        server.initial_camera.look_at = tuple(self.centre)
        server.initial_camera.position = tuple(self.centre + (0.9, -1.4, 0.9))
        scene.add_grid("/floor", width=2.5, height=2.5, cell_size=0.1,
                       position=(self.centre[0], self.centre[1], -0.01))
        self.urdf = yourdfpy.URDF.load(
            bench.urdf, build_scene_graph=True, load_meshes=True,
            filename_handler=lambda fname: str(bench.urdf.parent / fname))
        self.chain = ArmChain(bench.urdf)  # the fingertips' poses, for the pads and plans
        self.arms, self.tips = [], []
        for i, X in enumerate(bench.stations):
            scene.add_frame(f"/arm{i + 1}", show_axes=False, position=X[:3, 3], wxyz=wxyz(X[:3, :3]))
            arm = ViserUrdf(server, self.urdf, root_node_name=f"/arm{i + 1}")
            arm.update_cfg(np.zeros(6))
            self.arms.append(arm)
            self.tips.append(scene.add_icosphere(f"/tips/finger{i + 1}", radius=bench.tip_radius[i],
                                                 color=force_colour(0.0), opacity=0.8,
                                                 visible=False))  # placed by TACTUS_OBJECT
        self.estimate = None  # drawn once the object's size is known
        self.truth = None
        self.contacts = scene.add_point_cloud("/contacts", np.zeros((0, 3)), (255, 0, 255),
                                              point_size=0.012, point_shape="circle")
        self.pads = scene.add_point_cloud("/pads", np.zeros((0, 3)), (0, 200, 0),
                                          point_size=0.006, point_shape="circle")
        self.normals = None
        self.plan_id = None
        self.plan_lines = None
        gui = server.gui
        self.overlay = gui.add_markdown("waiting for the daemon's status ...")
        self.plot = None
        self._plotted_at = 0.0
        self.drawn_version = None

    def _object(self, o, name, colour, wireframe, opacity):
        scene = self.server.scene
        if text(o.object).startswith("cube"):
            d = 2 * o.size
            return scene.add_box(name, color=colour, dimensions=(d, d, d), wireframe=wireframe,
                                 opacity=opacity)
        return scene.add_icosphere(name, radius=o.size, color=colour, wireframe=wireframe,
                                   opacity=opacity, subdivisions=4)

    def draw(self, bus):
        with bus.lock:
            if (id(bus), bus.version) == self.drawn_version:  # a log seeks back with a new bus
                return
            self.drawn_version = (id(bus), bus.version)
            status, obj, skill, truth, plan = bus.status, bus.object, bus.skill, bus.truth, bus.plan
            history = {k: list(v) for k, v in bus.history.items()}
        if status is not None:
            points, colours = [], []
            for f, arm in enumerate(self.arms):
                q = np.asarray(status.joints[f])
                arm.update_cfg(q)
                points += self.bench.pad_points(self.chain.fingertip(self.bench.stations[f], q), f)
                colours += [force_colour(self.bench.pad_force_n(v)) for v in status.pad_volts[f]]
            self.pads.points = np.asarray(points)
            self.pads.colors = np.asarray(colours, dtype=np.uint8)
        if obj is not None:
            if self.estimate is None:
                self.estimate = self._object(obj, "/object/estimate", (90, 140, 230), False, 0.55)
            self.estimate.position = tuple(obj.position)
            self.estimate.wxyz = tuple(obj.orientation)
            pts, segs = [], []
            for f in range(4):
                self.tips[f].position = tuple(obj.fingertip[f])
                self.tips[f].color = force_colour(obj.force[f])
                self.tips[f].visible = True
                if obj.in_contact[f]:
                    p, n = np.asarray(obj.contact_point[f]), np.asarray(obj.contact_normal[f])
                    pts.append(p)
                    segs.append([p, p + 0.05 * n])
            self.contacts.points = np.asarray(pts).reshape(-1, 3)
            self.contacts.colors = np.tile(np.array([[255, 0, 255]], dtype=np.uint8),
                                           (len(pts), 1))
            if self.normals is not None:
                self.normals.remove()
                self.normals = None
            if segs:
                self.normals = self.server.scene.add_line_segments(
                    "/normals", np.asarray(segs), (255, 0, 255), thickness=3.0,
                    thickness_units="screen")
        if truth is not None and obj is not None:
            if self.truth is None:
                self.truth = self._object(obj, "/object/truth", (40, 40, 40), True, None)
            self.truth.position = tuple(truth.position)
            self.truth.wxyz = tuple(truth.orientation)
        if plan is not None and plan[0] != self.plan_id:
            self._draw_plan(plan)
        self.overlay.content = _overlay_text(status, skill, obj, truth)
        self._draw_plot(history)

    def _draw_plan(self, plan):
        plan_id, kind, q = plan
        self.plan_id = plan_id
        segs = []
        for path in planned_tip_paths(self.bench, self.chain, q, 150):
            segs += [[a, b] for a, b in zip(path, path[1:])]
        if self.plan_lines is not None:
            self.plan_lines.remove()
            self.plan_lines = None
        if segs:
            self.plan_lines = self.server.scene.add_line_segments(
                "/plan", np.asarray(segs), (255, 140, 0), thickness=2.0, thickness_units="screen")

    def _draw_plot(self, h):
        # Twice a second: the whole history goes to the browser with each update.
        now = time.monotonic()
        if len(h["t"]) < 2 or now - self._plotted_at < 0.5:
            return
        self._plotted_at = now
        from viser import uplot

        estimate = np.degrees(np.unwrap(np.radians(np.asarray(h["estimate"], dtype=float))))
        truth = np.asarray(h["truth"], dtype=float)
        truth = np.where(np.isnan(truth), estimate, truth)  # no truth off the simulator
        data = (np.asarray(h["t"], dtype=float), np.asarray(h["commanded"], dtype=float),
                estimate, truth)
        if self.plot is None:
            self.plot = self.server.gui.add_uplot(
                data, (uplot.Series(label="t [s]"),
                       uplot.Series(label="commanded [deg]", stroke="black", dash=(6, 4)),
                       uplot.Series(label="controller [deg]", stroke="royalblue"),
                       uplot.Series(label="truth [deg]", stroke="darkorange")),
                title="rotation about palm z", aspect=1.6,
                scales={"x": uplot.Scale(time=False), "y": uplot.Scale(auto=True)})
        else:
            self.plot.data = data


def _overlay_text(status, skill, obj, truth):
    if status is None:
        return "waiting for the daemon's status ..."
    state = text(status.state_name)
    lines = [f"**{state}** at {status.sim_time:.2f} s (tick {status.tick})"]
    if skill is not None and text(skill.skill):
        progress = f", {100 * skill.progress:.0f} %" if skill.progress >= 0 else ""
        plan = f", plan {100 * skill.plan_progress:.0f} %" if skill.plan_progress >= 0 else ""
        phase = text(skill.phase)
        lines.append(f"skill **{text(skill.skill)}**" + (f": {phase}" if phase else "") +
                     progress + plan)
    if skill is not None and skill.steps:
        lines.append(f"{skill.steps} steps, {math.degrees(skill.rotated):.1f}° planned, "
                     f"{skill.regrasps} regrasps")
    if status.faults:
        names = [n for bit, n in types.FAULT_BITS.items() if status.faults & bit]
        lines.append(f"faults: **{', '.join(names)}** {text(status.fault_text)}")
    if obj is not None:
        lines.append(f"{text(obj.object)}, " + ("held" if obj.holding else "not held") +
                     ", contacts " + "".join("●" if c else "○" for c in obj.in_contact))
    if truth is not None:
        lines.append("simulated bench: the wireframe is the truth")
    return "  \n".join(lines)


# ---------------------------------------------------------------------------------------------
# Sources


def listen(bus, url, stop):
    """Feeds `bus` from LCM at `url` until `stop` is set."""
    lc = lcm.LCM(url)
    for name in ("status", "object", "skill", "sim_truth", "command", "trajectory"):
        lc.subscribe(bus.ch[name], lambda channel, data: bus.feed(channel, data))
    while not stop.is_set():
        lc.handle_timeout(50)


class LogCursor:
    """A recorded session: its messages in order, fed to a BusState up to a time."""

    def __init__(self, path, prefix=""):
        log = lcm.EventLog(str(path), "r")
        try:
            self.events = [(e.timestamp, e.channel, e.data) for e in log]
        finally:
            log.close()
        if not self.events:
            raise ValueError(f"{path}: an empty log")
        self.t0 = self.events[0][0]
        self.duration_s = (self.events[-1][0] - self.t0) / 1e6
        self.prefix = prefix
        self.bus = BusState(prefix)
        self.next = 0

    def seek(self, t_s):
        """The bus as it was `t_s` into the log (replays from the start when going back)."""
        target = self.t0 + int(t_s * 1e6)
        if self.next > 0 and self.events[self.next - 1][0] > target:
            self.bus, self.next = BusState(self.prefix), 0
        while self.next < len(self.events) and self.events[self.next][0] <= target:
            _, channel, data = self.events[self.next]
            self.bus.feed(channel, data)
            self.next += 1
        return self.bus


def main(argv=None):
    ap = argparse.ArgumentParser(prog="tactus-view", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lcm-url", default="udpm://239.255.76.67:7667?ttl=0")
    ap.add_argument("--prefix", default="", help="the daemon's lcm.channel_prefix")
    ap.add_argument("--log", help="view a recorded session (.lcmlog) with a time slider")
    ap.add_argument("--host", default="127.0.0.1", help="serve on this address (default: local only)")
    ap.add_argument("--port", type=int, default=8080)
    ap.add_argument("--data-dir", help="the repository's root (config/, models/)")
    ap.add_argument("--rate-hz", type=float, default=30.0, help="redraws per second")
    ap.add_argument("--exit-after-s", type=float, default=0.0, help="stop after this long (tests)")
    a = ap.parse_args(argv)
    try:
        bench = Bench(find_data_dir(a.data_dir))
        cursor = LogCursor(a.log, a.prefix) if a.log else None
    except (OSError, ValueError, KeyError) as e:
        print(f"tactus-view: {e}", file=sys.stderr)
        return 2
    import viser

    server = viser.ViserServer(host=a.host, port=a.port, verbose=False)
    view = View(server, bench)
    stop = threading.Event()
    if cursor is None:
        bus = BusState(a.prefix)
        threading.Thread(target=listen, args=(bus, a.lcm_url, stop), daemon=True).start()
        source = f"LCM {a.lcm_url}" + (f", prefix {a.prefix}" if a.prefix else "")
    else:
        slider = server.gui.add_slider("time [s]", min=0.0, max=max(cursor.duration_s, 0.01),
                                       step=0.01, initial_value=cursor.duration_s)
        play = server.gui.add_checkbox("play", initial_value=False)
        bus = cursor.seek(cursor.duration_s)
        source = f"log {a.log} ({cursor.duration_s:.1f} s)"
    print(f"tactus-view: http://{a.host}:{a.port} ({source})", flush=True)
    start = time.monotonic()
    try:
        while not a.exit_after_s or time.monotonic() - start < a.exit_after_s:
            if cursor is not None:
                if play.value and slider.value < cursor.duration_s:
                    slider.value = min(cursor.duration_s, slider.value + 1.0 / a.rate_hz)
                bus = cursor.seek(slider.value)
            view.draw(bus)
            time.sleep(1.0 / a.rate_hz)
    except KeyboardInterrupt:
        pass
    finally:
        stop.set()
        server.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
