#!/usr/bin/env python3
"""Reading the coupled benchmarks' runs (tools/bench-sampling.sh, tools/bench-parcels.sh).

    bench_coupled.py fibre-run CASE LOG SOLVER RANKS FIBRES REP WALL
        one JSON line: the function object's cost split (its "cost per
        segment-step" line; a field it does not print is null), the segment
        counts at the start and at the end, the profiler's execute() + write()
        per segment-step (the first step included, the last not profiled)
    bench_coupled.py parcel-run CASE LOG RANKS PARCELS REP WALL
        one JSON line: the profiler's cloud::solve time per parcel-step; exit 1
        when parcels were lost during the timed steps
    bench_coupled.py summary RESULTS
        the table of the medians over the repetitions (min..max) and the ratios
    bench_coupled.py positions FILE N SEED HALF
        N random points in the cube [-HALF, HALF]^3 as an OpenFOAM vectorField

A profile is the last <time>/uniform/profiling of the case (of every
processor*/ in a decomposed case); a decomposed run's time is its slowest
processor's. Only the Python standard library is used.
"""

import json
import pathlib
import random
import re
import statistics
import sys

NUMBER = r"([-+0-9.eE]+|nan|inf)"


def fail(message):
    print(f"bench_coupled.py: ERROR: {message}", file=sys.stderr)
    sys.exit(1)


def last_profiles(case):
    """The last profiling file of the case, one per processor when decomposed."""
    case = pathlib.Path(case)
    roots = sorted(case.glob("processor[0-9]*")) or [case]
    profiles = []
    for root in roots:
        found = [p for p in root.glob("*/uniform/profiling") if is_time(p.parent.parent.name)]
        if not found:
            fail(f"no <time>/uniform/profiling in {root} (profiling off, or the run wrote no time)")
        profiles.append(max(found, key=lambda p: float(p.parent.parent.name)))
    return profiles


def is_time(name):
    try:
        float(name)
        return True
    except ValueError:
        return False


def profile_total(case, description):
    """(calls, seconds) of the profiler's entries named description: summed over
    the entries of one processor, the largest over processors."""
    pattern = re.compile(
        r'description\s+"' + re.escape(description) + r'";\s*calls\s+(\d+);\s*totalTime\s+'
        + NUMBER + ";"
    )
    best = (0, 0.0)
    for profile in last_profiles(case):
        calls, seconds = 0, 0.0
        for m in pattern.finditer(profile.read_text()):
            calls += int(m.group(1))
            seconds += float(m.group(2))
        if seconds >= best[1]:
            best = (calls, seconds)
    return best


def cost_fields(log):
    """The fields of the function object's last cost line (us per segment-step),
    None for a field the line does not have."""
    lines = re.findall(r"fiberCloud \S+: first sampling.*cost per segment-step.*", log)
    if not lines:
        return None
    line = lines[-1]

    def field(regex):
        m = re.search(regex + NUMBER, line)
        return float(m.group(1)) if m else None

    f = {
        "sampling_total": field(r"\): sampling "),
        "location": field(r"\(location "),
        "interpolation": field(r", interpolation "),
        "structures": field(r"flow structures "),
        "exchange": field(r"combination over processors "),
        "core": field(r"core step "),
        "output": field(r"output[^0-9]*"),
        "series": field(r"\(time series "),
        "cloud": field(r", cloud "),
        "bookkeeping": field(r"bookkeeping [^)]*\) "),
    }
    m = re.search(r"over (\d+) segment-steps", line)
    f["sampled"] = int(m.group(1)) if m else None
    m = re.search(r"\((\d+) steps after the first\)", line)
    f["steps"] = int(m.group(1)) if m else None
    # Sampling without the exchange
    if f["sampling_total"] is not None:
        f["sampling"] = f["sampling_total"] - (f["exchange"] or 0.0)
    else:
        parts = [f[k] for k in ("location", "interpolation", "structures")]
        f["sampling"] = sum(parts) if all(p is not None for p in parts) else None
    return f


