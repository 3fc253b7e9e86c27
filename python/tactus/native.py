"""tactus.native: the library in process, without a daemon (pybind11 bindings).

    from tactus.native import Arm, FuzzyController, run_scenario
    arm = Arm()                                  # models/puma560.urdf, station to fingertip
    X = arm.fk([0, 0.3, 0.2, 0, 0.4, 0])         # 4x4 numpy array, metres
    [s["branch"] for s in arm.ik(X)]             # every solution, with its branch and flags
    FuzzyController("slip_ball").evaluate({"force": 0.5, "x": 0.72})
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


__all__ = ["Arm", "FuzzyController", "TactusError", "run_scenario"]
