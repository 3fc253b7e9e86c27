"""tactus.Client: drive tactusd over LCM from Python.

    with tactus.Client() as hand:            # udpm://239.255.76.67:7667?ttl=0
        hand.enable()
        hand.acquire()                       # returns when the motion ends; the lease is kept
        hand.rotate(axis=(0, 0, 1), angle_deg=30)
        hand.release()

Every command of the CLI (`tactus send`) is a method with typed arguments. A motion
command returns once the motion has ended (wait=False: at once, while a lease keeper
heart-beats in the background until it ends). A refusal raises CommandRefused with the
daemon's code and reason; no answer raises NoAnswer. Closing the client stops the
heartbeats: the daemon then stops the motion within its lease (0.25 s) and holds.
Protocol: docs/interfaces.md; this package: docs/python.md.
"""
import dataclasses
import math
import queue
import random
import threading
import time

import lcm

from . import types
from .types import COMMAND_KINDS, MOTION_KINDS, REJECT_CODES, STATES, channels, text

DEFAULT_URL = "udpm://239.255.76.67:7667?ttl=0"
_AT_REST = {"disabled", "idle", "holding", "fault", "aborted"}


class TactusError(Exception):
    """Base of the errors this package raises."""


class CommandRefused(TactusError):
    """The daemon refused a command: `code` (command_ack_t.code), `code_name`, `reason`."""

    def __init__(self, kind, code, reason):
        self.kind, self.code, self.reason = kind, code, reason
        self.code_name = REJECT_CODES.get(code, "unknown")
        super().__init__(f"{kind} refused (code {code}, {self.code_name}): {reason}")


class NoAnswer(TactusError, TimeoutError):
    """No ack (or no status) from tactusd in time: is it running on this URL and prefix?"""


@dataclasses.dataclass(frozen=True)
class Status:
    """One status_t, in SI units, joints and pads per finger (4 x 6)."""
    time_s: float
    tick: int
    state: str
    faults: int
    fault_text: str
    lease_client: int
    joints_rad: list
    motor_counts: list
    pad_volts: list
    contact: list
    max_force_n: list
    in_contact: list
    loop: dict
    utime: int

    @property
    def fault_names(self):
        return [name for bit, name in types.FAULT_BITS.items() if self.faults & bit]

    @classmethod
    def from_message(cls, m):
        return cls(time_s=m.sim_time, tick=m.tick, state=text(m.state_name), faults=m.faults,
                   fault_text=text(m.fault_text), lease_client=m.lease_client,
                   joints_rad=[list(r) for r in m.joints],
                   motor_counts=[list(r) for r in m.motor_counts],
                   pad_volts=[list(r) for r in m.pad_volts], contact=[list(r) for r in m.contact],
                   max_force_n=list(m.max_force), in_contact=[bool(b) for b in m.in_contact],
                   loop={"ticks": m.loop_ticks, "overruns": m.loop_overruns,
                         "wake_p50_ns": m.wake_p50_ns, "wake_p99_ns": m.wake_p99_ns,
                         "wake_max_ns": m.wake_max_ns, "compute_p50_ns": m.compute_p50_ns,
                         "compute_p99_ns": m.compute_p99_ns, "compute_max_ns": m.compute_max_ns},
                   utime=m.utime)


@dataclasses.dataclass(frozen=True)
class Event:
    """One event_t: a state change (from_state != to_state) or a notable event."""
    seq: int
    time_s: float
    from_state: str
    to_state: str
    text: str
    utime: int

    @classmethod
    def from_message(cls, m):
        return cls(seq=m.seq, time_s=m.sim_time, from_state=_state_name(m.from_state),
                   to_state=_state_name(m.to_state), text=text(m.text), utime=m.utime)


@dataclasses.dataclass(frozen=True)
class Ack:
    kind: str
    seq: int
    accepted: bool
    code: int
    reason: str


def _state_name(i):
    return STATES[i] if 0 <= i < len(STATES) else f"state {i}"


class _Motion:
    """A motion this client started: done once the daemon is at rest after it."""

    def __init__(self, kind, seq):
        self.kind, self.seq = kind, seq
        self.seen_moving = False
        self.done = threading.Event()
        self.final_state = None  # the state it ended in