def fibre_run(case, log_path, solver, ranks, fibres, rep, wall):
    log = pathlib.Path(log_path).read_text(errors="replace")
    costs = cost_fields(log)
    if costs is None:
        fail(f"{log_path}: no 'fiberCloud ...: cost per segment-step' line (did the run end?)")
    m = re.search(r"placed \d+ fibres \((\d+) segments\)", log)
    placed = int(m.group(1)) if m else None
    after = [int(x) for x in re.findall(r"fiberCloud \S+: \d+ fibres, (\d+) segments", log)]
    # The profiler's execute() and write(): the whole fibre part, whatever the cost line
    # prints; its profile is written before the last step's execute()
    calls, execute = profile_total(case, "functionObject::fibers::execute")
    _, write = profile_total(case, "functionObject::fibers::write")
    profiled_steps = sum(([placed] + after)[:calls]) if placed else 0
    record = {
        "kind": "fibres",
        "solver": solver,
        "ranks": int(ranks),
        "fibres": int(fibres),
        "rep": int(rep),
        "wall": float(wall),
        "segments": placed,
        "segments_end": after[-1] if after else None,
        "steps": len(after),
        "profiled": 1e6 * (execute + write) / profiled_steps if profiled_steps else None,
    }
    record.update(costs)
    print(json.dumps(record))


def parcel_run(case, log_path, ranks, parcels, rep, wall):
    log = pathlib.Path(log_path).read_text(errors="replace")
    counts = [int(x) for x in re.findall(r"Current number of parcels\s*=\s*(\d+)", log)]
    if not counts:
        fail(f"{log_path}: no 'Current number of parcels' (did the cloud evolve?)")
    if min(counts) != int(parcels):
        fail(
            f"{log_path}: {min(counts)} of {parcels} parcels left during the timed steps;"
            " they must stay in the mesh"
        )
    calls, seconds = profile_total(case, "cloud::solve")
    if calls != len(counts):
        fail(f"{case}: {calls} profiled cloud::solve calls, {len(counts)} steps in the log")
    print(
        json.dumps(
            {
                "kind": "parcels",
                "solver": "icoUncoupledKinematicParcelFoam",
                "ranks": int(ranks),
                "parcels": int(parcels),
                "rep": int(rep),
                "wall": float(wall),
                "steps": calls,
                "evolve": 1e6 * seconds / sum(counts),
            }
        )
    )


def spread(values):
    """('median (min..max)', median, min) of the values that are known; 'n/a' when none is."""
    known = [v for v in values if v is not None]
    if not known:
        return "n/a", None, None
    med, low = statistics.median(known), min(known)
    if len(known) == 1:
        return f"{med:.3g}", med, low
    return f"{med:.3g} ({low:.3g}..{max(known):.3g})", med, low


def ratio(a, b):
    return f"{a / b:.2f}" if a is not None and b else "n/a"


def derived(r):
    """A fibre run's coupled cost (sampling + exchange + output) and fibre part (+ core
    step), None when a term is missing (the exchange is 0 when not printed: serial)."""
    if r.get("sampling") is None or r.get("output") is None:
        return None, None
    coupled = r["sampling"] + (r.get("exchange") or 0.0) + r["output"]
    part = coupled + r["core"] if r.get("core") is not None else None
    return coupled, part


