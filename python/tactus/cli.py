"""tactus-client: the Python client on the command line, with the flags of `tactus send`.

  tactus-client status [--watch]
  tactus-client send KIND [--joints ...] [--deg] [--axis X Y Z] [--angle A] [--max-step S]
                     [--fingers MASK] [--name N] [--value V] [--finger-model CF|SF|PCwF]
                     [--open-loop] [--no-wait] [--wait-s S]

A motion command keeps its lease (heart-beats) until the motion ends, as `tactus send` does,
unless --no-wait. Prints JSON. Exit codes: 0 accepted / received, 1 refused or no answer,
2 bad usage.
"""
import argparse
import json
import sys

from .client import DEFAULT_URL, Client, CommandRefused, NoAnswer
from .types import COMMAND_KINDS


def _status_json(s):
    return {"state": s.state, "time_s": s.time_s, "tick": s.tick, "faults": s.faults,
            "fault_text": s.fault_text, "lease_client": s.lease_client, "joints_rad": s.joints_rad,
            "pad_volts": s.pad_volts, "loop": s.loop}


def _send(hand, a):
    kind = a.kind
    wait = not a.no_wait
    if kind == "move":
        if a.joints is None:
            raise SystemExit("tactus-client: move needs --joints (6 or 24 angles)")
        return hand.move(a.joints, degrees=a.deg, fingers=a.fingers, wait=wait, wait_s=a.wait_s)
    if kind == "rotate":
        if a.axis is None:
            raise SystemExit("tactus-client: rotate needs --axis X Y Z")
        unit = (3.141592653589793 / 180.0) if a.deg else 1.0
        return hand.rotate(a.axis, angle_rad=a.angle * unit, max_step_rad=a.max_step * unit,
                           finger_model=a.finger_model, closed_loop=not a.open_loop,
                           bracket_iterations=a.iterations, wait=wait, wait_s=a.wait_s)
    if kind == "translate":
        if a.axis is None:
            raise SystemExit("tactus-client: translate needs --axis X Y Z (the displacement, m)")
        return hand.translate(a.axis, wait=wait, wait_s=a.wait_s)
    if kind == "set-parameter":
        if not a.name:
            raise SystemExit("tactus-client: set-parameter needs --name and --value")
        return hand.set_parameter(a.name, a.value)
    if kind == "switch-face":
        finger = a.fingers.bit_length()
        if finger == 0 or a.fingers != 1 << (finger - 1):
            raise SystemExit("tactus-client: switch-face needs --fingers with one finger's bit")
        return hand.switch_face(finger, int(a.value), bracket_m=a.axis or (0.0, 0.0, 0.0),
                                wait=wait, wait_s=a.wait_s)
    if kind in ("acquire", "release"):
        return hand.send(kind, finger_mask=a.fingers, wait=wait, wait_s=a.wait_s)
    return hand.send(kind, wait=wait, wait_s=a.wait_s)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="tactus-client", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("verb", choices=["send", "status"])
    ap.add_argument("kind", nargs="?", help="for send: " + ", ".join(COMMAND_KINDS[1:]))
    ap.add_argument("--url", default=DEFAULT_URL)
    ap.add_argument("--prefix", default="")
    ap.add_argument("--client", type=int, default=0, help="client id (default: random)")
    ap.add_argument("--timeout", type=float, default=2.0, help="seconds to wait for an answer")
    ap.add_argument("--watch", action="store_true", help="status: print every status")
    ap.add_argument("--joints", type=float, nargs="+")
    ap.add_argument("--deg", action="store_true", help="angles in degrees")
    ap.add_argument("--axis", type=float, nargs=3)
    ap.add_argument("--angle", type=float, default=0.0)
    ap.add_argument("--max-step", type=float, default=0.0,
                    help="rotate: 0 (default) is the daemon's manipulate.max_step_deg")
    ap.add_argument("--iterations", type=int, default=3)
    ap.add_argument("--finger-model", default="CF", choices=["CF", "SF", "PCwF"])
    ap.add_argument("--open-loop", action="store_true")
    ap.add_argument("--fingers", type=lambda s: int(s, 0), default=0x0F)
    ap.add_argument("--name", default="")
    ap.add_argument("--value", type=float, default=0.0)
    ap.add_argument("--no-wait", action="store_true", help="motions: return at the ack")
    ap.add_argument("--wait-s", type=float, default=120.0)
    a = ap.parse_args(argv)
    if a.verb == "send" and a.kind not in COMMAND_KINDS[1:]:
        ap.error("send: KIND must be one of " + ", ".join(COMMAND_KINDS[1:]))
    with Client(a.url, a.prefix, client_id=a.client or None, timeout_s=a.timeout) as hand:
        try:
            if a.verb == "status":
                if not a.watch:
                    print(json.dumps(_status_json(hand.status())))
                    return 0
                for s in hand.statuses(timeout_s=a.timeout):
                    print(json.dumps(_status_json(s)), flush=True)
                return 0
            result = _send(hand, a)
        except CommandRefused as e:
            print(json.dumps({"command": a.kind, "accepted": False, "code": e.code,
                              "reason": e.reason}))
            return 1
        except NoAnswer as e:
            print(json.dumps({"error": str(e)}))
            return 1
        except KeyboardInterrupt:
            return 1
        out = {"command": a.kind, "accepted": True, "code": 0}
        if hasattr(result, "reason"):
            out["reason"] = result.reason
        else:
            out["reason"] = "accepted"
            out["final_state"] = result.state
        print(json.dumps(out))
        return 0


if __name__ == "__main__":
    sys.exit(main())
