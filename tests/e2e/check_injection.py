#!/usr/bin/env python3
"""Checks of the fibres injected over time (tests/e2e/test_injection*.sh).

    check_injection.py counts CASE SPEC...
        SPEC = NAME:rate:R:START:DURATION or NAME:number:N:START:DURATION. From
        postProcessing/fibers/*/injected.dat: at every time a fibre was injected and at
        every write time, each injector's count so far must be the floor of what its
        rate gives (rate (t - start), number (t - start)/duration, within its window)
        and differ from it by less than one fibre; so must the count over every window
        between two such times. The fibres are numbered on from the dictionary's, one
        per row, in order. Prints "<rows> <largest |count - rate x window|>".
    check_injection.py same A B
        the same fibres injected in A and B (injected.dat byte for byte, joined over
        the start times), the same fibres escaped (time, fibre, name, patch, segment;
        position within 1e-12 m; in any order within a time), and the time series
        (fibers.dat) at the same times with centres within 1e-12 m. Prints
        "<injected> <escaped> <series rows> <largest centre difference>".
    check_injection.py budget CASE TIME PLACED
        the end-of-run budget line of CASE/log.icoFoam ("closes") against the files:
        injected = the rows of injected.dat, escaped per patch = the rows of escaped.dat,
        in the domain = the fibres of the cloud written at TIME (every processor's
        folder, or the case's), PLACED the dictionary's fibres. Prints the budget.
    check_injection.py uniform CASE NY NZ GRADING H W
        the points drawn on the inlet (x = 0; NY x NZ faces, graded in y by GRADING
        (last/first cell), H x W): Kolmogorov-Smirnov of y/H and z/W against the
        uniform distribution (the area-weighted coordinate), each below the 0.1 %
        critical value 1.949/sqrt(n), and chi-square of the counts per face against n
        times the face's share of the area below the 0.1 % critical value of NY NZ - 1
        degrees of freedom. Prints "<n> <D_y> <D_z> <chi2> <critical>".
"""
import math
import pathlib
import re
import struct
import sys


def rows(case, name):
    """Every start time's postProcessing/fibers/<t>/<name>.dat, joined in time order."""
    out = []
    folders = sorted(pathlib.Path(case, "postProcessing", "fibers").iterdir(),
                     key=lambda p: float(p.name))
    for d in folders:
        f = d / f"{name}.dat"
        if f.is_file():
            out += [l for l in f.read_text().splitlines() if l.strip() and not l.startswith("#")]
    return out


def text(case, name):
    """The file of the first start time, the others' rows appended (a restart's)."""
    folders = sorted(pathlib.Path(case, "postProcessing", "fibers").iterdir(),
                     key=lambda p: float(p.name))
    parts = []
    for i, d in enumerate(folders):
        f = d / f"{name}.dat"
        if f.is_file():
            lines = f.read_text().splitlines(keepends=True)
            parts += lines if not parts else [l for l in lines if not l.startswith("#")]
    return "".join(parts)


def counts(case, specs):
    injected = [l.split("\t") for l in rows(case, "injected")]
    times = sorted({float(r[0]) for r in injected})
    fibres = [int(r[1]) for r in injected]
    if fibres != list(range(fibres[0], fibres[0] + len(fibres))):
        sys.exit(f"injected fibres not numbered on one by one: {fibres[:10]} ...")
    worst = 0.0
    for spec in specs:
        name, kind, amount, start, duration = spec.split(":")
        amount, start, duration = float(amount), float(start), float(duration)

        def expected(t):
            if kind == "rate":
                return amount * min(max(t - start, 0.0), duration)
            return amount * min(max((t - start) / duration, 0.0), 1.0)

        mine = sorted(float(r[0]) for r in injected if r[2] == name)
        # the steps (5 ms) and the write times
        checks = sorted(set(times) | {round(0.005 * k, 10) for k in range(1, 121)})
        marks = []
        for t in checks:
            n = sum(1 for x in mine if x <= t + 1e-12)
            e = expected(t)
            if n != math.floor(e + 1e-9 * max(1.0, e)):
                sys.exit(f"{name}: {n} fibres by t = {t}, expected floor({e})")
            marks.append((t, n, e))
        for i in range(len(marks)):
            for j in range(i + 1, len(marks)):
                (t1, n1, e1), (t2, n2, e2) = marks[i], marks[j]
                dev = abs((n2 - n1) - (e2 - e1))
                if dev >= 1.0:
                    sys.exit(f"{name}: {n2 - n1} fibres in ({t1}, {t2}], rate gives {e2 - e1}")
                worst = max(worst, dev)
        total = math.floor(expected(start + duration) + 1e-9)
        if len(mine) != total:
            sys.exit(f"{name}: {len(mine)} fibres in all, expected {total}")
    print(f"{len(injected)} {worst:.3f}")


