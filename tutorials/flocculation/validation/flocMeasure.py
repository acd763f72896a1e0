"""The floc measure of the flocculation tutorial: for each run (a `fiberfoam run` output
folder or an OpenFOAM case of pisoFoam/: runs.py) and each written time, from the fibres'
polylines (their segments as capsules in the run's box: Lees-Edwards, or cyclic in x and z
between walls in y):

  - touching: segment pairs with a gap below 1e-2 d (every pair but chain neighbours, as the
    core counts them in the runner's contacts.csv and the adapter's log; both must agree: a
    check that the geometry here is the core's);
  - clusters of fibres joined by touching pairs (of different fibres): the fraction of fibres
    in a cluster of two or more, the weight-average cluster size sum(s^2)/sum(s) (the size of
    the cluster a fibre picked at random is in) and the largest;
  - the concentration on a coarse grid (cells about L/3 wide): the variance of the number of
    segment centres a cell over its mean (1 for independent points; flocs raise it; the
    start is below 1, since fibres placed without overlaps at this crowding fill the box more
    evenly than independent points). Its sampling error, for independent cells, is about
    sqrt(2 / (cells - 1)) of it (13 % with 5^3 cells).

    python3 flocMeasure.py --out FILE RUN_DIR...    (names from the folders)

Prints a table per run and the mean over the second half of the strain, writes them to FILE,
and writes RUN_DIR/flocs_last.vtp: the last time's fibres moved whole into the box (by their
centre's image), with cell data `cluster_size` and `touching`, for the picture. Checks only
what must hold whatever the physics: every measure finite, the touching count equal to the
runner's (or the adapter's), and no gap below -1e-3 d at any written time (the runner's or
the adapter's smallest gap, and that of the touching pairs found here). Exits non-zero with
FAIL lines otherwise. Python standard library only.
"""
import argparse
import base64
import math
import os
import re
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsules import Grid, gap  # noqa: E402
from runs import Run  # noqa: E402

TOUCH = 1e-2          # a touching pair: gap below this many diameters (the runner's)
OVERLAP_LIMIT = -1e-3  # the contacts' promise (docs/contacts.md): no gap below -1e-3 d


def data_arrays(path):
    """The binary DataArrays of a VTK XML file the core wrote (the runner's and the adapter's
    alike: base64, a UInt64 byte count first), by (section, name)."""
    text = open(path).read()
    out = {}
    for section in ("PointData", "CellData", "Points", "Lines"):
        part = re.search(rf"<{section}[^>]*>(.*?)</{section}>", text, re.S)
        if not part:
            continue
        for head, body in re.findall(r"<DataArray([^>]*)>([^<]*)</DataArray>", part.group(1)):
            kind = re.search(r'type="(\w+)"', head).group(1)
            name = re.search(r'Name="(\w+)"', head).group(1)
            raw = base64.b64decode(body.strip())
            count = struct.unpack("<Q", raw[:8])[0]
            code = {"Float64": "d", "Int64": "q", "UInt64": "Q"}[kind]
            out[(section, name)] = struct.unpack(f"<{count // 8}{code}", raw[8:8 + count])
    return out


