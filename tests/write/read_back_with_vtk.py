#!/usr/bin/env python3
"""Reads geoskel's skeleton writers' output back with independent readers.

VTK's own readers (vtkPolyDataReader for .vtk, vtkXMLPolyDataReader for .vtp, vtkPLYReader for
the skeleton and labels .ply) and Python's csv and json modules, compared against the .swc file
parsed here by hand. The skeleton comes from geoskel extract on a seeded Y-shaped cloud.

Usage: read_back_with_vtk.py GEOSKEL_CLI. Exit status 77 (skipped) without VTK's Python module
(Debian: python3-vtk9).
"""
import csv
import json
import math
import os
import random
import subprocess
import sys
import tempfile

try:
    from vtkmodules.vtkIOLegacy import vtkPolyDataReader
    from vtkmodules.vtkIOPLY import vtkPLYReader
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError as error:
    print(f"SKIP: VTK's Python module is missing ({error}); install python3-vtk9")
    sys.exit(77)

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)


def y_cloud(path):
    """A trunk of radius 1 along z with two arms of radius 0.7, points on the surface."""
    rng = random.Random(1)
    points = []

    def tube(a, b, r, n):
        axis = [b[i] - a[i] for i in range(3)]
        length = math.sqrt(sum(c * c for c in axis))
        u = [c / length for c in axis]
        t = [1, 0, 0] if abs(u[0]) < 0.9 else [0, 1, 0]
        v = [u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2], u[0] * t[1] - u[1] * t[0]]
        vn = math.sqrt(sum(c * c for c in v))
        v = [c / vn for c in v]
        w = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        for _ in range(n):
            s, th = rng.random() * length, rng.random() * 2 * math.pi
            points.append([a[i] + u[i] * s + r * (math.cos(th) * v[i] + math.sin(th) * w[i])
                           for i in range(3)])

    tube([0, 0, 0], [0, 0, 10], 1.0, 6000)
    tube([0, 0, 10], [5, 0, 16], 0.7, 3000)
    tube([0, 0, 10], [-5, 0, 16], 0.7, 3000)
    with open(path, "w") as out:
        for p in points:
            out.write("%.6f %.6f %.6f\n" % tuple(p))
    return points


def read_swc(path):
    nodes = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            i, _, x, y, z, r, parent = line.split()
            assert int(i) == len(nodes) + 1
            nodes.append(((float(x), float(y), float(z)), float(r), int(parent) - 1))
    return nodes


def extract(cli, cloud, out, *extra):
    subprocess.run([cli, "extract", cloud, "-o", out, "-q", *extra], check=True)


def check_polydata(name, data, nodes, branches):
    check(data.GetNumberOfPoints() == len(nodes), f"{name}: {data.GetNumberOfPoints()} points, "
          f"expected {len(nodes)}")
    for i, (position, _, _) in enumerate(nodes):
        got = data.GetPoint(i)
        if tuple(got) != position:
            check(False, f"{name}: point {i} is {got}, .swc has {position}")
            break
    radius = data.GetPointData().GetArray("radius")
    check(radius is not None, f"{name}: no point data 'radius'")
    if radius is not None:
        check(all(radius.GetValue(i) == nodes[i][1] for i in range(len(nodes))),
              f"{name}: radius differs from the .swc")
        check(data.GetPointData().GetScalars() is not None and
              data.GetPointData().GetScalars().GetName() == "radius",
              f"{name}: radius is not the active scalars")
    check(data.GetNumberOfLines() == len(branches),
          f"{name}: {data.GetNumberOfLines()} lines, expected {len(branches)} branches")
    edges = set()
    for b in range(data.GetNumberOfCells()):
        ids = data.GetCell(b).GetPointIds()
        polyline = [ids.GetId(k) for k in range(ids.GetNumberOfIds())]
        check(polyline == [n - 1 for n in branches[b]["nodes"]],
              f"{name}: line {b} is {polyline}, branches file has {branches[b]['nodes']}")
        edges.update(frozenset(pair) for pair in zip(polyline, polyline[1:]))
    swc_edges = {frozenset((i, p)) for i, (_, _, p) in enumerate(nodes) if p >= 0}
    check(edges == swc_edges, f"{name}: the lines' edges are not the .swc's edges")
    for array, key in (("branch_id", "id"), ("parent_branch", "parent"), ("branch_order", "order")):
        values = data.GetCellData().GetArray(array)
        check(values is not None, f"{name}: no cell data '{array}'")
        if values is not None:
            check([int(values.GetValue(b)) for b in range(len(branches))] ==
                  [branch[key] for branch in branches], f"{name}: cell data '{array}' differs")


