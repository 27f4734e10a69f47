#!/usr/bin/env python3
"""Writes the fuzzers' seed corpora under fuzz/corpus/<target>/: one small valid file per
variant of each format (a few points on a ring), and for fuzz_extract_skeleton a tube and a Y
encoded as that target decodes them. Deterministic; rerun after changing a format:
    python3 fuzz/make_corpus.py
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
RING = [(math.cos(a), math.sin(a), 0.25 * i) for i, a in enumerate(i * 0.7 for i in range(8))]


def put(target, name, data):
    folder = os.path.join(HERE, "corpus", target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as out:
        out.write(data if isinstance(data, bytes) else data.encode())


def text_points(sep=" "):
    return "".join(sep.join("%.4f" % c for c in p) + "\n" for p in RING)


def ply(fmt, pack=None):
    head = "ply\nformat %s 1.0\ncomment seed\nelement vertex %d\n" % (fmt, len(RING))
    head += "property float x\nproperty float y\nproperty double z\nproperty uchar red\n"
    head += "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
    if pack is None:
        return (head + "".join("%g %g %g 7\n" % p for p in RING) + "3 0 1 2\n").encode()
    body = b"".join(struct.pack(pack + "ffdB", *p, 7) for p in RING)
    return head.encode() + body + struct.pack(pack + "Biii", 3, 0, 1, 2)


def pcd(data, fields="x y z", size="4 4 4", typ="F F F", count="1 1 1"):
    return ("# .PCD v0.7\nVERSION 0.7\nFIELDS %s\nSIZE %s\nTYPE %s\nCOUNT %s\nWIDTH %d\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n"
            % (fields, size, typ, count, len(RING), len(RING), data)).encode()


def lzf_literal(raw):
    out = b""
    for i in range(0, len(raw), 32):
        chunk = raw[i:i + 32]
        out += bytes([len(chunk) - 1]) + chunk
    return out


def las(minor, point_format, record_length):
    scale, offset = 0.001, 0.0
    header_size = {2: 227, 3: 235, 4: 375}[minor]
    head = b"LASF" + struct.pack("<HH16sBB32s32sHHHIIBHI", 0, 0, b"", 1, minor, b"seed", b"seed",
                                 1, 2026, header_size, header_size, 0, point_format,
                                 record_length, len(RING))
    head += struct.pack("<5I", len(RING), 0, 0, 0, 0)
    head += struct.pack("<3d3d", scale, scale, scale, offset, offset, offset)
    xs, ys, zs = zip(*RING)
    head += struct.pack("<6d", max(xs), min(xs), max(ys), min(ys), max(zs), min(zs))
    if minor >= 3:
        head += struct.pack("<Q", 0)  # start of waveform data
    if minor >= 4:
        head += struct.pack("<QIQ15Q", 0, 0, len(RING), len(RING), *([0] * 14))
    assert len(head) == header_size, (minor, len(head))
    body = b""
    for p in RING:
        record = struct.pack("<3i", *(round(c / scale) for c in p))
        body += record + b"\0" * (record_length - len(record))
    return head + body


def stl_binary():
    tris = [(RING[i], RING[i + 1], RING[i + 2]) for i in range(len(RING) - 2)]
    out = b"seed".ljust(80, b" ") + struct.pack("<I", len(tris))
    for t in tris:
        out += struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *v) for v in t) + b"\0\0"
    return out


def stl_ascii():
    out = "solid seed\n"
    for i in range(len(RING) - 2):
        out += " facet normal 0 0 1\n  outer loop\n"
        out += "".join("   vertex %g %g %g\n" % RING[i + k] for k in range(3))
        out += "  endloop\n endfacet\n"
    return out + "endsolid seed\n"


def extract_seed(params, shape):
    """fuzz_extract_skeleton's bytes: 12 parameter bytes, a mode byte (0: int16 grid), points."""
    return bytes(params) + b"\0" + b"".join(
        struct.pack("<3h", *(int(round(c * 100)) for c in p)) for p in shape)


def tube(n, length=8.0, axis_offset=(0, 0, 0)):
    pts = []
    for i in range(n):
        a = i * 2.399963  # golden angle: an even spread
        z = length * i / n
        pts.append((math.cos(a) + axis_offset[0], math.sin(a) + axis_offset[1], z + axis_offset[2]))
    return pts


