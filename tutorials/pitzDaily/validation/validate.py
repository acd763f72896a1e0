#!/usr/bin/env python3
"""The fibre budget of the pitzDaily tutorial: every fibre accounted for, and where they went.

    validate.py CASE

Reads CASE's postProcessing/fibers/<start>/injected.dat (the fibres injected at the inlet), the
cloud of the last time folder (CASE/<t>/lagrangian/fibers: the fibres still in the channel, by
fiberId), escaped.dat (the fibres that left, with the patch), and the budget the log ends with.
Checks:
- injected = in the channel + escaped, exactly, fibre by fibre (no fibre both in the channel and
  escaped, none lost), and the log's budget says the same and closes;
- fibres left only through the outlet or the inlet (walls rebound them, the front and back
  are the two-dimensional mesh's empty patches): none through a wall or 'none';
- some fibres reached the outlet, and some are caught in the recirculation behind the step
  (x between 0 and 0.15 m, below the step's edge y < 0) at the end;
- no segment centre of a fibre in the channel lies outside the channel's bounds.
Prints the budget; exits 1 with a message when a check fails.
"""
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "shearBox" / "tools"))
from lagrangianCloud import read_cloud  # noqa: E402  (the cloud, standard library only)


def fail(message):
    print(f"validate.py: FAIL: {message}")
    sys.exit(1)


def main():
    case = pathlib.Path(sys.argv[1])
    log = (case / "log.uncoupledFiberFoam").read_text()
    injected = set()
    for f in sorted((case / "postProcessing" / "fibers").glob("*/injected.dat")):
        for line in f.read_text().splitlines():
            if line.strip() and not line.startswith("#"):
                injected.add(int(line.split()[1]))
    placed = len(injected)
    if placed == 0:
        fail("no fibre injected (injected.dat)")
    budget = re.findall(r"fibre budget at the end: 0 placed \+ (\d+) injected .*= (\d+) in the "
                        r"domain \+ (\d+) escaped.* \+ (\d+) removed: (\w+)", log)
    if not budget:
        fail("the log gives no fibre budget at the end")
    times = sorted((d for d in case.iterdir() if re.fullmatch(r"[0-9.e+-]+", d.name)
                    and d.name != "0"), key=lambda d: float(d.name))
    if not times:
        fail("no time folder")
    last = times[-1]
    inside = {}
    if (last / "lagrangian" / "fibers" / "fiberId").exists():
        inside = {f: [s["unwrapped"] for s in segs]
                  for f, segs in read_cloud(str(case), last.name).items()}
    escaped = {}
    for f in sorted((case / "postProcessing" / "fibers").glob("*/escaped.dat")):
        for line in f.read_text().splitlines():
            if line.strip() and not line.startswith("#"):
                r = line.split()
                escaped[int(r[1])] = r[3]
    both = set(inside) & set(escaped)
    if both:
        fail(f"fibres both in the channel and escaped: {sorted(both)[:5]}")
    if set(inside) | set(escaped) != injected:
        fail(f"injected {placed}, in the channel {len(inside)}, escaped {len(escaped)}: "
             f"{sorted(injected - set(inside) - set(escaped))[:5]} unaccounted for, "
             f"{sorted((set(inside) | set(escaped)) - injected)[:5]} never injected")
    n_inj, n_in, n_esc, n_rem, closes = budget[-1]
    if (int(n_inj), int(n_in), int(n_esc), int(n_rem), closes) != \
            (placed, len(inside), len(escaped), 0, "closes"):
        fail(f"the log's budget {budget[-1]} against the files' {placed} injected, "
             f"{len(inside)} in the channel, {len(escaped)} escaped")
    by_patch = {}
    for p in escaped.values():
        by_patch[p] = by_patch.get(p, 0) + 1
    wrong = {p: n for p, n in by_patch.items() if p not in ("outlet", "inlet")}
    if wrong:
        fail(f"fibres left through {wrong}: walls rebound, only the inlet and outlet let them go")
    caught = 0
    for f, cs in inside.items():
        x = sum(c[0] for c in cs) / len(cs)
        y = sum(c[1] for c in cs) / len(cs)
        if 0.0 < x < 0.15 and y < 0.0:
            caught += 1
        for c in cs:
            if not (-0.0206 - 1e-9 <= c[0] <= 0.29 + 1e-9 and -0.0254 - 1e-9 <= c[1] <= 0.0254 + 1e-9):
                fail(f"fibre {f}: a segment centre at {c} is outside the channel")
    print(f"t = {last.name} s: injected {placed} = in the channel {len(inside)} "
          f"+ escaped {len(escaped)} {dict(sorted(by_patch.items()))}; "
          f"in the recirculation behind the step {caught}")
    if by_patch.get("outlet", 0) == 0:
        fail("no fibre reached the outlet")
    if caught == 0:
        fail("no fibre is caught in the recirculation behind the step")
    print("validate.py: PASS")


if __name__ == "__main__":
    main()