def vec(s):
    return [float(x) for x in s.strip("()").split()]


def same(a, b):
    ta, tb = text(a, "injected"), text(b, "injected")
    if ta != tb:
        la, lb = ta.splitlines(), tb.splitlines()
        k = next((i for i, (x, y) in enumerate(zip(la, lb)) if x != y), min(len(la), len(lb)))
        sys.exit(f"injected.dat differs from line {k + 1}: {la[k:k+1]} vs {lb[k:k+1]} "
                 f"({len(la)} and {len(lb)} lines)")
    worst = 0.0

    def escaped(case):
        out = {}
        for l in rows(case, "escaped"):
            r = l.split("\t")
            out[tuple(x.strip() for x in r[:5])] = vec(r[5])
        return out

    ea, eb = escaped(a), escaped(b)
    if sorted(ea) != sorted(eb):
        sys.exit(f"escaped fibres differ: {sorted(set(ea) ^ set(eb))[:5]}")
    for k in ea:
        worst = max(worst, max(abs(x - y) for x, y in zip(ea[k], eb[k])))

    def series(case):
        out = {}
        for l in rows(case, "fibers"):
            r = l.split()
            out[(round(float(r[0]), 9), int(r[1]))] = [float(x) for x in r[10:13]]
        return out

    sa, sb = series(a), series(b)
    if sorted(sa) != sorted(sb):
        sys.exit(f"time series rows differ: {sorted(set(sa) ^ set(sb))[:5]}")
    for k in sa:
        worst = max(worst, max(abs(x - y) for x, y in zip(sa[k], sb[k])))
    if worst > 1e-12:
        sys.exit(f"positions differ by {worst:.3e} m")
    print(f"{len(ta.splitlines())} {len(ea)} {len(sa)} {worst:.1e}")


def labels(path):
    """A labelField written by OpenFOAM, ascii or binary (32-bit labels)."""
    data = path.read_bytes()
    body = data[data.index(b"}", data.index(b"FoamFile")) + 1:]
    m = re.search(rb"\n(\d+)\s*\(", body)
    if not m:
        m2 = re.search(rb"\n(\d+)\s*\{\s*(-?\d+)\s*\}", body)
        return [int(m2.group(2))] * int(m2.group(1)) if m2 else []
    n = int(m.group(1))
    start = m.end()
    if b"binary" in data[:data.index(b"}", data.index(b"FoamFile"))]:
        return list(struct.unpack_from(f"<{n}i", body, start))
    return [int(x) for x in body[start:body.index(b")", start)].split()]