def y_shape(n):
    stem = tube(n // 2)
    branch = [(x + z * 0.5 - 2.0, y, z + 4.0) for x, y, z in tube(n // 4, 4.0)]
    other = [(x - z * 0.5 + 2.0, y, z + 4.0) for x, y, z in tube(n // 4, 4.0)]
    return stem + branch + other


def planar_stack(planes=17, per_plane=60, spacing=0.5):
    """A tube cut across by parallel planes, as CT contours: rings 0.1 apart on planes 0.5 apart."""
    return [(math.cos(2 * math.pi * i / per_plane), math.sin(2 * math.pi * i / per_plane), k * spacing)
            for k in range(planes) for i in range(per_plane)]


def main():
    put("fuzz_read_ply", "ascii.ply", ply("ascii"))
    put("fuzz_read_ply", "binary_le.ply", ply("binary_little_endian", "<"))
    put("fuzz_read_ply", "binary_be.ply", ply("binary_big_endian", ">"))
    put("fuzz_read_text", "plain.xyz", "\0" + text_points())
    put("fuzz_read_text", "header.csv", "\1# comment\nx,y,z,intensity\n" + text_points(",").replace("\n", ",1\n"))
    put("fuzz_read_text", "indices.txt", "\2// comment\n\n" + text_points("\t").replace("\n", "\r\n"))
    put("fuzz_read_text", "cloudcompare.pts", "\3//X;Y;Z\n" + text_points(";"))
    put("fuzz_read_pcd", "ascii.pcd", pcd("ascii") + text_points().encode())
    put("fuzz_read_pcd", "binary.pcd",
        pcd("binary", "x y z rgb", "4 4 8 4", "F F F U", "1 1 1 1") +
        b"".join(struct.pack("<ffdI", *p, 0xff00ff) for p in RING))
    field_major = b"".join(struct.pack("<%df" % len(RING), *[p[c] for p in RING]) for c in range(3))
    compressed = lzf_literal(field_major)
    put("fuzz_read_pcd", "compressed.pcd",
        pcd("binary_compressed") + struct.pack("<II", len(compressed), len(field_major)) + compressed)
    put("fuzz_read_las", "v12_format0.las", las(2, 0, 20))
    put("fuzz_read_las", "v13_format1.las", las(3, 1, 28))
    put("fuzz_read_las", "v14_format6.las", las(4, 6, 30))
    put("fuzz_read_obj", "mesh.obj", "# seed\no ring\n" + "".join("v %g %g %g\n" % p for p in RING) +
        "vn 0 0 1\nvt 0 0\nf 1 2 3\nf 2/1/1 3/1/1 4/1/1\n")
    put("fuzz_read_off", "mesh.off", "OFF\n# seed\n%d 1 0\n" % len(RING) +
        "".join("%g %g %g\n" % p for p in RING) + "3 0 1 2\n")
    put("fuzz_read_off", "colored.off", "COFF\n%d 0 0\n" % len(RING) +
        "".join("%g %g %g 255 0 0 255\n" % p for p in RING))
    put("fuzz_read_stl", "ascii.stl", stl_ascii())
    put("fuzz_read_stl", "binary.stl", stl_binary())

    chain = [(0, 0, 0, 1.0), (0, 0, 1, 0.9), (0, 0, 2, 0.8), (0.5, 0, 3, 0.5), (-0.5, 0, 3, 0.5)]
    parents = [-1, 1, 2, 3, 3]
    put("fuzz_read_skeleton_swc", "tree.swc", "# seed\n" + "".join(
        "%d 1 %g %g %g %g %d\n" % (i + 1, *n, parents[i]) for i, n in enumerate(chain)))
    nodes = ",".join('{"id":%d,"x":%g,"y":%g,"z":%g,"radius":%g,"level":%d}' % (i, *n, i)
                     for i, n in enumerate(chain))
    put("fuzz_read_skeleton_json", "tree.json",
        '{"format":"geoskel","nodes":[%s],"edges":[[0,1],[1,2],[2,3],[2,4]],"params":{"a":[1,true,null,"s\\u00e9"]}}\n' % nodes)
    put("fuzz_read_skeleton_obj", "tree.obj", "".join("v %g %g %g\n" % n[:3] for n in chain) +
        "l 1 2 3 4\nl 3 5\n")
    ply_skel = ("ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                "property float z\nproperty float radius\nelement edge 4\nproperty int vertex1\n"
                "property int vertex2\nend_header\n" + "".join("%g %g %g %g\n" % n for n in chain) +
                "0 1\n1 2\n2 3\n2 4\n")
    put("fuzz_read_skeleton_ply", "tree.ply", ply_skel)
    put("fuzz_read_skeleton_ply", "binary.ply", (
        "ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
        "property float z\nelement edge 4\nproperty int vertex1\nproperty int vertex2\nend_header\n").encode()
        + b"".join(struct.pack("<3f", *n[:3]) for n in chain)
        + b"".join(struct.pack("<2i", a, b) for a, b in [(0, 1), (1, 2), (2, 3), (2, 4)]))

    defaults = [0, 0, 26, 230, 0, 112, 0b1111, 128, 128, 217, 0, 0]
    put("fuzz_extract_skeleton", "tube_defaults", extract_seed(defaults, tube(300)))
    put("fuzz_extract_skeleton", "y_paper_rule", extract_seed([5, 7, 0, 255, 1, 60, 0b10110, 0, 0, 0, 200, 2], y_shape(400)))
    put("fuzz_extract_skeleton", "two_tubes_lowest_z",
        extract_seed([9, 20, 10, 240, 2, 90, 0b0101, 64, 64, 128, 0, 9], tube(150) + tube(150, 4.0, (30, 0, 0))))
    put("fuzz_extract_skeleton", "planar_stack", extract_seed(defaults, planar_stack()))


if __name__ == "__main__":
    main()