class Client:
    """A client of tactusd. Thread-safe; one LCM handler thread per client.

    url, prefix: the daemon's `lcm.url` and `lcm.channel_prefix`. client_id: nonzero; a
    random one by default. timeout_s: how long to wait for an ack. heartbeat_s: the lease
    keeper's period (the daemon's lease is 0.25 s).
    """

    def __init__(self, url=DEFAULT_URL, prefix="", client_id=None, timeout_s=2.0,
                 heartbeat_s=0.1):
        if client_id == 0:
            raise ValueError("client_id must be nonzero (0 is refused, code 12)")
        self.url, self.prefix = url, prefix
        self.client_id = client_id or (random.SystemRandom().getrandbits(62) | 1)
        self.timeout_s, self.heartbeat_s = timeout_s, heartbeat_s
        self._ch = channels(prefix)
        self._lc = lcm.LCM(url)
        self._cv = threading.Condition()
        self._acks = {}
        self._awaited = set()  # sequence numbers whose ack someone waits for
        self._status = None
        self._status_count = 0
        self._status_queues = []
        self._events = []
        self._event_queues = []
        self._motion = None
        self._last_seq = 0
        self._closed = threading.Event()
        self._subs = [self._lc.subscribe(self._ch["status"], self._on_status),
                      self._lc.subscribe(self._ch["command_ack"], self._on_ack),
                      self._lc.subscribe(self._ch["event"], self._on_event)]
        self._handler = threading.Thread(target=self._handle, name="tactus-lcm", daemon=True)
        self._keeper = threading.Thread(target=self._keep_lease, name="tactus-lease",
                                        daemon=True)
        self._handler.start()
        self._keeper.start()

    # --- life -------------------------------------------------------------------------

    def close(self):
        """Stops heart-beating (a motion in flight then stops within the daemon's lease) and
        the handler thread."""
        if self._closed.is_set():
            return
        self._closed.set()
        with self._cv:
            self._cv.notify_all()
        self._keeper.join()
        self._handler.join()
        for s in self._subs:
            self._lc.unsubscribe(s)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # --- the commands -----------------------------------------------------------------

    def enable(self):
        return self.send("enable")

    def hold(self):
        return self.send("hold")

    def estop(self):
        """E-stop: honoured from any client in any state; every finger ramps to rest."""
        return self.send("e-stop")

    e_stop = estop

    def abort(self):
        return self.send("abort")

    def reset(self):
        return self.send("reset")

    def heartbeat(self):
        return self.send("heartbeat")

    def set_parameter(self, name, value):
        """set-parameter (docs/interfaces.md lists the names), e.g. ("object_mass_kg", 0.2)."""
        if not 0 < len(name) < 32:
            raise ValueError("set_parameter: name must be 1..31 characters")
        return self.send("set-parameter", name=name, value=float(value))

    def home(self, wait=True, wait_s=120.0):
        return self.send("home", wait=wait, wait_s=wait_s)

    def move(self, joints, degrees=False, fingers=0x0F, wait=True, wait_s=120.0):
        """Joint move: `joints` is 6 angles (every finger) or 4 x 6 / 24 (finger by finger)."""
        flat = [float(x) for row in joints for x in (row if hasattr(row, "__iter__") else [row])]
        if len(flat) not in (6, 24):
            raise ValueError(f"move: give 6 angles or 24 (4 x 6), got {len(flat)}")
        k = math.pi / 180.0 if degrees else 1.0
        rows = [[k * flat[(0 if len(flat) == 6 else 6 * f) + j] for j in range(6)]
                for f in range(4)]
        return self.send("move", joints=rows, finger_mask=fingers, wait=wait, wait_s=wait_s)

    def acquire(self, fingers=0x0F, wait=True, wait_s=120.0):
        """Approach, close under the slip controller and lift (`fingers`: the hand, bits)."""
        return self.send("acquire", finger_mask=fingers, wait=wait, wait_s=wait_s)

    def translate(self, vector_m, wait=True, wait_s=120.0):
        """Move the held object by `vector_m` (palm frame) [m]."""
        return self.send("translate", vector=_vector3(vector_m, "translate"), wait=wait,
                         wait_s=wait_s)

    def rotate(self, axis, angle_rad=None, angle_deg=None, max_step_rad=0.0, max_step_deg=None,
               finger_model="CF", closed_loop=True, bracket_iterations=3, h_cutoff=1e-8,
               variable_h=False, wait=True, wait_s=300.0):
        """Rotate the held object about `axis` (palm frame) by the angle. max_step 0: the
        daemon's configured step (manipulate.max_step_deg)."""
        if (angle_rad is None) == (angle_deg is None):
            raise ValueError("rotate: give angle_rad or angle_deg")
        angle = angle_rad if angle_rad is not None else math.radians(angle_deg)
        step = max_step_rad if max_step_deg is None else math.radians(max_step_deg)
        if finger_model not in types.FINGER_MODELS:
            raise ValueError(f"rotate: finger_model is one of {sorted(types.FINGER_MODELS)}")
        return self.send("rotate", vector=_vector3(axis, "rotate"), angle=float(angle),
                         max_step=float(step), finger_model=types.FINGER_MODELS[finger_model],
                         closed_loop=bool(closed_loop), bracket_iterations=int(bracket_iterations),
                         h_cutoff=float(h_cutoff), variable_h=bool(variable_h), wait=wait,
                         wait_s=wait_s)

    def release(self, fingers=0x0F, wait=True, wait_s=120.0):
        return self.send("release", finger_mask=fingers, wait=wait, wait_s=wait_s)

    def resume(self, wait=True, wait_s=120.0):
        return self.send("resume", wait=wait, wait_s=wait_s)

    def switch_face(self, finger, to_face, bracket_m=(0.0, 0.0, 0.0), wait=True, wait_s=300.0):
        """One finger (1..4) of the hand holding the cube goes over an edge to face `to_face`
        (1..6); `bracket_m`: the Lie-bracket motion along the edge beside the switch."""
        if not 1 <= finger <= 4 or not 1 <= to_face <= 6:
            raise ValueError("switch_face: finger is 1..4 and to_face 1..6")
        return self.send("switch-face", finger_mask=1 << (finger - 1), value=float(to_face),
                         vector=_vector3(bracket_m, "switch_face"), wait=wait, wait_s=wait_s)

    def calibrate(self, wait=True, wait_s=300.0):
        """Estimate the joints' zero offsets by touching the ball on its stand."""
        return self.send("calibrate", wait=wait, wait_s=wait_s)

    def send(self, kind, wait=True, wait_s=120.0, **fields):
        """Publishes one command of `kind` with command_t `fields`; returns its Ack (a motion
        with wait: the Status it ended in). Raises CommandRefused, NoAnswer."""
        if kind not in COMMAND_KINDS[1:]:
            raise ValueError(f"unknown command {kind!r} (one of {', '.join(COMMAND_KINDS[1:])})")
        m = types.command_t()
        m.client_id = self.client_id
        m.kind = COMMAND_KINDS.index(kind)
        m.finger_mask = 0x0F
        for name, value in fields.items():
            if name == "name":
                raw = value.encode("ascii")
                value = list(raw) + [0] * (32 - len(raw))
            setattr(m, name, value)
        motion = kind in MOTION_KINDS
        with self._cv:
            m.seq = self._next_seq()
            self._awaited.add(m.seq)
            if motion:
                self._motion = _Motion(kind, m.seq)
        m.utime = time.time_ns() // 1000
        self._lc.publish(self._ch["command"], m.encode())
        ack = self._wait_ack(m.seq, kind)
        if not ack.accepted:
            with self._cv:
                if self._motion is not None and self._motion.seq == m.seq:
                    self._motion = None
            raise CommandRefused(kind, ack.code, ack.reason)
        if not motion or not wait:
            return ack
        return self.wait_motion(wait_s)

    # --- waiting ----------------------------------------------------------------------

    def wait_motion(self, timeout_s=120.0):
        """Waits for the motion this client started last to end; its final Status."""
        with self._cv:
            motion = self._motion
        if motion is None:
            return self.status()
        if not motion.done.wait(timeout_s):
            raise NoAnswer(f"{motion.kind}: still moving after {timeout_s} s")
        try:  # the first status that shows where it ended
            return self.wait_for(state=motion.final_state, timeout_s=1.0)
        except NoAnswer:
            return self.status()

    def status(self, timeout_s=None):
        """The latest status (waits for the first one)."""
        timeout_s = self.timeout_s if timeout_s is None else timeout_s
        with self._cv:
            if not self._cv.wait_for(lambda: self._status is not None or self._closed.is_set(),
                                     timeout_s) or self._status is None:
                raise NoAnswer(f"no status on {self._ch['status']} within {timeout_s} s")
            return self._status

    @property
    def status_count(self):
        """Status messages received so far."""
        return self._status_count

    def statuses(self, timeout_s=None):
        """Yields every status from now on (None timeout: until the client closes); raises
        NoAnswer when none comes within timeout_s."""
        q = queue.Queue()
        with self._cv:
            self._status_queues.append(q)
        try:
            while not self._closed.is_set():
                try:
                    yield q.get(timeout=timeout_s if timeout_s is not None else 0.5)
                except queue.Empty:
                    if timeout_s is not None:
                        raise NoAnswer(f"no status within {timeout_s} s") from None
        finally:
            with self._cv:
                self._status_queues.remove(q)

    def events(self):
        """Every event received so far (list of Event)."""
        with self._cv:
            return list(self._events)

    def wait_for(self, state=None, event=None, timeout_s=10.0):
        """Waits until the daemon is in `state` (a name or a set of names), or an event whose
        text contains `event` arrives (from now on). Returns the Status or the Event."""
        if state is None and event is None:
            raise ValueError("wait_for: give a state or an event")
        states = {state} if isinstance(state, str) else set(state or ())
        unknown = states - set(STATES)
        if unknown:
            raise ValueError(f"wait_for: unknown state {sorted(unknown)} (one of {STATES})")
        deadline = time.monotonic() + timeout_s
        with self._cv:
            first_event = len(self._events)
            while True:
                if states and self._status is not None and self._status.state in states:
                    return self._status
                if event is not None:
                    for e in self._events[first_event:]:
                        if event in e.text:
                            return e
                left = deadline - time.monotonic()
                if left <= 0 or self._closed.is_set():
                    what = f"state {sorted(states)}" if states else f"event {event!r}"
                    now = self._status.state if self._status else "no status"
                    raise NoAnswer(f"no {what} within {timeout_s} s (now: {now})")
                self._cv.wait(left)

    # --- internals --------------------------------------------------------------------

    def _next_seq(self):
        self._last_seq = max(self._last_seq + 1, time.time_ns() // 1000)
        return self._last_seq

    def _wait_ack(self, seq, kind):
        with self._cv:
            got = self._cv.wait_for(lambda: seq in self._acks, self.timeout_s)
            self._awaited.discard(seq)
            if not got:
                raise NoAnswer(f"{kind}: no answer from tactusd on {self._ch['command_ack']} "
                               f"within {self.timeout_s} s ({self.url})")
            return self._acks.pop(seq)

    def _handle(self):
        while not self._closed.is_set():
            self._lc.handle_timeout(50)

    def _on_ack(self, _channel, data):
        a = types.command_ack_t.decode(data)
        if a.client_id != self.client_id:
            return
        kind = COMMAND_KINDS[a.kind] if 0 <= a.kind < len(COMMAND_KINDS) else str(a.kind)
        with self._cv:
            if a.seq not in self._awaited:  # a heartbeat's, or an answer given up on
                return
            self._acks[a.seq] = Ack(kind, a.seq, bool(a.accepted), a.code, text(a.reason))
            self._cv.notify_all()

    def _on_status(self, _channel, data):
        s = Status.from_message(types.status_t.decode(data))
        with self._cv:
            self._status = s
            self._status_count += 1
            for q in self._status_queues:
                q.put(s)
            self._track_motion(s.state)
            self._cv.notify_all()

    def _on_event(self, _channel, data):
        e = Event.from_message(types.event_t.decode(data))
        with self._cv:
            self._events.append(e)
            if e.from_state != e.to_state:
                self._track_motion(e.from_state)
                self._track_motion(e.to_state)
            self._cv.notify_all()

    def _track_motion(self, state):
        m = self._motion
        if m is None or m.done.is_set():
            return
        if state in ("moving", "stopping"):
            m.seen_moving = True
        elif m.seen_moving and state in _AT_REST:
            m.final_state = state
            m.done.set()

    def _keep_lease(self):
        """While a motion of this client runs: a heartbeat every heartbeat_s."""
        while not self._closed.wait(self.heartbeat_s):
            with self._cv:
                m = self._motion
                if m is None or m.done.is_set():
                    continue
                hb = types.command_t()
                hb.client_id = self.client_id
                hb.kind = COMMAND_KINDS.index("heartbeat")
                hb.finger_mask = 0x0F
                hb.seq = self._next_seq()
            hb.utime = time.time_ns() // 1000
            self._lc.publish(self._ch["command"], hb.encode())


def _vector3(v, what):
    v = [float(x) for x in v]
    if len(v) != 3 or not all(math.isfinite(x) for x in v):
        raise ValueError(f"{what}: expected 3 finite numbers, got {v}")
    return v
