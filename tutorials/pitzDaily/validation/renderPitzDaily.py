"""Render the pitzDaily tutorial's flow speed and fibres at the last written time into a PNG.

    xvfb-run -a pvbatch renderPitzDaily.py --case CASE --out FILE.png

Reads CASE with ParaView's OpenFOAM reader (the internal mesh, U) and the fibres' VTK polylines
(CASE/VTK/fibers/fibers.vtp.series, its last file); draws the mesh coloured by |U| and the fibres
as tubes (their diameter exaggerated) over it, seen along z. Exits non-zero with a message when a
part is missing.
"""
import argparse
import json
import os
import sys

from paraview import servermanager
from paraview.simple import (
    ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar, OpenFOAMReader,
    Render, SaveScreenshot, Show, Text, Tube, XMLPolyDataReader,
)


def fail(message):
    print(f"renderPitzDaily.py: ERROR: {message}", file=sys.stderr)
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
    view.ViewSize = [1600, 520]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

    flow = OpenFOAMReader(FileName=foam)
    flow.MeshRegions = ["internalMesh"]
    flow.CellArrays = ["U"]
    flow.UpdatePipeline(max(flow.TimestepValues) if flow.TimestepValues else 0.0)
    flow_display = Show(flow, view)
    ColorBy(flow_display, ("CELLS", "U", "Magnitude"))
    lut = GetColorTransferFunction("U")
    lut.ApplyPreset("Cool to Warm", True)
    flow_display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "|U| (m/s)"
    bar.ComponentTitle = ""
    bar.TitleColor = [0.0, 0.0, 0.0]
    bar.LabelColor = [0.0, 0.0, 0.0]
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Lower Center"

    fibres = XMLPolyDataReader(FileName=[os.path.join(case, "VTK", "fibers", last["name"])])
    data = servermanager.Fetch(fibres)
    if data.GetNumberOfLines() < 1:
        fail(f"{last['name']}: no fibre in the channel")
    tube = Tube(Input=fibres)
    tube.Radius = 2.5e-4
    tube.NumberofSides = 8
    tube_display = Show(tube, view)
    ColorBy(tube_display, None)
    tube_display.DiffuseColor = [0.05, 0.05, 0.05]
    tube_display.AmbientColor = [0.05, 0.05, 0.05]
    # The fibres in front of the mesh's mid-plane
    tube_display.Position = [0.0, 0.0, 0.002]

    title = Text(Text=f"pitzDaily: the speed of the k-epsilon flow and the {data.GetNumberOfLines()}"
                      f" fibres still in the channel at t = {last['time']:g} s")
    title_display = Show(title, view)
    title_display.Color = [0.0, 0.0, 0.0]
    title_display.FontSize = 14
    title_display.WindowLocation = "Upper Center"

    Render(view)
    view.CameraPosition = [0.135, 0.0, 1.0]
    view.CameraFocalPoint = [0.135, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.055
    Render(view)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    SaveScreenshot(args.out, view, ImageResolution=view.ViewSize)
    print(f"wrote {args.out}: flow and {data.GetNumberOfLines()} fibres at t = {last['time']:g} s")


main()
