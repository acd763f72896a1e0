"""Render the fibre shapes of a shear-box case over half an orbit into a PNG.

    xvfb-run -a pvbatch renderFibres.py --case CASE --out FILE.png
                                        [--cloud NAME] [--frames N]

Reads the VTK PolyData series the fiberCloud function object writes,
CASE/VTK/<cloud>/<cloud>.vtp.series (one polyline per fibre), picks N frames
(default 7) at which the first fibre's end-to-end vector is at 0, 30, 60, ...
180 degrees from the flow direction (x) in the flow-gradient (x-y) plane, and
draws them side by side from left to right like a time series of photographs,
each labelled with its time. The fibre diameter is exaggerated for visibility.
Exits non-zero with a message when the series is missing or the fibre turns by
less than 90 degrees (the frames span the angles the fibre passes through).
"""

import argparse
import json
import math
import os
import sys

from paraview import servermanager
from paraview.simple import (
    GetActiveViewOrCreate, Render, SaveScreenshot, Show, Transform,
    Text, Tube, XMLPolyDataReader, a3DText,
)


def fail(message):
    print(f"renderFibres.py: ERROR: {message}", file=sys.stderr)
    sys.exit(1)


def read_series(case, cloud):
    vtk_dir = os.path.join(case, "VTK")
    if cloud is None:
        names = sorted(os.listdir(vtk_dir)) if os.path.isdir(vtk_dir) else []
        names = [n for n in names if os.path.isdir(os.path.join(vtk_dir, n))]
        if len(names) != 1:
            fail(f"expected one cloud folder in {vtk_dir}, found {names}; use --cloud")
        cloud = names[0]
    directory = os.path.join(vtk_dir, cloud)
    series = [f for f in os.listdir(directory) if f.endswith(".vtp.series")] \
        if os.path.isdir(directory) else []
    if len(series) != 1:
        fail(f"expected one .vtp.series file in {directory}, found {series}")
    with open(os.path.join(directory, series[0])) as f:
        entries = json.load(f)["files"]
    if not entries:
        fail(f"{series[0]} lists no files")
    return [(float(e["time"]), os.path.join(directory, e["name"])) for e in entries]


def first_fibre_points(source):
    data = servermanager.Fetch(source)
    if data.GetNumberOfLines() < 1:
        fail(f"{source.FileName[0]}: no polyline")
    ids = data.GetLines().GetData()
    n = int(ids.GetValue(0))
    first = data.GetPoint(int(ids.GetValue(1)))
    last = data.GetPoint(int(ids.GetValue(n)))
    return first, last


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--case", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--cloud", default=None)
    parser.add_argument("--frames", type=int, default=7)
    parser.add_argument("--title-case", default=None,
                        help="case name for the title (default: the --case folder)")
    args = parser.parse_args()

    series = read_series(args.case, args.cloud)

    # The angle of the first fibre from the flow direction at every write time,
    # counted in its sense of rotation (clockwise in the x-y plane for this shear),
    # unwrapped; the start is taken modulo 180 degrees (the fibre has no head).
    angles = []
    previous = None
    turn = 0.0
    for time, path in series:
        reader = XMLPolyDataReader(FileName=[path])
        (x0, y0, _), (x1, y1, _) = first_fibre_points(reader)
        angle = -math.atan2(y1 - y0, x1 - x0)
        if previous is None:
            turn = angle % math.pi
            if turn > 0.5 * math.pi:
                turn -= math.pi
        else:
            step = angle - previous
            step -= 2.0 * math.pi * round(step / (2.0 * math.pi))
            turn += step
        previous = angle
        angles.append((time, turn, path, reader))
    first = angles[0][1]
    reached = max(a for _, a, _, _ in angles)
    if reached - first < 0.5 * math.pi:
        fail(f"the fibre turned from {math.degrees(first):.1f} to"
             f" {math.degrees(reached):.1f} degrees only")
    lo, hi = max(0.0, first), min(math.pi, reached)
    if hi - lo < math.pi:
        print(f"renderFibres.py: the fibre is at {math.degrees(first):.1f} degrees from the"
              f" flow direction at first and turns to {math.degrees(reached):.1f} degrees;"
              " the frames span that", file=sys.stderr)

    chosen = []
    for k in range(args.frames):
        target = lo + (hi - lo) * k / (args.frames - 1)
        best = min(angles, key=lambda a: abs(a[1] - target))
        # Only the first frame reaching the target: the fibre rests aligned for long.
        for a in angles:
            if abs(a[1] - target) <= abs(best[1] - target) + 1e-12:
                best = a
                break
        if not chosen or best[2] != chosen[-1][2]:
            chosen.append(best)

    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.ViewSize = [300 * len(chosen), 480]

    length = None
    for i, (time, turned, path, reader) in enumerate(chosen):
        bounds = servermanager.Fetch(reader).GetBounds()
        if length is None:
            length = max(bounds[1] - bounds[0], bounds[3] - bounds[2])
        centre = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                  (bounds[4] + bounds[5]) / 2]
        shift = Transform(Input=reader)
        shift.Transform.Translate = [1.3 * length * i - centre[0], -centre[1], -centre[2]]
        tube = Tube(Input=shift)
        tube.Radius = 0.015 * length
        tube.NumberofSides = 16
        display = Show(tube, view)
        display.DiffuseColor = [0.1, 0.25, 0.6]
        display.AmbientColor = [0.1, 0.25, 0.6]
        label = a3DText(Text=f"t = {time:.2f} s")
        label_display = Show(label, view)
        label_display.DiffuseColor = [0.0, 0.0, 0.0]
        label_display.Scale = [0.1 * length] * 3
        label_display.Position = [1.3 * length * i - 0.35 * length, -0.7 * length, 0.0]
        print(f"frame {i}: t = {time:g} s, {math.degrees(turned):.1f} degrees from the flow"
              f" direction ({path})")

    title = Text(Text=f"{os.path.basename(os.path.abspath(args.title_case or args.case))}:"
                      " the fibre over half an orbit, x-y plane (flow along +x above"
                      " the centre, -x below)")
    title_display = Show(title, view)
    title_display.Color = [0.0, 0.0, 0.0]
    title_display.FontSize = 14
    title_display.WindowLocation = "Upper Center"

    Render(view)    # the first render resets the camera: set it afterwards
    view.CameraPosition = [1.3 * length * (len(chosen) - 1) / 2, -0.1 * length, 10 * length]
    view.CameraFocalPoint = [1.3 * length * (len(chosen) - 1) / 2, -0.1 * length, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    # Half the visible height; the width (aspect 300/480 per frame) then holds
    # 1.3 fibre lengths per frame.
    view.CameraParallelScale = 1.1 * length
    Render(view)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    SaveScreenshot(args.out, view, ImageResolution=view.ViewSize)
    print(f"wrote {args.out}: {len(chosen)} frames from t = {chosen[0][0]:g} s"
          f" to t = {chosen[-1][0]:g} s")


main()
