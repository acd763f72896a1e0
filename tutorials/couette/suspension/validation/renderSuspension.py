"""Render the Couette suspension's fibre force field and fibres at the last written time.

    xvfb-run -a pvbatch renderSuspension.py --case CASE --out FILE.png

Reads CASE with ParaView's OpenFOAM reader (fiberForce, the force of the fibres on the fluid
per volume) and the fibres' VTK polylines (CASE/VTK/fibers/fibers.vtp.series, its last file);
draws the mid-plane z = 1 mm coloured by the force's x component and the fibres as tubes, seen
along z. Exits non-zero with a message when a part is missing.
"""
import argparse
import json
import os
import sys

from paraview import servermanager
from paraview.simple import (
    ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar, OpenFOAMReader,
    Render, SaveScreenshot, Show, Slice, Text, Tube, XMLPolyDataReader,
)


def fail(message):
    print(f"renderSuspension.py: ERROR: {message}", file=sys.stderr)
    sys.exit(1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--case", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    case = os.path.abspath(args.case)
    series = os.path.join(case, "VTK", "fibers", "fibers.vtp.series")
    if not os.path.exists(series):
        fail(f"no {series}")
    with open(series) as f:
        entries = json.load(f)["files"]
    if not entries:
        fail(f"{series} lists no files")
    last = entries[-1]
    foam = os.path.join(case, "case.foam")
    open(foam, "a").close()

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [1400, 760]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

    flow = OpenFOAMReader(FileName=foam)
    flow.MeshRegions = ["internalMesh"]
    flow.CellArrays = ["fiberForce"]
    if not flow.TimestepValues:
        fail("no time folders")
    t_end = max(flow.TimestepValues)
    view.ViewTime = t_end
    flow.UpdatePipeline(t_end)
    if flow.CellData.GetArray("fiberForce") is None:
        fail("no fiberForce at the last time")
    plane = Slice(Input=flow)
    plane.SliceType = "Plane"
    plane.SliceType.Origin = [0.002, 0.001, 0.001]
    plane.SliceType.Normal = [0.0, 0.0, 1.0]
    plane.UpdatePipeline(t_end)
    plane_display = Show(plane, view)
    ColorBy(plane_display, ("CELLS", "fiberForce", "X"))
    lut = GetColorTransferFunction("fiberForce")
    lut.ApplyPreset("Cool to Warm", True)
    lut.VectorMode = "Component"
    lut.VectorComponent = 0
    # Symmetric about zero: the fibres push the fluid both ways
    low, high = plane.CellData["fiberForce"].GetRange(0)
    bound = max(abs(low), abs(high)) or 1.0
    lut.RescaleTransferFunction(-bound, bound)
    plane_display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "fiberForce x (N/m3)"
    bar.ComponentTitle = ""
    bar.TitleColor = [0.0, 0.0, 0.0]
    bar.LabelColor = [0.0, 0.0, 0.0]
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Lower Center"

    fibres = XMLPolyDataReader(FileName=[os.path.join(case, "VTK", "fibers", last["name"])])
    data = servermanager.Fetch(fibres)
    if data.GetNumberOfLines() < 1:
        fail(f"{last['name']}: no fibre")
    tube = Tube(Input=fibres)
    tube.Radius = 1.25e-5
    tube.NumberofSides = 8
    tube_display = Show(tube, view)
    ColorBy(tube_display, None)
    tube_display.DiffuseColor = [0.05, 0.05, 0.05]
    tube_display.Position = [0.0, 0.0, 0.002]

    title = Text(Text=f"Couette suspension: {data.GetNumberOfLines()} fibres and their force on"
                      f" the fluid at z = 1 mm, t = {last['time']:g} s")
    title_display = Show(title, view)
    title_display.Color = [0.0, 0.0, 0.0]
    title_display.FontSize = 14
    title_display.WindowLocation = "Upper Center"

    Render(view)
    view.CameraPosition = [0.002, 0.001, 0.05]
    view.CameraFocalPoint = [0.002, 0.001, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.0013
    Render(view)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    SaveScreenshot(args.out, view, ImageResolution=view.ViewSize)
    print(f"wrote {args.out}: {data.GetNumberOfLines()} fibres at t = {last['time']:g} s")


main()
