#!/usr/bin/env python3
"""The outside anchor of module 13's marching cubes: scikit-image's measure.marching_cubes (Lewiner's
method, Debian's python3-skimage) on the same grid of samples, timed.

Usage: marching_cubes_anchor.py GRID NX NY NZ SX SY SZ ISO RUNS
  GRID  raw little-endian float64 samples, x fastest (value (x, y, z) at index x + NX (y + NY z)),
        as module 13's Grid holds them (contracts/implicit.h)
  S*    the spacing along each axis; ISO the level; RUNS the timed runs (the median is reported)
Prints one JSON object: the median milliseconds, the vertices and triangles, how many vertices lie
on a grid edge (two coordinates on grid lines) and how many inside a cube (Lewiner's extra points),
and the mesh's area (measure.mesh_surface_area).
"""
import json
import sys
import time

import numpy as np
from skimage import measure


def main(argv):
    path, nx, ny, nz, sx, sy, sz, iso, runs = argv[1:10]
    nx, ny, nz, runs = int(nx), int(ny), int(nz), int(runs)
    sx, sy, sz, iso = float(sx), float(sy), float(sz), float(iso)
    values = np.fromfile(path, dtype="<f8")
    if values.size != nx * ny * nz:
        sys.exit(f"{path}: {values.size} samples, expected {nx} x {ny} x {nz}")
    volume = values.reshape((nz, ny, nx))  # [z][y][x]: x fastest, as the Grid
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        verts, faces, _, _ = measure.marching_cubes(volume, level=iso, spacing=(sz, sy, sx), method="lewiner")
        times.append((time.perf_counter() - start) * 1000.0)
    # A vertex on a grid edge has two of its three coordinates on grid lines.
    on_lines = np.isclose(np.mod(verts / np.array([sz, sy, sx]) + 0.5, 1.0) - 0.5, 0.0, atol=1e-9)
    on_edge = int(np.count_nonzero(on_lines.sum(axis=1) >= 2))
    print(json.dumps({
        "ms": float(np.median(times)),
        "vertices": int(len(verts)),
        "triangles": int(len(faces)),
        "edge_vertices": on_edge,
        "cube_vertices": int(len(verts)) - on_edge,
        "area": float(measure.mesh_surface_area(verts, faces)),
    }))


if __name__ == "__main__":
    main(sys.argv)
