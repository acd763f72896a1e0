#!/usr/bin/env python3
"""Fibre time series of the shear-box cases (Python standard library only).

As a module:
    coupled_series(case)      the time series written by the fiberCloud function
                              object, postProcessing/<name>/<startTime>/fiber<i>.dat
    standalone_series(csv)    fibers.csv of the standalone runner (fiberfoam run)
    zero_crossings(rows)      times at which end_to_end_x changes sign
Both series are {fibre index: [row, ...]}, each row a dict with at least
time, end_to_end (a 3-tuple, m), length_error, max_bend_angle, substeps.

As a script:
    fiberSeries.py summary CASE     print what the function object wrote
    fiberSeries.py flip CASE        print the fibre time of the first sign change
                                    of end_to_end_x (the flip of the first fibre)
    fiberSeries.py compare CASE1 CASE2 TOLERANCE
                                    largest |e1 - e2| / |e| of the first fibre at
                                    the fibre times both series hold; PASS/FAIL
"""

import csv
import glob
import math
import os
import re
import sys


class SeriesError(Exception):
    pass


def _float(text, where):
    try:
        value = float(text)
    except ValueError:
        raise SeriesError(f"{where}: '{text}' is not a number")
    if not math.isfinite(value):
        raise SeriesError(f"{where}: non-finite value {text}")
    return value


def coupled_files(case, name=None):
    """The fiber<i>.dat files of the (only, or named) fiberCloud function object,
    from the earliest start time folder."""
    base = os.path.join(case, "postProcessing")
    names = [name] if name else sorted(
        n for n in os.listdir(base) if glob.glob(os.path.join(base, n, "*", "fiber*.dat"))
    ) if os.path.isdir(base) else []
    if len(names) != 1:
        raise SeriesError(f"expected the output of one fiberCloud function object in {base},"
                          f" found {names or 'none'}")
    starts = sorted(glob.glob(os.path.join(base, names[0], "*")),
                    key=lambda p: float(os.path.basename(p))
                    if re.match(r"^[-+0-9.eE]+$", os.path.basename(p)) else math.inf)
    files = []
    for start in starts:
        files += sorted(glob.glob(os.path.join(start, "fiber*.dat")))
    if not files:
        raise SeriesError(f"no fiber*.dat in {base}/{names[0]}")
    return names[0], files


def read_dat(path):
    """Rows of one writeFile-style file: '#'-comment header, tab-separated columns."""
    columns = None
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if line.startswith("#"):
                fields = line[1:].split()
                if fields and fields[0] == "Time":
                    columns = fields
                continue
            if not line.strip():
                continue
            if columns is None:
                raise SeriesError(f"{path}:{number}: data before the '# Time ...' header")
            values = line.split()
            if len(values) != len(columns):
                raise SeriesError(f"{path}:{number}: {len(values)} values for "
                                  f"{len(columns)} columns {columns}")
            rows.append({c: _float(v, f"{path}:{number} ({c})")
                         for c, v in zip(columns, values)})
    return rows


def coupled_series(case, name=None):
    fo_name, files = coupled_files(case, name)
    series = {}
    for path in files:
        rows = read_dat(path)
        for r in rows:
            if "fiber" in r:
                fibre = int(r["fiber"])
            else:
                m = re.match(r"fiber(\d+)\.dat$", os.path.basename(path))
                if not m:
                    continue
                fibre = int(m.group(1))
            series.setdefault(fibre, []).append({
                "solver_time": r["Time"],
                "time": r["fiberTime"],
                "end_to_end": (r["endToEnd_x"], r["endToEnd_y"], r["endToEnd_z"]),
                "length_error": r["lengthError"],
                "max_bend_angle": r["maxBendAngle"],
                "substeps": r["substeps"],
            })
    if not series:
        raise SeriesError(f"{files}: no rows")
    for rows in series.values():
        rows.sort(key=lambda r: r["time"])
    return fo_name, series


