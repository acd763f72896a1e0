#!/usr/bin/env python3
"""Classify the orbit of a fibre in simple shear from its shapes (standard library only).

    classifyOrbit.py SERIES [--fibre I] [--normal X Y Z] [--out FILE] [--expect CLASS]

SERIES is a VTK PolyData series: a `.vtp.series` file, a folder holding one
(the standalone runner's --out folder, or VTK/<cloud>/ of an OpenFOAM case), or
an OpenFOAM case folder (VTK/<the only cloud>/). Each frame holds the fibre as a
polyline through its N + 1 end and joint points, so the shape is measured from
the points themselves, the same way for the coupled and the standalone runs.

Measured per frame (fibre I, default 0; L = the arc length, the sum of the N
segment lengths l_i; t_i the unit axis of segment i):
  * r = |p_N - p_0| / L, the end-to-end distance over the length (1: straight);
  * the signed in-plane bend of joint j between segments j-1 and j,
        theta_j = atan2((t_{j-1} x t_j) . n, t_{j-1} . t_j),
    n the normal of the flow-gradient plane (default (0 0 1): the shear
    v = (gamma_dot y, 0, 0)), and the dimensionless curvature
        k_j = theta_j / ((l_{j-1} + l_j) / 2) * L;
  * K = max_j |k_j|, the largest curvature times L;
  * the number of sign changes of k_j along the fibre, counting only the joints
    that carry a clear curvature, |k_j| >= SIGN_FRACTION * K (a nearly straight
    stretch, or the inflexion point itself, has no reliable sign);
  * the angle of the end-to-end vector from the flow direction x.

Over the run:
  * r_min, the smallest r (the most compressed moment of the flip);
  * K_max, the largest K, and the frame t* where it occurs (the most bent moment);
  * n_sign, the sign changes at t*; and n_sign_bent, the most sign changes in
    any frame that is clearly bent (K >= BENT_FRACTION * K_max and r < RIGID_R);
  * turned, how far the end-to-end vector turned (degrees) and r_last, the r of
    the last frame (after the flip: straight again?).

The rule (Forgacs & Mason 1959b orbit classes; thresholds below):
  * no flip: the end-to-end vector turned by less than FLIP_DEGREES: not classified;
  * rigid: r_min > RIGID_R (it turns as a rod; an arc bent by 1.1 rad has r = 0.95);
  * snake-like: not rigid, and the curvature changes sign along the fibre
    (S shape, or ends curled against the middle) at the most bent moment t*
    (n_sign >= 1);
  * springy: not rigid, one sign of curvature at t* (a U or C shape, n_sign = 0),
    and straight again at the end of the run (r_last > RIGID_R);
  * otherwise (bent with one sign and not straightened: coiled, or the run
    stopped mid-flip): not classified.

Prints the measured quantities and a line 'class: <rigid|springy|snake-like|
unclassified>'; with --out also writes them as 'key value' lines. With
--expect CLASS it prints PASS/FAIL and exits 1 when the class differs.
Exit code 2 on unreadable input.
"""

import argparse
import base64
import json
import math
import os
import re
import struct
import sys
import xml.etree.ElementTree as ET

RIGID_R = 0.95          # r_min above this: rigid
SIGN_FRACTION = 0.1     # joints with |k_j| below this fraction of K carry no sign
BENT_FRACTION = 0.5     # frames with K above this fraction of K_max count as bent
FLIP_DEGREES = 90.0     # the end-to-end vector must turn past the gradient direction

CLASSES = ("rigid", "springy", "snake-like", "unclassified")


class OrbitError(Exception):
    pass


def find_series(path):
    """The .vtp.series file of SERIES (file, folder with one, or case folder)."""
    if os.path.isfile(path):
        if not path.endswith(".vtp.series"):
            raise OrbitError(f"{path}: not a .vtp.series file")
        return path
    if not os.path.isdir(path):
        raise OrbitError(f"{path}: no such file or folder")
    here = [f for f in os.listdir(path) if f.endswith(".vtp.series")]
    if len(here) == 1:
        return os.path.join(path, here[0])
    if len(here) > 1:
        raise OrbitError(f"{path}: more than one .vtp.series file: {sorted(here)}")
    vtk = os.path.join(path, "VTK")
    clouds = sorted(c for c in os.listdir(vtk) if os.path.isdir(os.path.join(vtk, c))) \
        if os.path.isdir(vtk) else []
    if len(clouds) != 1:
        raise OrbitError(f"{path}: no .vtp.series file, and VTK/ holds {clouds or 'no'}"
                         " cloud folder(s) (need exactly one)")
    return find_series(os.path.join(vtk, clouds[0]))


