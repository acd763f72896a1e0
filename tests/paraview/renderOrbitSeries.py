"""Render a fibre's shapes through its flip as a strip of frames, coloured by curvature.

    xvfb-run -a pvbatch renderOrbitSeries.py --case CASE --out FILE.png
                                             [--cloud NAME] [--frames N]
                                             [--title-case NAME]

Like Figure 2 of Andric et al. (2013): the fibre over half an orbit, frames side by
side from left to right. Reads the VTK PolyData series the fiberCloud function
object (or the standalone runner) writes, CASE/VTK/<cloud>/<cloud>.vtp.series,
with tutorials/shearBox/tools/classifyOrbit.py, and picks N frames (default 8):
N - 1 at which the first fibre's end-to-end vector is at evenly spaced angles from
its first to its last angle in the flow-gradient (x-y) plane, and the most bent
frame (largest curvature) in place of the nearest of them. Each frame is centred
on its chord's midpoint, drawn as a tube coloured by the signed curvature k L of
its joints (red one sign, blue the other: a U or C shape is one colour, an S
shape both), and labelled with its time, its end-to-end distance over length r
and its largest |k L|. The fibre diameter is exaggerated for visibility.
Exits non-zero with a message when the series is missing or the fibre turns by
less than 90 degrees.
"""

import argparse
import math
import os
import sys

from paraview.simple import (
    GetActiveViewOrCreate, GetColorTransferFunction, Render, SaveScreenshot, Show,
    Text, TrivialProducer, Tube, a3DText,
)
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData, vtkPolyLine

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tutorials", "shearBox", "tools"))
import classifyOrbit  # noqa: E402


def fail(message):
    print(f"renderOrbitSeries.py: ERROR: {message}", file=sys.stderr)
    sys.exit(1)