def summary(results):
    runs = [json.loads(line) for line in pathlib.Path(results).read_text().splitlines() if line]
    parcels = {}
    for r in runs:
        if r["kind"] == "parcels":
            parcels.setdefault((r["ranks"], r["parcels"]), []).append(r)
    groups = {}
    for r in runs:
        if r["kind"] == "fibres":
            groups.setdefault((r["solver"], r["fibres"], r["ranks"]), []).append(r)

    print(
        "us per segment-step (fibres) and per parcel-step (parcels): median (min..max) over"
        " the repetitions\n"
        "sampling = location + interpolation + flow structures; exchange = combination over"
        " processors;\n"
        "output = time series and cloud, one write at the end of each run, spread over its"
        " steps;\n"
        "fibre part = sampling + exchange + output + core step;\n"
        "parcels = cloud::solve of icoUncoupledKinematicParcelFoam with as many parcels as"
        " segments, same ranks;\n"
        "ratio = (sampling + exchange + output) / parcels, goal <= 1 (s+e: without the"
        " output);\n"
        "2/1 = fibre part on 2 ranks / serial, goal <= 0.6 (prof: the profiler's execute() +"
        " write() per segment-step,\n"
        "  2 ranks / serial, the first step included: independent of how the cost line"
        " normalises);\n"
        "each ratio: of the medians / of the minima (the least disturbed runs)\n"
    )
    header = (
        "solver", "fibres", "ranks", "sampling", "exchange", "output", "core step",
        "fibre part", "parcels", "ratio", "s+e/parcels", "2/1", "2/1 prof",
    )
    rows = []
    part_of = {}
    for key in sorted(groups):
        rs = groups[key]
        solver, fibres, ranks = key
        cells = [spread([r.get(k) for r in rs])[0] for k in ("sampling", "exchange", "output", "core")]
        coupled = [derived(r)[0] for r in rs]
        no_output = [
            r["sampling"] + (r.get("exchange") or 0.0) if r.get("sampling") is not None else None
            for r in rs
        ]
        text, part_med, part_min = spread([derived(r)[1] for r in rs])
        _, prof_med, prof_min = spread([r.get("profiled") for r in rs])
        part_of[key] = (part_med, part_min, prof_med, prof_min)
        cells.append(text)
        ptext, p_med, p_min = spread([p["evolve"] for p in parcels.get((ranks, rs[0].get("segments")), [])])
        cells.append(ptext)
        _, c_med, c_min = spread(coupled)
        _, n_med, n_min = spread(no_output)
        cells.append(f"{ratio(c_med, p_med)} / {ratio(c_min, p_min)}")
        cells.append(f"{ratio(n_med, p_med)} / {ratio(n_min, p_min)}")
        if ranks == 1:
            cells += ["", ""]
        else:
            s_med, s_min, sp_med, sp_min = part_of.get((solver, fibres, 1), (None,) * 4)
            cells.append(f"{ratio(part_med, s_med)} / {ratio(part_min, s_min)}")
            cells.append(f"{ratio(prof_med, sp_med)} / {ratio(prof_min, sp_min)}")
        rows.append((solver, str(fibres), str(ranks), *cells))
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
    for row in (header, *rows):
        print("  ".join(str(c).ljust(w) for c, w in zip(row, widths)).rstrip())

    print("\nper run (medians): segments placed and left at the end, the segment-steps of the cost")
    print("line (after the first step), output per segment and write (us), whole run (wall s):")
    for (solver, fibres, ranks), rs in sorted(groups.items()):
        def med(f):
            known = [f(r) for r in rs if f(r) is not None]
            return statistics.median(known) if known else None
        def show(value, form="g"):
            return "n/a" if value is None else format(value, form)

        out = med(lambda r: r["output"] * r["steps"] if r.get("output") is not None else None)
        print(
            f"  {solver} {fibres} fibres, {ranks} rank(s): {show(rs[0].get('segments'))} and"
            f" {show(med(lambda r: r.get('segments_end')))} segments;"
            f" {show(med(lambda r: r.get('sampled')))}; {show(out, '.3g')};"
            f" {med(lambda r: r['wall']):.1f}"
        )
    for (ranks, n), ps in sorted(parcels.items()):
        wall = statistics.median([p["wall"] for p in ps])
        print(f"  icoUncoupledKinematicParcelFoam {n} parcels, {ranks} rank(s): {wall:.1f}")


def positions(path, n, seed, half):
    rng = random.Random(int(seed))
    h = float(half)
    with open(path, "w") as f:
        f.write(
            "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class vectorField;\n"
            "    object kinematicCloudPositions;\n}\n\n"
        )
        f.write(f"{int(n)}\n(\n")
        for _ in range(int(n)):
            f.write("({:.9g} {:.9g} {:.9g})\n".format(*(rng.uniform(-h, h) for _ in range(3))))
        f.write(")\n")


def main(argv):
    commands = {
        "fibre-run": (fibre_run, 7),
        "parcel-run": (parcel_run, 6),
        "summary": (summary, 1),
        "positions": (positions, 4),
    }
    if len(argv) < 2 or argv[1] not in commands or len(argv) - 2 != commands[argv[1]][1]:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    function, _ = commands[argv[1]]
    function(*argv[2:])


if __name__ == "__main__":
    main(sys.argv)
