#!/usr/bin/env python3
"""The viewer page in a real browser: headless Chromium opens a page that `geoskel view` wrote
for a synthetic Y-shaped tube cloud and its known skeleton, from disk. Checked: the page reports
itself ready with no script error, the panel shows the counts, and in a screenshot taken from
straight above (#view=z) the skeleton's red lies on the projected skeleton and nowhere else, the
points' colours fill the tubes around it, the branch node's marker sits on the junction, and the
background is everywhere else. Exit 77 (skipped) when no Chromium is installed.

Usage: check_view_in_chromium.py GEOSKEL_BINARY WORK_DIR
"""

import math
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import zlib

SKIP = 77
WIDTH, HEIGHT = 800, 600
FOV_DEGREES = 40.0  # the page's camera (src/view/view_app.js)
RADIUS = 0.5  # tube radius, cloud units
TUBE_SCALE = 0.25  # the page's default tube radius, times the node radius
ARMS = [((-4.0, 0.0), (0.0, 0.0)), ((0.0, 0.0), (3.0, 2.5)), ((0.0, 0.0), (3.0, -2.5))]


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def write_shape(work):
    """A Y of three tubes in the z = 0 plane: points on their surfaces, the axes as an SWC."""
    rng = random.Random(1)
    points = []
    for (ax, ay), (bx, by) in ARMS:
        length = math.hypot(bx - ax, by - ay)
        dx, dy = (bx - ax) / length, (by - ay) / length
        for _ in range(int(3000 * length / 4)):
            t = rng.random() * length
            angle = rng.random() * 2 * math.pi
            # normal frame: (-dy, dx, 0) and (0, 0, 1)
            c, s = math.cos(angle), math.sin(angle)
            points.append((ax + dx * t - dy * RADIUS * c, ay + dy * t + dx * RADIUS * c,
                           RADIUS * s))
    with open(os.path.join(work, "y.xyz"), "w") as f:
        f.writelines("%.6f %.6f %.6f\n" % p for p in points)
    nodes = []  # (x, y, parent index or -1)
    for k in range(9):
        nodes.append((-4.0 + 0.5 * k, 0.0, len(nodes) - 1))
    junction = len(nodes) - 1
    for sign in (1, -1):
        parent = junction
        for k in range(1, 9):
            nodes.append((3.0 * k / 8, sign * 2.5 * k / 8, parent))
            parent = len(nodes) - 1
    with open(os.path.join(work, "y.swc"), "w") as f:
        for i, (x, y, parent) in enumerate(nodes):
            f.write("%d 0 %.4f %.4f 0 %.3f %d\n" % (i + 1, x, y, RADIUS,
                                                     parent + 1 if parent >= 0 else -1))
    return points, nodes


def run_chromium(chromium, work, url, extra):
    profile = os.path.join(work, "profile")
    command = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
               "--enable-unsafe-swiftshader", "--hide-scrollbars", "--no-first-run",
               "--user-data-dir=" + profile, "--window-size=%d,%d" % (WIDTH, HEIGHT),
               "--virtual-time-budget=20000", "--enable-logging=stderr", "--v=0"] + extra + [url]
    result = subprocess.run(command, capture_output=True, text=True, timeout=120)
    return result.stdout, result.stderr


def page_errors(stderr):
    """Console lines from the page that report an error (not Chromium's own noise)."""
    return [line for line in stderr.splitlines()
            if "Uncaught" in line or "geoskel view:" in line
            or re.search(r"ERROR:CONSOLE", line)]


