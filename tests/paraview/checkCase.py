"""Open a shear-box case with ParaView's OpenFOAM reader and check the fibre output.

    xvfb-run -a pvbatch checkCase.py --case CASE --cloud NAME --segments N --fibres F

Checks, at every time the reader offers:
  - the region lagrangian/<cloud> has N*F points (one per segment), spread along
    the fibre: for a straight fibre the segment centres span (N-1)/N of the
    end-to-end vector the function object wrote for that time; for an arc of
    radius R (--curvature-radius, segments turned by a = 2 asin(l / 2R)) they
    span cos(a/2) sin((N-1) a/2) / sin(N a/2) of it (checked to 1e-6 of the
    fibre length when the time series is there: the fibre keeps its shape
    between the flips);
  - the internal mesh is there (1000 cells for the shear box);
and in VTK/<cloud>/<cloud>.vtp.series: one entry per written time folder, each file
holding F polylines.
With --decomposed the reader reads the processor* folders (a decomposed case, the
cloud split over processors) and the written times are processor0's.
Prints one line per time and a last line PASS/FAIL; exits non-zero on failure.
"""

import argparse
import glob
import json
import math
import os
import sys

from paraview import servermanager
from paraview.simple import OpenFOAMReader, UpdatePipeline, XMLPolyDataReader

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from foamBlocks import blocks  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--case", required=True)
    parser.add_argument("--cloud", required=True)
    parser.add_argument("--segments", type=int, required=True)
    parser.add_argument("--fibres", type=int, default=1)
    parser.add_argument("--length", type=float, default=None,
                        help="fibre length, m (for the shape check)")
    parser.add_argument("--curvature-radius", type=float, default=None,
                        help="radius of the fibre's unstressed arc, m (default: straight)")
    parser.add_argument("--decomposed", action="store_true",
                        help="read the processor* folders (the reader's Decomposed Case)")
    args = parser.parse_args()
    case = os.path.abspath(args.case)
    problems = []

    foam = glob.glob(os.path.join(case, "*.foam"))
    if not foam:
        foam = [os.path.join(case, os.path.basename(case) + ".foam")]
        open(foam[0], "a").close()

    # The function object's time series, for the shape check.
    sys.path.insert(0, os.path.join(case, "..", "tools"))
    series = None
    try:
        import fiberSeries
        _, s = fiberSeries.coupled_series(case)
        series = {round(r["solver_time"], 9): r for r in s.get(0, [])}
    except Exception as e:  # the shape check is then skipped, and said so
        print(f"note: no fibre time series ({e}): shape check skipped")

    reader = OpenFOAMReader(FileName=foam[0])
    if args.decomposed:
        reader.CaseType = "Decomposed Case"
    reader.MeshRegions = ["internalMesh", f"lagrangian/{args.cloud}"]
    reader.SkipZeroTime = 0     # the start time holds the cloud too
    reader.Refresh()            # re-read the time list with the setting
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    expected = args.segments * args.fibres
    checked = 0
    for t in times:
        UpdatePipeline(time=t, proxy=reader)
        data = servermanager.Fetch(reader)
        cloud = [(n, d) for n, d in blocks(data) if args.cloud in n]
        mesh = [(n, d) for n, d in blocks(data) if "internalMesh" in n]
        n_cells = sum(d.GetNumberOfCells() for _, d in mesh)
        n_points = sum(d.GetNumberOfPoints() for _, d in cloud)
        line = f"t = {t:g}: internalMesh {n_cells} cells, lagrangian/{args.cloud} {n_points} points"
        if n_cells == 0:
            problems.append(f"t = {t:g}: no internal mesh")
        if n_points != expected:
            problems.append(f"t = {t:g}: {n_points} cloud points, expected {expected}")
        elif series is not None and args.fibres == 1 and args.length:
            pts = [p for _, d in cloud for p in (d.GetPoint(i) for i in range(d.GetNumberOfPoints()))]
            # The two segment centres farthest apart: the first and last segments.
            a, b = max(((p, q) for p in pts for q in pts), key=lambda pq: math.dist(*pq))
            span = math.dist(a, b)
            row = series.get(round(t, 9))
            if row is None:
                line += " (no time-series row)"
            else:
                e = math.sqrt(sum(c * c for c in row["end_to_end"]))
                n = args.segments
                if args.curvature_radius:
                    a = 2 * math.asin(0.5 * args.length / n / args.curvature_radius)
                    ratio = math.cos(a / 2) * math.sin((n - 1) * a / 2) / math.sin(n * a / 2)
                    shape = f"arc of R = {args.curvature_radius:g} m"
                else:
                    ratio = (n - 1) / n
                    shape = "straight"
                want = ratio * e
                err = abs(span - want) / args.length
                line += (f", centres span {span:.6e} m = {ratio:.9f} |e| {want:.6e} m"
                         f" ({shape}; error {err:.1e} L)")
                if err > 1e-6:
                    problems.append(f"t = {t:g}: segment centres span {span:g} m,"
                                    f" expected {want:g} m from the time series")
        print(line)
        checked += 1

    # The VTK series: one entry per written time folder, F polylines each.
    folders = os.path.join(case, "processor0") if args.decomposed else case
    written = sorted(
        float(n) for n in os.listdir(folders)
        if os.path.isdir(os.path.join(folders, n, "lagrangian", args.cloud))
    )
    series_file = os.path.join(case, "VTK", args.cloud, f"{args.cloud}.vtp.series")
    vtk_times = []
    if not os.path.isfile(series_file):
        problems.append(f"no {series_file}")
    else:
        with open(series_file) as f:
            entries = json.load(f)["files"]
        for e in entries:
            path = os.path.join(os.path.dirname(series_file), e["name"])
            if not os.path.isfile(path):
                problems.append(f"{e['name']} listed in the series but missing")
                continue
            poly = servermanager.Fetch(XMLPolyDataReader(FileName=[path]))
            lines = poly.GetNumberOfLines()
            vtk_times.append(float(e["time"]))
            if lines != args.fibres:
                problems.append(f"{e['name']} (t = {e['time']}): {lines} polylines, expected {args.fibres}")
        missing = [t for t in written if not any(abs(t - v) <= 1e-9 * max(1, t) for v in vtk_times)]
        if missing:
            problems.append(f"written times without a VTK entry: {missing}")
        print(f"VTK series: {len(entries)} files at t = {vtk_times}; time folders with the cloud: {written}")

    if checked < 2:
        problems.append(f"only {checked} time(s) offered by the reader")
    if problems:
        print("FAIL: " + "; ".join(problems))
        sys.exit(1)
    print(f"PASS: OpenFOAM reader: lagrangian/{args.cloud} has {expected} points at each of"
          f" {checked} times; VTK series: {len(vtk_times)} files, {args.fibres} polyline(s) each,"
          f" one per written time")


main()
