"""Render the flocculation tutorial's two runs side by side at their last written time: the
fibres moved whole into the box (RUN/flocs_last.vtp, written by flocMeasure.py) as tubes
coloured by the size of the cluster of touching fibres each is in, the box's edges, seen
obliquely; the frictionless run on the left, the one with friction on the right. The runs are
the runner's output folders or OpenFOAM cases (runs.py).

    xvfb-run -a pvbatch renderFlocs.py --runs LEFT RIGHT --labels "A" "B" --out FILE.png

Exits non-zero with a message when a file is missing.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from runs import Run  # noqa: E402
from fibreScene import fail, save, scalar_bar, white_view  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import (  # noqa: E402
    Box, ColorBy, GetColorTransferFunction, Render, Show, Text, Tube, XMLPolyDataReader,
)

SCRIPT = "renderFlocs.py"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runs", nargs=2, required=True)
    parser.add_argument("--labels", nargs=2, required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    view = white_view([1600, 820])
    lut = GetColorTransferFunction("cluster_size")
    largest, edge = 1, None
    for k, run in enumerate(args.runs):
        path = os.path.join(os.path.abspath(run), "flocs_last.vtp")
        if not os.path.exists(path):
            fail(SCRIPT, f"no {path} (flocMeasure.py writes it)")
        fibres = XMLPolyDataReader(FileName=[path])
        data = servermanager.Fetch(fibres)
        if data.GetNumberOfLines() < 1:
            fail(SCRIPT, f"{path}: no fibres")
        largest = max(largest, data.GetCellData().GetArray("cluster_size").GetRange()[1])
        if edge is None:
            # The box's edge and the fibres' diameter from the run's scene or case (runs.py)
            about = Run(run)
            edge, diameter = about.size[0], about.diameter
        shift = [k * 1.6 * edge, 0.0, 0.0]
        tube = Tube(Input=fibres)
        tube.Radius = 0.6 * diameter   # a little thicker than the fibres, to be seen
        tube.NumberofSides = 8
        display = Show(tube, view)
        ColorBy(display, ("CELLS", "cluster_size"))
        display.LookupTable = lut
        display.Position = shift
        outline = Show(Box(XLength=edge, YLength=edge, ZLength=edge,
                           Center=[edge / 2, edge / 2, edge / 2]), view)
        outline.SetRepresentationType("Outline")
        outline.AmbientColor = outline.DiffuseColor = [0.0, 0.0, 0.0]
        outline.Position = shift
        label = Show(Text(Text=args.labels[k]), view)
        label.Color = [0.0, 0.0, 0.0]
        label.FontSize = 16
        label.WindowLocation = "Any Location"
        label.Position = [0.08 + 0.5 * k, 0.9]
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.UseLogScale = 1 if largest > 10 else 0
    lut.RescaleTransferFunction(1.0, max(2.0, largest))
    display.SetScalarBarVisibility(view, True)
    scalar_bar(lut, view, "fibres in the cluster of touching fibres (gap < 0.01 d)")
    Render(view)
    centre = [1.3 * edge, 0.5 * edge, 0.5 * edge]
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] + 0.8 * edge, centre[1] + 1.6 * edge, centre[2] + 6.0 * edge]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.95 * edge
    Render(view)
    save(view, args.out)
    print(f"wrote {args.out}: largest cluster {largest:g} fibres")


main()
