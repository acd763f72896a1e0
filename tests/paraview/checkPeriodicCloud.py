"""Open a periodic case's fibre cloud with ParaView's OpenFOAM reader at one time.

    xvfb-run -a pvbatch checkPeriodicCloud.py --case CASE --cloud NAME --time T --points N
                                              [--crossed-beyond X]

Checks that at time T the region lagrangian/<cloud> has N points, all inside the bounds
of the internal mesh (the particles sit at the segment centres' images in the mesh), that
the reader offers the point field unwrappedCentre, and with --crossed-beyond that some
unwrapped centre has x > X (the fibres crossed a cyclic patch: their particles are images).
Prints a last line PASS/FAIL; exits non-zero on failure.
"""

import argparse
import glob
import os
import sys

from paraview import servermanager
from paraview.simple import OpenFOAMReader, UpdatePipeline

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foamBlocks import blocks  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--case", required=True)
    parser.add_argument("--cloud", required=True)
    parser.add_argument("--time", type=float, required=True)
    parser.add_argument("--points", type=int, required=True)
    parser.add_argument("--crossed-beyond", type=float, default=None)
    args = parser.parse_args()
    case = os.path.abspath(args.case)
    foam = glob.glob(os.path.join(case, "*.foam"))
    if not foam:
        foam = [os.path.join(case, os.path.basename(case) + ".foam")]
        open(foam[0], "a").close()

    reader = OpenFOAMReader(FileName=foam[0])
    reader.MeshRegions = ["internalMesh", f"lagrangian/{args.cloud}"]
    reader.SkipZeroTime = 0
    reader.Refresh()
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    problems = []
    if not any(abs(t - args.time) <= 1e-9 for t in times):
        problems.append(f"the reader offers no time {args.time:g} (times {times})")
    UpdatePipeline(time=args.time, proxy=reader)
    data = servermanager.Fetch(reader)
    cloud = [d for n, d in blocks(data) if args.cloud in n]
    mesh = [d for n, d in blocks(data) if "internalMesh" in n]
    if not mesh:
        problems.append("no internal mesh")
        bounds = None
    else:
        bounds = mesh[0].GetBounds()
    pts = [d.GetPoint(i) for d in cloud for i in range(d.GetNumberOfPoints())]
    if len(pts) != args.points:
        problems.append(f"{len(pts)} cloud points, expected {args.points}")
    outside = 0
    if bounds:
        tol = 1e-9
        for p in pts:
            if any(p[c] < bounds[2 * c] - tol or p[c] > bounds[2 * c + 1] + tol for c in range(3)):
                outside += 1
        if outside:
            problems.append(f"{outside} cloud points outside the mesh bounds {bounds}")
    largest_x = None
    arrays = [d.GetPointData().GetArray("unwrappedCentre") for d in cloud]
    if not cloud or any(a is None for a in arrays):
        problems.append("no point field unwrappedCentre")
    else:
        largest_x = max(a.GetTuple3(i)[0] for a in arrays for i in range(a.GetNumberOfTuples()))
        if args.crossed_beyond is not None and largest_x <= args.crossed_beyond:
            problems.append(f"largest unwrapped x {largest_x:g} m is not beyond {args.crossed_beyond:g} m")
    print(f"t = {args.time:g}: lagrangian/{args.cloud} {len(pts)} points, {outside} outside the mesh"
          f" bounds {bounds}; largest unwrappedCentre x {largest_x}")
    if problems:
        print("FAIL: " + "; ".join(problems))
        sys.exit(1)
    print(f"PASS: OpenFOAM reader at t = {args.time:g}: lagrangian/{args.cloud} has {len(pts)} points,"
          f" all inside the mesh bounds; unwrappedCentre read, largest x {largest_x:.6g} m")


main()
