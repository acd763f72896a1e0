"""Where a flocculation run's output is, for flocMeasure.py and renderFlocs.py: a standalone
runner's output folder (`fiberfoam run`: scene.toml, fibers.vtp.series, contacts.csv) or an
OpenFOAM case (system/controlDict; the function object's VTK/<cloud>/<cloud>.vtp.series and
its log). Both write the core's polylines; what differs is the box and where the contact
census is:

  - the runner: a Lees-Edwards box [0, L)^3 (its image one box up in y shifted by g Ly t in x);
    the census at every write in contacts.csv (touching pairs, the smallest gap);
  - OpenFOAM (pisoFoam/): the cube [-h, h]^3 of system/shearBoxParameters, cyclic in x and z,
    walls in y (no images across y), moved by +h here into [0, 2h)^3; the census from the
    solver's log (log.<application>): "at the start N segment pairs touch" (in the first step's
    log, counted before it) and, at every write
    time, "contacts: N segment pairs touch, ..., smallest gap G m".

Python standard library only.
"""
import csv
import glob
import json
import math
import os
import re

from capsules import Box


def number(text, key, path):
    """The number of KEY in TEXT: 'key = value' (TOML) or 'key value;' (OpenFOAM)."""
    m = re.search(rf"^\s*{key}(?:\s*=\s*|\s+)([^\s#;]+)", re.sub(r"//.*", "", text), re.M)
    if not m:
        raise SystemExit(f"{path}: no entry '{key}'")
    return float(m.group(1))


class Run:
    """One run: NAME, SHEAR_RATE, SIZE (the box's edges), DIAMETER, ORIGIN (added to every
    point: the box is [0, SIZE)), FRAMES [(time, polyline file)] and CENSUS {time: (touching,
    smallest gap in m or None)}; box(t) the box at time t."""

    def __init__(self, folder):
        self.folder = folder
        self.name = os.path.basename(os.path.normpath(folder))
        self.foam = os.path.isfile(os.path.join(folder, "system", "controlDict"))
        if self.foam:
            self._foam()
        else:
            self._runner()

    def _runner(self):
        path = os.path.join(self.folder, "scene.toml")
        text = open(path).read()
        self.shear_rate = number(text, "shear_rate", path)
        self.size = [float(x) for x in
                     re.search(r"^size\s*=\s*\[([^\]]*)\]", text, re.M).group(1).split(",")]
        self.diameter = number(text, "diameter", path)
        self.origin = [0.0, 0.0, 0.0]
        self.frames = self._series(os.path.join(self.folder, "fibers.vtp.series"))
        with open(os.path.join(self.folder, "contacts.csv")) as f:
            self.census = {round(float(r["time"]), 9): (int(r["touching"]), float(r["min_gap"]))
                           for r in csv.DictReader(f)}

    def _foam(self):
        system = os.path.join(self.folder, "system")
        path = os.path.join(system, "shearBoxParameters")
        text = open(path).read()
        self.shear_rate = number(text, "shearRate", path)
        half = number(text, "halfHeight", path)
        self.size = [2 * half] * 3
        self.origin = [half] * 3
        path = os.path.join(system, "fiberCloud")
        self.diameter = number(open(path).read(), "diameter", path)
        series = glob.glob(os.path.join(self.folder, "VTK", "*", "*.vtp.series"))
        if len(series) != 1:
            raise SystemExit(f"{self.folder}: expected one VTK/<cloud>/<cloud>.vtp.series, "
                             f"found {len(series)}")
        self.frames = self._series(series[0])
        control = open(os.path.join(system, "controlDict")).read()
        app = re.search(r"^application\s+(\w+)\s*;", control, re.M).group(1)
        self.census = {}
        # The pairs at the start are counted in the first step, after its "Time =" line
        start = re.search(r"^startTime\s+(\S+)\s*;", control, re.M)
        time = before = float(start.group(1)) if start else 0.0
        for line in open(os.path.join(self.folder, f"log.{app}")):
            m = re.match(r"Time = (\S+)$", line)
            if m:
                before, time = time, float(m.group(1))
                continue
            m = re.search(r": at the start (\d+) segment pairs touch", line)
            if m:
                self.census[round(before, 9)] = (int(m.group(1)), None)
                continue
            m = re.search(r": contacts: (\d+) segment pairs touch, \d+ overlap, smallest gap "
                          r"(\S+ m|\(no pair within a diameter\))", line)
            if m:
                gap = m.group(2)
                self.census[round(time, 9)] = (
                    int(m.group(1)), float(gap[:-2]) if gap.endswith(" m") else math.inf)

    @staticmethod
    def _series(path):
        with open(path) as f:
            files = json.load(f)["files"]
        return [(e["time"], os.path.join(os.path.dirname(path), e["name"])) for e in files]

    def box(self, t):
        if self.foam:
            return Box(self.size, bounded_y=True)
        return Box(self.size, self.shear_rate * self.size[1] * t)
