"""Render the Couette suspension's fibre force field and fibres at the last written time.

    xvfb-run -a pvbatch renderSuspension.py --case CASE --out FILE.png

Reads CASE with ParaView's OpenFOAM reader (fiberForce, the force of the fibres on the fluid
per volume) and the fibres' VTK polylines (CASE/VTK/fibers/fibers.vtp.series, its last file);
draws the mid-plane z = 1 mm coloured by the force's x component and the fibres as tubes, seen
along z. Exits non-zero with a message when a part is missing.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tools"))
from fibreScene import (  # noqa: E402
    fail, last_fibres, look_along_z, save, scalar_bar, show_fibre_tubes, show_title,
    white_view,
)
from paraview.simple import (  # noqa: E402
    ColorBy, GetColorTransferFunction, OpenFOAMReader, Show, Slice,
)

SCRIPT = "renderSuspension.py"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--case", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    case = os.path.abspath(args.case)
    last = last_fibres(SCRIPT, case)
    foam = os.path.join(case, "case.foam")
    open(foam, "a").close()
    view = white_view([1400, 760])

    flow = OpenFOAMReader(FileName=foam)
    flow.MeshRegions = ["internalMesh"]
    flow.CellArrays = ["fiberForce"]
    if not flow.TimestepValues:
        fail(SCRIPT, "no time folders")
    t_end = max(flow.TimestepValues)
    view.ViewTime = t_end
    flow.UpdatePipeline(t_end)
    if flow.CellData.GetArray("fiberForce") is None:
        fail(SCRIPT, "no fiberForce at the last time")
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
    scalar_bar(lut, view, "fiberForce x (N/m3)")

    n = show_fibre_tubes(SCRIPT, view, case, last, 1.25e-5, [0.0, 0.0, 0.002], "in the cell")
    show_title(view, f"Couette suspension: {n} fibres and their force on the fluid at z = 1 mm,"
                     f" t = {last['time']:g} s")
    look_along_z(view, [0.002, 0.001, 0.0], 0.0013)
    save(view, args.out)
    print(f"wrote {args.out}: {n} fibres at t = {last['time']:g} s")


main()
