"""Render the pitzDaily tutorial's flow speed and fibres at the last written time into a PNG.

    xvfb-run -a pvbatch renderPitzDaily.py --case CASE --out FILE.png

Reads CASE with ParaView's OpenFOAM reader (the internal mesh, U) and the fibres' VTK polylines
(CASE/VTK/fibers/fibers.vtp.series, its last file); draws the mesh coloured by |U| and the fibres
as tubes (their diameter exaggerated) over it, seen along z. Exits non-zero with a message when a
part is missing.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from fibreScene import (  # noqa: E402
    last_fibres, look_along_z, save, scalar_bar, show_fibre_tubes, show_title, white_view,
)
from paraview.simple import (  # noqa: E402
    ColorBy, GetColorTransferFunction, OpenFOAMReader, Show,
)

SCRIPT = "renderPitzDaily.py"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--case", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    case = os.path.abspath(args.case)
    last = last_fibres(SCRIPT, case)
    foam = os.path.join(case, "case.foam")
    open(foam, "a").close()
    view = white_view([1600, 520])

    flow = OpenFOAMReader(FileName=foam)
    flow.MeshRegions = ["internalMesh"]
    flow.CellArrays = ["U"]
    flow.UpdatePipeline(max(flow.TimestepValues) if flow.TimestepValues else 0.0)
    flow_display = Show(flow, view)
    ColorBy(flow_display, ("CELLS", "U", "Magnitude"))
    lut = GetColorTransferFunction("U")
    lut.ApplyPreset("Cool to Warm", True)
    flow_display.SetScalarBarVisibility(view, True)
    scalar_bar(lut, view, "|U| (m/s)")

    # The fibres in front of the mesh's mid-plane
    n = show_fibre_tubes(SCRIPT, view, case, last, 2.5e-4, [0.0, 0.0, 0.002], "in the channel")
    show_title(view, f"pitzDaily: the speed of the k-epsilon flow and the {n}"
                     f" fibres still in the channel at t = {last['time']:g} s")
    look_along_z(view, [0.135, 0.0, 0.0], 0.055)
    save(view, args.out)
    print(f"wrote {args.out}: flow and {n} fibres at t = {last['time']:g} s")


main()