def fibres_at(path, origin):
    """The fibres of one polyline file, moved by ORIGIN: a list of point lists."""
    a = data_arrays(path)
    xyz = a[("Points", "Points")]
    points = [[xyz[3 * i + k] + origin[k] for k in range(3)] for i in range(len(xyz) // 3)]
    conn, offsets = a[("Lines", "connectivity")], a[("Lines", "offsets")]
    fibres, start = [], 0
    for end in offsets:
        fibres.append([points[j] for j in conn[start:end]])
        start = end
    return fibres


def measure(fibres, box, diameter, grid_cells):
    capsules = []           # (fibre, segment, capsule)
    for f, pts in enumerate(fibres):
        for s in range(len(pts) - 1):
            a, b = pts[s], pts[s + 1]
            capsules.append((f, s, ([(a[k] + b[k]) / 2 for k in range(3)],
                                    [(b[k] - a[k]) / 2 for k in range(3)], diameter / 2)))
    reach = max(math.sqrt(sum(x * x for x in c[1])) for _, _, c in capsules) + diameter / 2
    cut = TOUCH * diameter
    grid = Grid(box, 2 * reach + cut)
    for i, (_, _, c) in enumerate(capsules):
        grid.add(i, c)
    touching = 0
    least = math.inf        # the smallest gap of the touching pairs
    parent = list(range(len(fibres)))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    per_fibre = [0] * len(fibres)
    for i, (fa, sa, ca) in enumerate(capsules):
        for j, cb in grid.near(ca[0]):
            fb, sb = capsules[j][0], capsules[j][1]
            if j <= i or (fa == fb and abs(sa - sb) < 2):
                continue
            g = gap(ca, cb, box, cut)
            if g < cut:
                touching += 1
                least = min(least, g)
                per_fibre[fa] += 1
                if fb != fa:
                    per_fibre[fb] += 1
                    parent[root(fa)] = root(fb)
    sizes = {}
    for f in range(len(fibres)):
        sizes[root(f)] = sizes.get(root(f), 0) + 1
    cluster_size = [sizes[root(f)] for f in range(len(fibres))]
    n = len(fibres)
    # The concentration of segment centres on a coarse grid (wrapped into the box).
    counts = [0] * grid_cells ** 3
    for _, _, c in capsules:
        w = box.wrap(c[0])
        idx = [min(grid_cells - 1, int(w[k] / box.size[k] * grid_cells)) for k in range(3)]
        counts[(idx[2] * grid_cells + idx[1]) * grid_cells + idx[0]] += 1
    mean = len(capsules) / len(counts)
    variance = sum((c - mean) ** 2 for c in counts) / len(counts)
    return {
        "fibres": n,
        "touching": touching,
        "touching_per_fibre": 2.0 * touching / n,
        "in_flocs": sum(1 for s in cluster_size if s > 1) / n,
        "weight_average": sum(s * s for s in sizes.values()) / n,
        "largest": max(sizes.values()),
        "concentration_variance": variance / mean,
        "least_gap": least,
        "cluster_size": cluster_size,
        "per_fibre": per_fibre,
    }


def write_last(path, fibres, box, m):
    """The fibres moved whole into the box, ASCII VTK PolyData, cell data cluster_size and
    touching (pairs a fibre's segments are in)."""
    moved = []
    for pts in fibres:
        centre = [sum(p[k] for p in pts) / len(pts) for k in range(3)]
        w = box.wrap(centre)
        moved.append([[p[k] + w[k] - centre[k] for k in range(3)] for p in pts])
    npts = sum(len(p) for p in moved)
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0">\n<PolyData>\n'
                f'<Piece NumberOfPoints="{npts}" NumberOfLines="{len(moved)}">\n<Points>\n'
                '<DataArray type="Float64" NumberOfComponents="3" format="ascii">\n')
        f.write("\n".join(" ".join(f"{x!r}" for x in p) for pts in moved for p in pts))
        f.write('\n</DataArray>\n</Points>\n<Lines>\n'
                '<DataArray type="Int64" Name="connectivity" format="ascii">\n')
        f.write(" ".join(str(i) for i in range(npts)))
        offsets, at = [], 0
        for pts in moved:
            at += len(pts)
            offsets.append(at)
        f.write('\n</DataArray>\n<DataArray type="Int64" Name="offsets" format="ascii">\n')
        f.write(" ".join(str(o) for o in offsets))
        f.write('\n</DataArray>\n</Lines>\n<CellData Scalars="cluster_size">\n')
        for name in ("cluster_size", "per_fibre"):
            label = "touching" if name == "per_fibre" else name
            f.write(f'<DataArray type="Int64" Name="{label}" format="ascii">\n')
            f.write(" ".join(str(v) for v in m[name]))
            f.write("\n</DataArray>\n")
        f.write("</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n")


COLUMNS = [("strain", "{:6.2f}"), ("fibres", "{:6d}"), ("touching_per_fibre", "{:8.3f}"),
           ("in_flocs", "{:8.3f}"), ("weight_average", "{:8.2f}"), ("largest", "{:7d}"),
           ("concentration_variance", "{:8.3f}"), ("min_gap_d", "{:+10.2e}")]
HEADER = "strain  fibres  touch/f  in_flocs  <s>_w  largest  var/mean  min_gap/d"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("runs", nargs="+")
    args = parser.parse_args()
    failures, lines, summary = [], [], []
    for folder in args.runs:
        run = Run(folder)
        name, size, diameter = run.name, run.size, run.diameter
        whose = "the adapter's log" if run.foam else "the runner's contacts.csv"
        length = None
        grid_cells = None
        rows = []
        for t, path in run.frames:
            fibres = fibres_at(path, run.origin)
            if length is None:
                length = sum(math.dist(p, q) for p, q in zip(fibres[0], fibres[0][1:]))
                grid_cells = max(1, round(size[0] / (length / 3)))
            box = run.box(t)
            m = measure(fibres, box, diameter, grid_cells)
            row = run.census.get(round(t, 9))
            if row is None:
                failures.append(f"{name}: no count of touching pairs at t = {t:g} s in {whose}")
                continue
            touching, min_gap = row
            m["strain"] = run.shear_rate * t
            # The smallest gap is the runner's or the adapter's own; at the start, where the
            # adapter's log gives none, the polylines' (of the touching pairs)
            m["min_gap_d"] = (m["least_gap"] if min_gap is None else min_gap) / diameter
            if m["touching"] != touching:
                failures.append(f"{name}: t = {t:g} s: {m['touching']} touching pairs here, "
                                f"{touching} in {whose}")
            if not all(math.isfinite(m[k]) for k, _ in COLUMNS if k != "min_gap_d"):
                failures.append(f"{name}: t = {t:g} s: a measure is not finite")
            deepest = min(m["min_gap_d"], m["least_gap"] / diameter)
            if deepest < OVERLAP_LIMIT:
                failures.append(f"{name}: t = {t:g} s: smallest gap {deepest:.3e} d "
                                f"below {OVERLAP_LIMIT:g} d")
            rows.append(m)
            last = (fibres, box, m)
        write_last(os.path.join(folder, "flocs_last.vtp"), *last)
        kind = "OpenFOAM, walls in y" if run.foam else "the runner, Lees-Edwards"
        lines.append(f"{name} ({kind}): {len(last[0])} fibres, box {size[0] / diameter:.1f} d, "
                     f"grid {grid_cells}^3 cells of {size[0] / grid_cells / diameter:.1f} d")
        lines.append(HEADER)
        for m in rows:
            lines.append("  ".join(fmt.format(m[k]) for k, fmt in COLUMNS))
        late = [m for m in rows if m["strain"] >= rows[-1]["strain"] / 2]
        mean = {k: sum(m[k] for m in late) / len(late) for k, _ in COLUMNS}
        smallest = min(m["min_gap_d"] for m in rows)
        summary.append(f"{name:>14}  {mean['touching_per_fibre']:8.3f}  {mean['in_flocs']:8.3f}  "
                       f"{mean['weight_average']:7.2f}  {mean['largest']:8.1f}  "
                       f"{mean['concentration_variance']:8.3f}  {smallest:+10.2e}   "
                       f"(t = 0: {rows[0]['touching_per_fibre']:.3f}, "
                       f"{rows[0]['in_flocs']:.3f}, {rows[0]['weight_average']:.2f}, "
                       f"{rows[0]['concentration_variance']:.3f})")
        lines.append("")
        strain_from = late[0]["strain"]
    lines.append(f"Mean over strain {strain_from:g} to {rows[-1]['strain']:g} "
                 "(smallest gap: over all writes)")
    lines.append("           run   touch/f  in_flocs    <s>_w   largest  var/mean   min_gap/d")
    lines.extend(summary)
    text = "\n".join(lines)
    print(text)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w") as f:
        f.write(text + "\n")
    for message in failures:
        print(f"FAIL: {message}")
    if failures:
        sys.exit(1)
    print("PASS: the floc measures are finite, the touching pairs are the runner's (or the "
          f"adapter's), and no gap is below {OVERLAP_LIMIT:g} d")


main()