def _decode(array, where, header64):
    """Values of a DataArray (ascii, or inline binary with a UInt32/UInt64 header)."""
    fmt = array.get("format", "ascii")
    kind = array.get("type")
    text = (array.text or "").strip()
    if fmt == "ascii":
        return [float(v) for v in text.split()]
    if fmt != "binary":
        raise OrbitError(f"{where}: DataArray format '{fmt}' is not supported (ascii, binary)")
    codes = {"Float64": "d", "Float32": "f", "Int64": "q", "UInt64": "Q",
             "Int32": "i", "UInt32": "I"}
    if kind not in codes:
        raise OrbitError(f"{where}: DataArray type '{kind}' is not supported")
    raw = base64.b64decode(text)
    header = 8 if header64 else 4
    nbytes = struct.unpack("<Q" if header == 8 else "<I", raw[:header])[0]
    size = struct.calcsize(codes[kind])
    if nbytes % size or header + nbytes > len(raw):
        raise OrbitError(f"{where}: DataArray of {nbytes} bytes does not fit its data")
    return list(struct.unpack(f"<{nbytes // size}{codes[kind]}", raw[header:header + nbytes]))


def read_polylines(path):
    """The polylines of one .vtp file: a list of point lists [(x, y, z), ...]."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        raise OrbitError(f"{path}: {e}")
    if root.get("compressor"):
        raise OrbitError(f"{path}: compressed VTK files are not supported")
    if root.get("byte_order", "LittleEndian") != "LittleEndian":
        raise OrbitError(f"{path}: big-endian VTK files are not supported")
    header64 = root.get("header_type", "UInt32") == "UInt64"
    piece = root.find("PolyData/Piece")
    if piece is None:
        raise OrbitError(f"{path}: no PolyData Piece")
    points = piece.find("Points/DataArray")
    conn = piece.find("Lines/DataArray[@Name='connectivity']")
    offs = piece.find("Lines/DataArray[@Name='offsets']")
    if points is None or conn is None or offs is None:
        raise OrbitError(f"{path}: no Points or Lines (connectivity, offsets)")
    xyz = _decode(points, path, header64)
    if len(xyz) % 3:
        raise OrbitError(f"{path}: {len(xyz)} point coordinates, not a multiple of 3")
    pts = [tuple(xyz[i:i + 3]) for i in range(0, len(xyz), 3)]
    ids = [int(v) for v in _decode(conn, path, header64)]
    ends = [int(v) for v in _decode(offs, path, header64)]
    lines, start = [], 0
    for end in ends:
        if not 0 <= start < end <= len(ids):
            raise OrbitError(f"{path}: line offsets {ends} do not fit {len(ids)} ids")
        try:
            lines.append([pts[i] for i in ids[start:end]])
        except IndexError:
            raise OrbitError(f"{path}: a line refers to a point beyond {len(pts)}")
        start = end
    return lines


def read_series(path):
    """[(time, file), ...] of a .vtp.series file, sorted by time."""
    try:
        with open(path) as f:
            entries = json.load(f)["files"]
        frames = [(float(e["time"]), os.path.join(os.path.dirname(path), e["name"]))
                  for e in entries]
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise OrbitError(f"{path}: not a readable .vtp.series file ({e})")
    if not frames:
        raise OrbitError(f"{path}: lists no files")
    return sorted(frames)


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def shape(points, normal):
    """Shape quantities of one fibre polyline (see the module text)."""
    if len(points) < 2:
        raise OrbitError(f"a fibre polyline of {len(points)} point(s)")
    seg = [_sub(b, a) for a, b in zip(points, points[1:])]
    lengths = [math.sqrt(_dot(s, s)) for s in seg]
    if min(lengths) <= 0.0:
        raise OrbitError("a fibre segment of zero length")
    axes = [tuple(c / n for c in s) for s, n in zip(seg, lengths)]
    total = sum(lengths)
    e = _sub(points[-1], points[0])
    k = []
    for j in range(1, len(axes)):
        a, b = axes[j - 1], axes[j]
        theta = math.atan2(_dot(_cross(a, b), normal), _dot(a, b))
        k.append(theta / (0.5 * (lengths[j - 1] + lengths[j])) * total)
    big = max((abs(v) for v in k), default=0.0)
    signs = [1 if v > 0 else -1 for v in k if big > 0.0 and abs(v) >= SIGN_FRACTION * big]
    changes = sum(1 for s, t in zip(signs, signs[1:]) if s != t)
    return {
        "length": total,
        "r": math.sqrt(_dot(e, e)) / total,
        "angle": math.atan2(e[1], e[0]),
        "curvature": k,
        "K": big,
        "sign_changes": changes,
    }


def classify(frames, fibre=0, normal=(0.0, 0.0, 1.0)):
    """Measure every frame [(time, file)] and apply the rule; returns a dict."""
    n = math.sqrt(_dot(normal, normal))
    if n == 0.0:
        raise OrbitError("the plane normal is the zero vector")
    normal = tuple(c / n for c in normal)
    rows = []
    for time, path in frames:
        lines = read_polylines(path)
        if fibre >= len(lines):
            raise OrbitError(f"{path}: no fibre {fibre} ({len(lines)} polyline(s))")
        s = shape(lines[fibre], normal)
        s["time"] = time
        rows.append(s)
    # Turned angle of the end-to-end vector (unwrapped; the shear turns it clockwise).
    turned, prev = 0.0, None
    for s in rows:
        if prev is not None:
            d = s["angle"] - prev
            d -= 2.0 * math.pi * round(d / (2.0 * math.pi))
            turned += d
        prev = s["angle"]
    turned = abs(math.degrees(turned))
    most = max(rows, key=lambda s: s["K"])
    least = min(rows, key=lambda s: s["r"])
    k_max = most["K"]
    bent = [s for s in rows if s["K"] >= BENT_FRACTION * k_max and s["r"] < RIGID_R]
    result = {
        "frames": len(rows),
        "t_first": rows[0]["time"],
        "t_last": rows[-1]["time"],
        "turned_degrees": turned,
        "r_min": least["r"],
        "t_r_min": least["time"],
        "K_max": k_max,
        "t_K_max": most["time"],
        "n_sign": most["sign_changes"],
        "n_sign_bent": max((s["sign_changes"] for s in bent), default=0),
        "r_last": rows[-1]["r"],
        "curvature_at_t_K_max": most["curvature"],
    }
    if turned < FLIP_DEGREES:
        cls, why = "unclassified", f"no flip: the fibre turned by {turned:.1f} degrees only"
    elif least["r"] > RIGID_R:
        cls, why = "rigid", f"r_min = {least['r']:.6f} > {RIGID_R}"
    elif most["sign_changes"] >= 1:
        cls, why = "snake-like", (f"r_min = {least['r']:.4f} <= {RIGID_R} and the curvature"
                                  f" changes sign {most['sign_changes']} time(s) along the"
                                  f" fibre at the most bent moment t = {most['time']:g} s")
    elif rows[-1]["r"] > RIGID_R:
        cls, why = "springy", (f"r_min = {least['r']:.4f} <= {RIGID_R}, one sign of curvature"
                               f" at the most bent moment t = {most['time']:g} s, straight"
                               f" again at the end (r_last = {rows[-1]['r']:.4f})")
    else:
        cls, why = "unclassified", (f"bent with one sign of curvature (r_min ="
                                    f" {least['r']:.4f}) and not straight again at the end"
                                    f" (r_last = {rows[-1]['r']:.4f} <= {RIGID_R})")
    result["class"] = cls
    result["reason"] = why
    return result


def report(result):
    k = result["curvature_at_t_K_max"]
    lines = [
        f"frames {result['frames']} (t = {result['t_first']:g} to {result['t_last']:g} s)",
        f"turned_degrees {result['turned_degrees']:.2f}",
        f"r_min {result['r_min']:.8f} (at t = {result['t_r_min']:g} s)",
        f"K_max {result['K_max']:.6g} (at t = {result['t_K_max']:g} s)",
        f"n_sign {result['n_sign']}",
        f"n_sign_bent {result['n_sign_bent']}",
        f"r_last {result['r_last']:.8f}",
        "curvature_L_at_t_K_max " + " ".join(f"{v:.4g}" for v in k),
        f"thresholds RIGID_R {RIGID_R} SIGN_FRACTION {SIGN_FRACTION}"
        f" BENT_FRACTION {BENT_FRACTION} FLIP_DEGREES {FLIP_DEGREES}",
        f"reason {result['reason']}",
        f"class: {result['class']}",
    ]
    return "\n".join(lines) + "\n"


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("series", help=".vtp.series file, its folder, or an OpenFOAM case")
    parser.add_argument("--fibre", type=int, default=0)
    parser.add_argument("--normal", type=float, nargs=3, default=[0.0, 0.0, 1.0],
                        metavar=("X", "Y", "Z"), help="normal of the flow-gradient plane")
    parser.add_argument("--out", help="also write the result to this file")
    parser.add_argument("--expect", choices=CLASSES[:3],
                        help="PASS/FAIL against this class (exit 1 on FAIL)")
    args = parser.parse_args(argv[1:])
    try:
        series = find_series(args.series)
        result = classify(read_series(series), args.fibre, tuple(args.normal))
    except OrbitError as e:
        print(f"classifyOrbit.py: ERROR: {e}", file=sys.stderr)
        return 2
    text = f"series {series}\n" + report(result)
    sys.stdout.write(text)
    if args.out:
        os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
        with open(args.out, "w") as f:
            f.write(text)
    if args.expect:
        ok = result["class"] == args.expect
        print(f"{'PASS' if ok else 'FAIL'}: orbit class {result['class']}"
              f" (expected {args.expect}): {result['reason']}")
        return 0 if ok else 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