def polyline(points, curvature, shift):
    """A vtkPolyData of one polyline moved by shift, point data 'curvature'
    (a joint's k L; each end takes its neighbour joint's)."""
    pts = vtkPoints()
    for p in points:
        pts.InsertNextPoint(p[0] + shift[0], p[1] + shift[1], p[2] + shift[2])
    line = vtkPolyLine()
    line.GetPointIds().SetNumberOfIds(len(points))
    for i in range(len(points)):
        line.GetPointIds().SetId(i, i)
    cells = vtkCellArray()
    cells.InsertNextCell(line)
    k = vtkDoubleArray()
    k.SetName("curvature")
    values = [curvature[0]] + list(curvature) + [curvature[-1]] if curvature else \
        [0.0] * len(points)
    for v in values:
        k.InsertNextValue(v)
    data = vtkPolyData()
    data.SetPoints(pts)
    data.SetLines(cells)
    data.GetPointData().AddArray(k)
    data.GetPointData().SetActiveScalars("curvature")
    return data


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--case", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--cloud", default=None)
    parser.add_argument("--frames", type=int, default=8)
    parser.add_argument("--title-case", default=None,
                        help="case name for the title (default: the --case folder)")
    args = parser.parse_args()
    if args.frames < 2:
        fail(f"--frames {args.frames}: at least 2")

    try:
        path = os.path.join(args.case, "VTK", args.cloud) if args.cloud else args.case
        series = classifyOrbit.read_series(classifyOrbit.find_series(path))
        normal = (0.0, 0.0, 1.0)
        frames = []
        for time, vtp in series:
            points = classifyOrbit.read_polylines(vtp)[0]
            frames.append((time, points, classifyOrbit.shape(points, normal)))
        result = classifyOrbit.classify(series, 0, normal)
    except classifyOrbit.OrbitError as e:
        fail(str(e))

    # The end-to-end angle from the flow direction, unwrapped, in the sense the
    # shear turns the fibre (clockwise in the x-y plane: counted positive); the
    # start is taken modulo 180 degrees (the fibre has no head).
    turned, prev, angles = None, None, []
    for _, _, s in frames:
        if prev is None:
            turned = (-s["angle"]) % math.pi
            if turned > 0.5 * math.pi:
                turned -= math.pi
        else:
            d = s["angle"] - prev
            d -= 2.0 * math.pi * round(d / (2.0 * math.pi))
            turned -= d
        prev = s["angle"]
        angles.append(turned)
    if abs(angles[-1] - angles[0]) < 0.5 * math.pi:
        fail(f"the fibre turned by {math.degrees(angles[-1] - angles[0]):.1f} degrees only")

    targets = [angles[0] + (angles[-1] - angles[0]) * k / (args.frames - 2)
               for k in range(args.frames - 1)]
    chosen = []
    for target in targets:
        # The first frame reaching the target: the fibre rests aligned for long.
        best = min(range(len(frames)), key=lambda i: (abs(angles[i] - target), i))
        if best not in chosen:
            chosen.append(best)
    bent = max(range(len(frames)), key=lambda i: frames[i][2]["K"])
    if bent not in chosen:
        nearest = min(range(len(chosen)), key=lambda j: abs(angles[chosen[j]] - angles[bent]))
        if 0 < nearest < len(chosen) - 1 or len(chosen) < 3:
            chosen[nearest] = bent
        else:
            chosen.append(bent)
        chosen.sort()

    length = frames[0][2]["length"]
    kmax = max(result["K_max"], 1e-3)
    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    width = 260
    view.ViewSize = [width * len(chosen), 460]
    lut = GetColorTransferFunction("curvature")
    lut.ApplyPreset("Cool to Warm", True)
    lut.RescaleTransferFunction(-kmax, kmax)
    try:
        lut.AutomaticRescaleRangeMode = "Never"
    except AttributeError:
        pass

    spacing = 1.25 * length
    for slot, i in enumerate(chosen):
        time, points, s = frames[i]
        mid = [(points[0][c] + points[-1][c]) / 2 for c in range(3)]
        shift = [spacing * slot - mid[0], -mid[1], -mid[2]]
        source = TrivialProducer()
        source.GetClientSideObject().SetOutput(polyline(points, s["curvature"], shift))
        tube = Tube(Input=source)
        tube.Radius = 0.015 * length
        tube.NumberofSides = 16
        display = Show(tube, view)
        display.ColorArrayName = ["POINTS", "curvature"]
        display.LookupTable = lut
        display.MapScalars = 1
        for row, text in enumerate((f"t = {time:.2f} s",
                                    f"r = {s['r']:.3f}",
                                    f"|kL| = {s['K']:.2f}")):
            label = a3DText(Text=text)
            label_display = Show(label, view)
            label_display.DiffuseColor = [0.0, 0.0, 0.0]
            label_display.Scale = [0.075 * length] * 3
            label_display.Position = [spacing * slot - 0.4 * length,
                                      -0.62 * length - 0.12 * length * row, 0.0]
        print(f"frame {slot}: t = {time:g} s, {math.degrees(angles[i]):.1f} degrees from the"
              f" flow direction, r = {s['r']:.4f}, max |k L| = {s['K']:.3f},"
              f" {s['sign_changes']} sign change(s) of the curvature")

    name = os.path.basename(os.path.abspath(args.title_case or args.case))
    title = Text(Text=f"{name}: the fibre through its flip ({result['class']}), x-y plane;"
                      f" colour: signed curvature k L, -{kmax:.2g} (blue) to +{kmax:.2g} (red)")
    title_display = Show(title, view)
    title_display.Color = [0.0, 0.0, 0.0]
    title_display.FontSize = 13
    title_display.WindowLocation = "Upper Center"

    Render(view)    # the first render resets the camera: set it afterwards
    centre = spacing * (len(chosen) - 1) / 2
    view.CameraPosition = [centre, -0.15 * length, 10 * length]
    view.CameraFocalPoint = [centre, -0.15 * length, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    # Half the visible height, so that the width (260 of 460 pixels per frame)
    # holds one frame spacing per frame.
    view.CameraParallelScale = 0.5 * spacing * 460 / width
    Render(view)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    SaveScreenshot(args.out, view, ImageResolution=view.ViewSize)
    print(f"wrote {args.out}: {len(chosen)} frames from t = {frames[chosen[0]][0]:g} s"
          f" to t = {frames[chosen[-1]][0]:g} s; class {result['class']}")


main()
