"""tactus.native: the library in process, without a daemon (pybind11 bindings).

    from tactus.native import Arm, FuzzyController, run_scenario
    arm = Arm()                                  # models/puma560.urdf, station to fingertip
    X = arm.fk([0, 0.3, 0.2, 0, 0.4, 0])         # 4x4 numpy array, metres
    [s["branch"] for s in arm.ik(X)]             # every solution, with its branch and flags
    FuzzyController("slip_ball").evaluate({"force": 0.5, "x": 0.72})
    plan = Manipulation().rotate([0, 0, 1], np.radians(10))   # fixed-point, checked
    plan["released"], plan["fingers"][0]["q"].shape              # True, (samples, 6)
    Manipulation().reconfigure(1, np.radians([0, 0, 0, 0, -5]))  # finger 1 rolls (SUPCI)
    summary = json.loads(run_scenario("config/scenarios/acquire_ball.yaml", seed=1))

The compiled module (`tactus_native`) comes from the CMake build (target tactus_native,
needs pybind11-dev), not from `pip install ./python`: scripts/bootstrap.sh puts the build's
`build/python` on .venv's path. docs/python.md, "In-process bindings".
"""
import numpy as np

try:
    import tactus_native as _native
    from tactus_native import FuzzyController, TactusError, run_scenario
except ImportError as e:  # not built, or not on the path
    raise ImportError("tactus.native needs the compiled bindings: build the CMake target "
                      "tactus_native (Debian pybind11-dev) and put build/python on the path "
                      "(scripts/bootstrap.sh does for .venv)") from e



class Arm:
    """One PUMA 560 of the bench, station to fingertip (SI): numpy in and out."""

    def __init__(self, urdf=""):
        self._arm = _native.Arm(urdf)

    def fk(self, q):
        """X_Sf, the fingertip pose in the station frame (4 x 4)."""
        return np.array(self._arm.fk([float(x) for x in q]))

    def jacobian(self, q):
        """The spatial Jacobian (6 x 6), columns per joint."""
        return np.array(self._arm.jacobian([float(x) for x in q]))

    def ik(self, X_Sf):
        """Every IK solution (up to 8), dicts of q (numpy), branch, within_limits, near_singular."""
        out = self._arm.ik([[float(x) for x in row] for row in np.asarray(X_Sf)])
        for s in out:
            s["q"] = np.array(s["q"])
        return out


class Manipulation:
    """The bench's manipulation planner, as `tactus manip`: the seed's ball grasp by `fingers`
    (1-based), a plan and its release checks. Each call returns the summary of
    `tactus --json manip ...` (same keys: build, check, released, contact_error or
    final_contact_error, ...) with the plan as numpy arrays: fingers[i]["q"] (samples x 6, rad),
    fingers[i]["contact"] (samples x 5, (u_f, v_f, u_o, v_o, psi)) and X_PO (samples x 4 x 4),
    the object's pose in the palm frame; sample k is at k * sample_period_s.

    testbed, config: YAML files (default config/testbed.yaml, config/manipulation.yaml);
    sample_period_s, squeeze_m: override the config's sample spacing and squeeze."""

    def __init__(self, testbed="", config="", sample_period_s=None, squeeze_m=None):
        self._m = _native.Manipulation(testbed, config, sample_period_s, squeeze_m)

    def rotate(self, axis, angle_rad, translation_m=(0.0, 0.0, 0.0), fingers=(1, 2, 3, 4),
               model="PCwF"):
        """A fixed-point motion: rotation by angle_rad about axis (palm frame, through the
        ball's centre) and translation_m of the centre, linear in time; every finger keeps its
        contact (model PCwF, SF or CF)."""
        return self._arrays(self._m.rotate([float(x) for x in axis], float(angle_rad),
                                           [float(x) for x in translation_m], list(fingers),
                                           model))

    def reconfigure(self, finger, delta_rad, fingers=(1, 2, 3, 4), model="PCwF"):
        """A rolling reconfiguration: `finger` rolls its contact coordinates by delta_rad
        (u_f, v_f, u_o, v_o, psi) while the ball and the other fingers stay (SUPCI)."""
        d = self._m.reconfigure(int(finger), [float(x) for x in delta_rad], list(fingers), model)
        d["target"] = np.array(d["target"])
        return self._arrays(d)

    @staticmethod
    def _arrays(d):
        for f in d["fingers"]:
            f["q"] = np.array(f["q"]).reshape(-1, 6)
            f["contact"] = np.array(f["contact"]).reshape(-1, 5)
        d["X_PO"] = np.array(d["X_PO"]).reshape(-1, 4, 4)
        return d


__all__ = ["Arm", "Manipulation", "FuzzyController", "TactusError", "run_scenario"]