def read_png(path):
    """(width, height, rows of (r, g, b)) of an 8-bit RGB or RGBA PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    at, idat = 8, b""
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    if depth != 8 or colour not in (2, 6) or interlace:
        fail("unexpected PNG layout (depth %d, colour type %d)" % (depth, colour))
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous, at = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc
                                      else corner)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def is_skeleton(c):
    r, g, b = c
    return r > 90 and g < 0.55 * r and b < 0.55 * r


def is_branch_marker(c):
    return max(c) < 70 and max(c) - min(c) < 20


def is_background(c):
    return all(abs(v - 244) <= 6 for v in c)


def projector(points, nodes, width, height):
    """The page's camera from +z: the bounding sphere's centre in the middle of the canvas."""
    xs = [p[0] for p in points] + [n[0] for n in nodes]
    ys = [p[1] for p in points] + [n[1] for n in nodes]
    zs = [p[2] for p in points] + [0.0]
    low, high = (min(xs), min(ys), min(zs)), (max(xs), max(ys), max(zs))
    centre = [(a + b) / 2 for a, b in zip(low, high)]
    extent = math.dist(low, high) / 2
    distance = 1.1 * extent / math.sin(math.radians(FOV_DEGREES / 2))
    focal = (height / 2) / math.tan(math.radians(FOV_DEGREES / 2))

    def project(x, y, z=0.0):
        scale = focal / (distance - (z - centre[2]))
        return width / 2 + (x - centre[0]) * scale, height / 2 - (y - centre[1]) * scale

    return project, focal / (distance + centre[2])


def distance_to_segment(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    t = max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / (ax * ax + ay * ay)))
    return math.hypot(p[0] - a[0] - t * ax, p[1] - a[1] - t * ay)


def check_screenshot(path, points, nodes):
    width, height, rows = read_png(path)
    project, pixels_per_unit = projector(points, nodes, width, height)
    segments = [(project(*a), project(*b)) for a, b in ARMS]
    tube = TUBE_SCALE * RADIUS * pixels_per_unit
    surface = RADIUS * pixels_per_unit
    counts = {"red on axis": 0, "axis samples": 0, "red far": 0, "red": 0, "shell": 0,
              "shell points": 0, "outside": 0, "outside background": 0, "branch": 0}
    for y in range(height):
        for x in range(width):
            c = rows[y][x]
            d = min(distance_to_segment((x + 0.5, y + 0.5), a, b) for a, b in segments)
            if is_skeleton(c):
                counts["red"] += 1
                if d > tube + 4:
                    counts["red far"] += 1
            if 1.6 * tube < d < 0.8 * surface:
                counts["shell"] += 1
                if not is_background(c) and not is_skeleton(c):
                    counts["shell points"] += 1
            if d > surface + 6:
                counts["outside"] += 1
                if is_background(c):
                    counts["outside background"] += 1
    # Along each arm's axis, away from the markers at the junction and the tips.
    for (a, b) in ARMS:
        for k in range(1, 40):
            t = 0.1 + 0.8 * k / 40
            px, py = project(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
            counts["axis samples"] += 1
            if is_skeleton(rows[int(py)][int(px)]):
                counts["red on axis"] += 1
    jx, jy = project(0.0, 0.0)
    for y in range(int(jy) - 12, int(jy) + 13):
        for x in range(int(jx) - 12, int(jx) + 13):
            if is_branch_marker(rows[y][x]):
                counts["branch"] += 1
    print("screenshot %dx%d, %.1f px per unit, tube %.1f px: %s" %
          (width, height, pixels_per_unit, tube, counts))
    if counts["red on axis"] < 0.95 * counts["axis samples"]:
        fail("the skeleton's colour is missing along the projected skeleton")
    if counts["red"] < 500:
        fail("too few skeleton pixels")
    if counts["red far"] > 0.01 * counts["red"]:
        fail("the skeleton's colour appears away from the projected skeleton")
    if counts["shell points"] < 0.5 * counts["shell"]:
        fail("the points' colours do not fill the tubes around the skeleton")
    if counts["outside background"] < 0.98 * counts["outside"]:
        fail("something is drawn outside the shape")
    if counts["branch"] < 20:
        fail("no branch-node marker at the junction")


def main():
    if len(sys.argv) != 3:
        fail("usage: check_view_in_chromium.py GEOSKEL_BINARY WORK_DIR")
    geoskel, work = sys.argv[1], sys.argv[2]
    chromium = find_chromium()
    if not chromium:
        print("SKIP: no chromium in PATH (scripts/install_dependencies.sh installs it)")
        sys.exit(SKIP)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    points, nodes = write_shape(work)
    page = os.path.join(work, "y.html")
    made = subprocess.run([geoskel, "view", os.path.join(work, "y.xyz"),
                           os.path.join(work, "y.swc"), "-o", page],
                          capture_output=True, text=True)
    if made.returncode != 0:
        fail("geoskel view failed: " + made.stderr.strip())
    url = "file://" + os.path.abspath(page)

    dom, stderr = run_chromium(chromium, work, url + "#view=z", ["--dump-dom"])
    state = re.search(r'data-geoskel="([^"]*)"', dom)
    if not state or state.group(1) != "ready":
        fail("the page did not get ready: %s\n%s" % (state.group(1) if state else "no state",
                                                     "\n".join(page_errors(stderr))))
    for text in ("8,856", "25 nodes", "1 branch node", "3 tips", "y.swc"):
        if text not in dom:
            fail("the panel does not show '%s'" % text)
    if page_errors(stderr):
        fail("console errors:\n" + "\n".join(page_errors(stderr)))

    shot = os.path.join(work, "shot.png")
    _, stderr = run_chromium(chromium, work, url + "#view=z&panel=0", ["--screenshot=" + shot])
    if page_errors(stderr):
        fail("console errors:\n" + "\n".join(page_errors(stderr)))
    if not os.path.exists(shot):
        fail("no screenshot")
    check_screenshot(shot, points, nodes)
    print("PASS: the page renders in headless Chromium (WebGL through SwiftShader)")


if __name__ == "__main__":
    main()
