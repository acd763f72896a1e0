#!/usr/bin/env python3
"""The simple shear U = (shearRate*y, 0, 0) of the shear-box cases.

    shearField.py write CASE
        Replace the internalField of CASE/0/U by the linear profile at the cell
        centres (CASE/0/C, from `postProcess -func writeCellCentres -time 0`).
    shearField.py check CASE [--tolerance REL]
        For every time directory of CASE, print the largest deviation of U from the
        analytic profile, relative to the wall speed shearRate*halfHeight; exit 1
        when any exceeds REL (default 1e-8).

shearRate and halfHeight are read from CASE/system/shearBoxParameters.
Only the Python standard library is used.
"""

import math
import os
import re
import sys


def fail(message):
    print(f"shearField.py: ERROR: {message}", file=sys.stderr)
    sys.exit(2)


def read_parameter(case, name):
    path = os.path.join(case, "system", "shearBoxParameters")
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        fail(f"cannot read {path}: {e}")
    text = re.sub(r"//.*", "", text)
    m = re.search(r"^\s*" + re.escape(name) + r"\s+([^;\s]+)\s*;", text, re.M)
    if not m:
        fail(f"{path}: no entry '{name}'")
    try:
        value = float(m.group(1))
    except ValueError:
        fail(f"{path}: entry '{name}' is '{m.group(1)}', not a number")
    if not math.isfinite(value):
        fail(f"{path}: entry '{name}' is {value}, not finite")
    return value


def read_internal_field(path, n_components):
    """The internalField of an ASCII OpenFOAM field file, as a list of tuples."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        fail(f"cannot read {path}: {e}")
    i = text.find("internalField")
    if i < 0:
        fail(f"{path}: no internalField (is writeFormat ascii?)")
    rest = text[i + len("internalField"):]
    m = re.match(r"\s*uniform\s+", rest)
    if m:
        value = rest[m.end():rest.index(";")].strip().strip("()").split()
        return "uniform", [tuple(float(v) for v in value)]
    m = re.match(r"\s*nonuniform\s+List<\w+>\s*(\d+)\s*\(", rest)
    if not m:
        fail(f"{path}: cannot parse the internalField (binary or compressed?)")
    n = int(m.group(1))
    body = rest[m.end():]
    if n_components == 1:
        numbers = body.split(None, n)[:n]
        values = [(float(v),) for v in numbers]
    else:
        values = []
        for vm in re.finditer(r"\(([^()]*)\)", body):
            values.append(tuple(float(v) for v in vm.group(1).split()))
            if len(values) == n:
                break
    if len(values) != n:
        fail(f"{path}: expected {n} values, read {len(values)}")
    return "nonuniform", values


def cell_centres(case):
    kind, centres = read_internal_field(os.path.join(case, "0", "C"), 3)
    if kind != "nonuniform":
        fail(f"{case}/0/C: expected a nonuniform list of cell centres")
    return centres


def write(case):
    rate = read_parameter(case, "shearRate")
    centres = cell_centres(case)
    path = os.path.join(case, "0", "U")
    with open(path) as f:
        text = f.read()
    pattern = re.compile(r"^internalField\s+uniform\s+\([^)]*\)\s*;", re.M)
    if not pattern.search(text):
        fail(f"{path}: no 'internalField uniform (...);' line to replace")
    lines = [f"internalField   nonuniform List<vector>\n{len(centres)}\n("]
    lines += [f"({rate * c[1]!r} 0 0)" for c in centres]
    lines.append(")\n;")
    text = pattern.sub(lambda _m: "\n".join(lines), text, count=1)
    with open(path, "w") as f:
        f.write(text)
    ys = [c[1] for c in centres]
    print(f"0/U: simple shear U = ({rate:g}*y, 0, 0) at {len(centres)} cell centres, "
          f"Ux from {rate * min(ys):.6g} to {rate * max(ys):.6g} m/s")


def time_directories(case):
    times = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(case, name, "U")):
            times.append((t, name))
    return [name for _, name in sorted(times)]


def check(case, tolerance):
    rate = read_parameter(case, "shearRate")
    half_height = read_parameter(case, "halfHeight")
    wall_speed = rate * half_height
    centres = cell_centres(case)
    worst = 0.0
    worst_time = None
    times = time_directories(case)
    if not times:
        fail(f"{case}: no time directory with a field U")
    for name in times:
        kind, values = read_internal_field(os.path.join(case, name, "U"), 3)
        if kind == "uniform":
            values = values * len(centres)
        if len(values) != len(centres):
            fail(f"{case}/{name}/U: {len(values)} values for {len(centres)} cells")
        dev = 0.0
        for u, c in zip(values, centres):
            for component, exact in zip(u, (rate * c[1], 0.0, 0.0)):
                if not math.isfinite(component):
                    fail(f"{case}/{name}/U: non-finite value {component}")
                dev = max(dev, abs(component - exact))
        if dev >= worst:
            worst, worst_time = dev, name
    rel = worst / wall_speed
    verdict = "PASS" if rel <= tolerance else "FAIL"
    print(f"{verdict}: shear kept in {len(times)} time directories of {case}: "
          f"max |U - (gamma_dot y, 0, 0)| = {worst:.3e} m/s = {rel:.3e} of the wall speed "
          f"{wall_speed:g} m/s (at t = {worst_time}; tolerance {tolerance:g})")
    return 0 if verdict == "PASS" else 1


def main(argv):
    if len(argv) < 3 or argv[1] not in ("write", "check"):
        print(__doc__, file=sys.stderr)
        return 2
    case = argv[2]
    if argv[1] == "write":
        write(case)
        return 0
    tolerance = 1e-8
    if len(argv) == 5 and argv[3] == "--tolerance":
        tolerance = float(argv[4])
    elif len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    return check(case, tolerance)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