def standalone_series(path):
    series = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        need = ["time", "fiber", "end_to_end_x", "end_to_end_y", "end_to_end_z",
                "length_error", "max_bend_angle", "substeps"]
        missing = [c for c in need if c not in (reader.fieldnames or [])]
        if missing:
            raise SeriesError(f"{path}: no column(s) {missing} (has {reader.fieldnames})")
        for number, r in enumerate(reader, 2):
            where = f"{path}:{number}"
            series.setdefault(int(r["fiber"]), []).append({
                "time": _float(r["time"], where),
                "end_to_end": tuple(_float(r[f"end_to_end_{c}"], where) for c in "xyz"),
                "length_error": _float(r["length_error"], where),
                "max_bend_angle": _float(r["max_bend_angle"], where),
                "substeps": _float(r["substeps"], where),
            })
    if not series:
        raise SeriesError(f"{path}: no rows")
    return series


def zero_crossings(rows):
    """Times (linear interpolation) at which end_to_end_x changes sign."""
    times = []
    for a, b in zip(rows, rows[1:]):
        xa, xb = a["end_to_end"][0], b["end_to_end"][0]
        if (xa > 0) != (xb > 0) and xa != xb:
            times.append(a["time"] + (b["time"] - a["time"]) * xa / (xa - xb))
    return times


def turned_angle(rows):
    """The angle the end-to-end vector turned about z from the first row, radians,
    unwrapped, per row."""
    out = []
    prev = None
    total = 0.0
    for r in rows:
        ang = math.atan2(r["end_to_end"][1], r["end_to_end"][0])
        if prev is not None:
            d = ang - prev
            d -= 2 * math.pi * round(d / (2 * math.pi))
            total += d
        prev = ang
        out.append(total)
    return out


def summary(case):
    name, series = coupled_series(case)
    for fibre, rows in sorted(series.items()):
        last = rows[-1]
        e = last["end_to_end"]
        length = math.sqrt(sum(c * c for c in e))
        turned = math.degrees(turned_angle(rows)[-1])
        print(f"fibre {fibre} ({name}): {len(rows)} rows, fibre time {rows[0]['time']:g}"
              f" to {last['time']:g} s; end-to-end ({e[0]:.6g} {e[1]:.6g} {e[2]:.6g}) m,"
              f" |end-to-end| {length:.6g} m, turned by {turned:.2f} degrees;"
              f" max length error {max(r['length_error'] for r in rows):.3g},"
              f" max bend angle {max(r['max_bend_angle'] for r in rows):.3g} rad")


def flip(case):
    _, series = coupled_series(case)
    crossings = zero_crossings(series[min(series)])
    if not crossings:
        raise SeriesError(f"{case}: the end-to-end x component never changed sign")
    print(f"{crossings[0]:.9g}")


def compare(case1, case2, tolerance):
    _, s1 = coupled_series(case1)
    _, s2 = coupled_series(case2)
    a, b = s1[min(s1)], s2[min(s2)]
    length = math.sqrt(sum(c * c for c in a[0]["end_to_end"]))
    by_time = {round(r["time"], 6): r for r in a}
    worst, matched = 0.0, 0
    for r in b:
        other = by_time.get(round(r["time"], 6))
        if other is None:
            continue
        matched += 1
        worst = max(worst, math.dist(other["end_to_end"], r["end_to_end"]) / length)
    ok = matched > 0 and worst <= tolerance
    print(f"{'PASS' if ok else 'FAIL'}: {matched} common fibre times from {b[0]['time']:g} to"
          f" {b[-1]['time']:g} s; max |e1 - e2| / |e| = {worst:.3e} (tolerance {tolerance:g})")
    return 0 if ok else 1


def main(argv):
    try:
        if len(argv) == 3 and argv[1] == "summary":
            summary(argv[2])
        elif len(argv) == 3 and argv[1] == "flip":
            flip(argv[2])
        elif len(argv) == 5 and argv[1] == "compare":
            return compare(argv[2], argv[3], float(argv[4]))
        else:
            print(__doc__, file=sys.stderr)
            return 2
    except (SeriesError, OSError) as e:
        print(f"fiberSeries.py: ERROR: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