def main():
    cli = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="geoskel-vtk-") as folder:
        cloud_path = os.path.join(folder, "y.xyz")
        cloud = y_cloud(cloud_path)
        f = lambda name: os.path.join(folder, name)  # noqa: E731
        extract(cli, cloud_path, f("s.swc"), "--branches", f("b.json"), "--labels", f("l.ply"))
        for ext in ("vtk", "vtp", "csv", "ply"):
            extract(cli, cloud_path, f("s." + ext))
        nodes = read_swc(f("s.swc"))
        with open(f("b.json")) as file:
            branches = json.load(file)["branches"]
        check(len(nodes) > 50, f"only {len(nodes)} nodes")
        check(len(branches) == 3, f"{len(branches)} branches on a Y (expected 3)")

        legacy = vtkPolyDataReader()
        legacy.SetFileName(f("s.vtk"))
        legacy.Update()
        check(legacy.IsFilePolyData() == 1, ".vtk: not read as POLYDATA")
        check_polydata(".vtk", legacy.GetOutput(), nodes, branches)

        xml = vtkXMLPolyDataReader()
        xml.SetFileName(f("s.vtp"))
        xml.Update()
        check(xml.GetErrorCode() == 0, ".vtp: reader error")
        check_polydata(".vtp", xml.GetOutput(), nodes, branches)

        with open(f("s.csv"), newline="") as file:
            rows = list(csv.DictReader(file))
        edge_count = sum(1 for _, _, p in nodes if p >= 0)
        check(len(rows) == edge_count, f".csv: {len(rows)} rows for {edge_count} edges")
        positions = {node[0]: i for i, node in enumerate(nodes)}
        for row in rows:
            start = tuple(float(row[k]) for k in ("start_x", "start_y", "start_z"))
            end = tuple(float(row[k]) for k in ("end_x", "end_y", "end_z"))
            a, b = positions.get(start), positions.get(end)
            check(a is not None and b is not None and (nodes[b][2] == a or nodes[a][2] == b),
                  f".csv: row {row} is not a skeleton edge")
            check(abs(math.dist(start, end) - float(row["length"])) < 1e-12, ".csv: length")
            r = float(row["radius"])
            check(min(nodes[a][1], nodes[b][1]) <= r <= max(nodes[a][1], nodes[b][1]),
                  ".csv: radius outside its two nodes' radii")
        for branch in branches:
            length = sum(float(r["length"]) for r in rows if int(r["branch_id"]) == branch["id"])
            check(abs(length - branch["length"]) < 1e-9 * max(1.0, length),
                  f".csv: branch {branch['id']} length {length} vs {branch['length']}")

        ply = vtkPLYReader()
        ply.SetFileName(f("s.ply"))
        ply.Update()
        got = ply.GetOutput()
        check(got.GetNumberOfPoints() == len(nodes), ".ply: point count")
        check(all(max(abs(a - b) for a, b in zip(got.GetPoint(i), nodes[i][0])) < 1e-5
                  for i in range(len(nodes))), ".ply: points differ from the .swc")

        labels = vtkPLYReader()
        labels.SetFileName(f("l.ply"))
        labels.Update()
        got = labels.GetOutput()
        check(got.GetNumberOfPoints() == len(cloud), ".ply labels: point count")
        check(all(max(abs(a - b) for a, b in zip(got.GetPoint(i), cloud[i])) < 1e-5
                  for i in range(0, len(cloud), 97)), ".ply labels: points differ from the cloud")

        print(f"read back: {len(nodes)} nodes, {len(branches)} branches, {len(rows)} cylinders; "
              f".vtk, .vtp, .csv, .ply and labels .ply checked")
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
