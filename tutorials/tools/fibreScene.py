"""The parts the tutorials' ParaView pictures share (run under pvbatch): the fibres' last VTK
file, a white render view, the fibres as tubes, a title, the screenshot. Each function that
cannot find its part stops the script with a message naming it.
"""
import json
import os
import sys

from paraview import servermanager
from paraview.simple import (
    ColorBy, GetActiveViewOrCreate, GetScalarBar, Render, SaveScreenshot, Show, Text, Tube,
    XMLPolyDataReader,
)


def fail(script, message):
    print(f"{script}: ERROR: {message}", file=sys.stderr)
    sys.exit(1)


def last_fibres(script, case):
    """The last entry ({"name", "time"}) of CASE/VTK/fibers/fibers.vtp.series."""
    series = os.path.join(case, "VTK", "fibers", "fibers.vtp.series")
    if not os.path.exists(series):
        fail(script, f"no {series}")
    with open(series) as f:
        entries = json.load(f)["files"]
    if not entries:
        fail(script, f"{series} lists no files")
    return entries[-1]


def white_view(size):
    """The render view, SIZE pixels, white, without orientation axes."""
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    return view


def scalar_bar(lut, view, title):
    """LUT's bar, horizontal and black, under the picture, titled TITLE."""
    bar = GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = [0.0, 0.0, 0.0]
    bar.LabelColor = [0.0, 0.0, 0.0]
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Lower Center"


def show_fibre_tubes(script, view, case, last, radius, position, where):
    """The fibres of LAST as dark tubes of RADIUS, shifted by POSITION; their number (a failure
    naming WHERE when there is none)."""
    fibres = XMLPolyDataReader(FileName=[os.path.join(case, "VTK", "fibers", last["name"])])
    data = servermanager.Fetch(fibres)
    if data.GetNumberOfLines() < 1:
        fail(script, f"{last['name']}: no fibre {where}")
    tube = Tube(Input=fibres)
    tube.Radius = radius
    tube.NumberofSides = 8
    display = Show(tube, view)
    ColorBy(display, None)
    display.DiffuseColor = [0.05, 0.05, 0.05]
    display.AmbientColor = [0.05, 0.05, 0.05]
    display.Position = position
    return data.GetNumberOfLines()


def show_title(view, text):
    title = Show(Text(Text=text), view)
    title.Color = [0.0, 0.0, 0.0]
    title.FontSize = 14
    title.WindowLocation = "Upper Center"


def look_along_z(view, focus, scale):
    """A parallel projection along -z onto FOCUS, half height SCALE."""
    Render(view)
    view.CameraPosition = [focus[0], focus[1], focus[2] + 1.0]
    view.CameraFocalPoint = focus
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = scale
    Render(view)


def save(view, out):
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    SaveScreenshot(out, view, ImageResolution=view.ViewSize)
