#!/usr/bin/env python3
"""Collision shapes of the PUMA 560 links for the simulator (docs/sim.md, "Link collisions").

For each visual mesh models/meshes/puma560/link0..5.stl this writes its convex
hull, reduced to at most --max-vertices vertices, to
models/meshes/puma560/collision/linkK.stl, in the mesh's own frame (so the
URDF's <collision> takes the <visual>'s origin). The reduction keeps the hull
vertices picked by farthest-point sampling (deterministic, starting from the
vertex farthest from the centroid) and takes their hull, which lies inside
the full hull; the script prints, per link, how far the full hull's vertices
stand outside the reduced one (the shapes' error, written in docs/sim.md).

These are the simulator's shapes, not the planner's: the planner checks its
own capsules (config/manipulation.yaml, arm_geometry), so the simulator
reports a link contact the planner's model would have missed.

Usage: scripts/puma_collision_hulls.py [--max-vertices 96]
Needs trimesh and scipy (the project's venv has both, through yourdfpy).
"""
import argparse
import pathlib

import numpy as np
import trimesh

ROOT = pathlib.Path(__file__).resolve().parent.parent
MESHES = ROOT / "models" / "meshes" / "puma560"


def farthest_points(points, n):
    centroid = points.mean(axis=0)
    chosen = [int(np.argmax(np.linalg.norm(points - centroid, axis=1)))]
    dist = np.linalg.norm(points - points[chosen[0]], axis=1)
    while len(chosen) < min(n, len(points)):
        k = int(np.argmax(dist))
        chosen.append(k)
        dist = np.minimum(dist, np.linalg.norm(points - points[k], axis=1))
    return points[chosen]


def outside_distance(hull, points):
    """Largest distance of points outside the convex hull (0 if all inside)."""
    normals = hull.face_normals
    offsets = np.einsum("ij,ij->i", normals, hull.triangles[:, 0, :])
    signed = points @ normals.T - offsets  # > 0: outside that face's plane
    return float(max(0.0, signed.max(axis=1).max()))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-vertices", type=int, default=96)
    args = parser.parse_args()
    out_dir = MESHES / "collision"
    out_dir.mkdir(exist_ok=True)
    for k in range(6):
        mesh = trimesh.load(MESHES / f"link{k}.stl")
        full = mesh.convex_hull
        reduced = trimesh.convex.convex_hull(farthest_points(full.vertices, args.max_vertices))
        error = outside_distance(reduced, full.vertices)
        reduced.fix_normals()
        reduced.export(out_dir / f"link{k}.stl")
        print(f"link{k}: {len(full.vertices)} hull vertices -> {len(reduced.vertices)}, "
              f"{len(reduced.faces)} faces; the full hull reaches {error * 1000:.1f} mm outside it")


if __name__ == "__main__":
    main()
