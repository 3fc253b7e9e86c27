"""Rotations and the arm's kinematic chain, for the Python tools (numpy only; the URDF is read
with yourdfpy, when an ArmChain is made). Shared by tactus.report, tactus.view and
tactus.record so that each computes a quaternion, a rotation step or a fingertip the same way.
"""
import math
import pathlib

import numpy as np


def quat_mul(a, b):
    """The product a b of two unit quaternions (w, x, y, z)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def rotation_step(prev, cur):
    """The rotation vector [rad] of ΔR = R_cur R_prevᵀ (palm frame) between two orientations
    (w, x, y, z): summed along a path and dotted with an axis, the unwrapped rotation about it."""
    w, x, y, z = quat_mul(cur, (prev[0], -prev[1], -prev[2], -prev[3]))
    if w < 0:
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x * x + y * y + z * z)
    if s == 0:
        return (0.0, 0.0, 0.0)
    angle = 2 * math.atan2(s, w)
    return (angle * x / s, angle * y / s, angle * z / s)


def rotation_matrix(q):
    """The rotation matrix of a unit quaternion (w, x, y, z)."""
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def wxyz(R):
    """The unit quaternion (w, x, y, z) of a rotation matrix."""
    w = math.sqrt(max(0.0, 1 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    return (w, x, y, z)


def _axis_rotation(axis, angle):
    a = axis / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    T = np.eye(4)
    T[:3, :3] = np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K
    return T


class ArmChain:
    """The URDF's joints from station to fingertip (each joint's transform at q) and its
    links' meshes (link, visual origin 4x4, the STL's bytes, RGBA)."""

    def __init__(self, urdf_path):
        import yourdfpy

        u = yourdfpy.URDF.load(urdf_path, build_scene_graph=False, load_meshes=False)
        self.meshes = []
        colours = {m.name: m.color.rgba for m in u.robot.materials if m.color is not None}
        for link in u.robot.links:
            for v in link.visuals:
                if v.geometry is None or v.geometry.mesh is None:
                    continue
                origin = np.eye(4) if v.origin is None else np.asarray(v.origin, dtype=float)
                rgba = colours.get(v.material.name) if v.material is not None else None
                data = (pathlib.Path(urdf_path).parent / v.geometry.mesh.filename).read_bytes()
                self.meshes.append((link.name, origin, data,
                                    tuple(rgba) if rgba is not None else (0.8, 0.8, 0.8, 1.0)))
        self.joints = []  # (parent, child, origin 4x4, axis or None)
        for j in u.robot.joints:
            origin = np.eye(4) if j.origin is None else np.asarray(j.origin, dtype=float)
            axis = None if j.type == "fixed" else np.asarray(j.axis, dtype=float)
            self.joints.append((j.parent, j.child, origin, axis))

    def transforms(self, q):
        """(parent, child, 4x4) of every joint at the six joint angles q."""
        out, k = [], 0
        for parent, child, origin, axis in self.joints:
            T = origin
            if axis is not None:
                T = origin @ _axis_rotation(axis, q[k])
                k += 1
            out.append((parent, child, T))
        return out

    def fingertip(self, X_PS, q):
        """X_Pf: the fingertip frame (the chain's last link) in the palm frame, for the arm at
        station pose X_PS and joints q."""
        X = np.array(X_PS, dtype=float)
        for _, _, T in self.transforms(q):
            X = X @ T
        return X


def tip_ball_centre(X_Pf, tip_radius):
    """The tip ball's centre F = f − r_f x (seed 5.4) from the fingertip pose."""
    return X_Pf[:3, 3] - tip_radius * X_Pf[:3, 0]


def planned_tip_paths(bench, chain, q, samples):
    """Each finger's tip-ball centre along a plan's joints q (samples x 24), at about
    `samples` points: a list per finger of 3-vectors."""
    step = max(1, len(q) // samples)
    return [[tip_ball_centre(chain.fingertip(X_PS, q[k, 6 * f:6 * f + 6]), bench.tip_radius[f])
             for k in range(0, len(q), step)]
            for f, X_PS in enumerate(bench.stations)]