def budget(case, time, placed):
    log = pathlib.Path(case, "log.icoFoam").read_text()
    lines = [l for l in log.splitlines() if "fibre budget at the end" in l]
    if not lines:
        sys.exit("no end-of-run budget in the log")
    line = lines[-1]
    m = re.search(r": (\d+) placed \+ (\d+) injected \(([^)]*)\) = (\d+) in the domain \+ (\d+) "
                  r"escaped(?: \(([^)]*)\))? \+ (\d+) removed: (\S+)", line)
    if not m:
        sys.exit(f"budget line not understood: {line}")
    p, inj, per, dom, esc, perpatch, rem, verdict = m.groups()
    if verdict != "closes":
        sys.exit(f"budget does not close: {line}")
    injected = rows(case, "injected")
    escaped = [l.split("\t") for l in rows(case, "escaped")]
    patches = {}
    for r in escaped:
        patches[r[3].strip()] = patches.get(r[3].strip(), 0) + 1
    logged = dict(zip((perpatch or "").split()[::2], map(int, (perpatch or "").split()[1::2])))
    folders = list(pathlib.Path(case).glob(f"processor*/{time}/lagrangian/fibers/fiberId")) \
        or [pathlib.Path(case, time, "lagrangian", "fibers", "fiberId")]
    cloud = set()
    for f in folders:
        cloud |= set(labels(f))
    checks = [(int(p), placed, "placed"), (int(inj), len(injected), "injected (injected.dat)"),
              (int(esc), len(escaped), "escaped (escaped.dat)"), (logged, patches, "escaped per patch"),
              (int(dom), len(cloud), f"in the domain (the cloud at {time})"), (int(rem), 0, "removed")]
    for logv, filev, what in checks:
        if logv != filev:
            sys.exit(f"{what}: the log says {logv}, the files {filev} ({line})")
    if int(p) + int(inj) != int(dom) + int(esc) + int(rem):
        sys.exit(f"budget arithmetic: {line}")
    print(line.split(": ", 1)[1].split(": ", 1)[1])


def uniform(case, ny, nz, grading, h, w):
    pts = [vec(l.split("\t")[3]) for l in rows(case, "injected")]
    n = len(pts)

    def ks(values):
        v = sorted(values)
        return max(max((i + 1) / n - x, x - i / n) for i, x in enumerate(v))

    dy = ks([p[1] / h for p in pts])
    dz = ks([p[2] / w for p in pts])
    # blockMesh's simpleGrading: cell sizes in geometric progression, last/first = grading
    q = grading ** (1.0 / (ny - 1))
    edges = [h * (q ** i - 1) / (q ** ny - 1) for i in range(ny + 1)]
    counts = [[0] * nz for _ in range(ny)]
    for p in pts:
        j = min(max(next(i for i in range(ny) if p[1] <= edges[i + 1] + 1e-15), 0), ny - 1)
        k = min(int(p[2] / w * nz), nz - 1)
        counts[j][k] += 1
    chi2 = 0.0
    for j in range(ny):
        share = (edges[j + 1] - edges[j]) / h / nz
        for k in range(nz):
            e = n * share
            chi2 += (counts[j][k] - e) ** 2 / e
    dof = ny * nz - 1
    # Wilson-Hilferty for the 0.1 % point of chi-square, z = 3.0902
    crit = dof * (1 - 2 / (9 * dof) + 3.0902 * math.sqrt(2 / (9 * dof))) ** 3
    ksCrit = 1.949 / math.sqrt(n)
    if dy > ksCrit or dz > ksCrit:
        sys.exit(f"Kolmogorov-Smirnov: D_y {dy:.4f}, D_z {dz:.4f} above {ksCrit:.4f} (n = {n})")
    if chi2 > crit:
        sys.exit(f"chi-square over the faces {chi2:.1f} above {crit:.1f} ({dof} degrees of freedom)")
    small, large = edges[1] - edges[0], edges[-1] - edges[-2]
    print(f"{n} {dy:.4f} {dz:.4f} {ksCrit:.4f} {chi2:.1f} {crit:.1f} {large / small:.2f}")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd == "counts":
        counts(args[0], args[1:])
    elif cmd == "same":
        same(args[0], args[1])
    elif cmd == "budget":
        budget(args[0], args[1], int(args[2]))
    elif cmd == "uniform":
        uniform(args[0], int(args[1]), int(args[2]), float(args[3]), float(args[4]), float(args[5]))
    else:
        sys.exit(__doc__)


main()
