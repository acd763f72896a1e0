#!/usr/bin/env python3
"""The fibre cloud the fiberCloud function object writes, <time>/lagrangian/<cloud>/
(ASCII; Python standard library only).

As a module:
    read_cloud(case, time, cloud="fibers")
        {fibre: [segment, ...]} in segment order, each segment a dict with
        position (the particle's position: the segment centre's image in the
        mesh), unwrapped (unwrappedCentre: the centre as the fibre carries it,
        whole across cyclic patches) and cell (-1 when the positions file has none)
    periods(unwrapped, position, translations)
        the whole numbers of each translation between the two points and the
        largest distance from a whole number (0 for an exact image)

As a script:
    lagrangianCloud.py CASE TIME [CLOUD]   print the number of fibres and segments
"""

import math
import os
import re
import sys


class CloudError(Exception):
    pass


_NUMBER = r"([-+0-9.eE]+|nan|inf)"
_VECTOR = re.compile(rf"\(\s*{_NUMBER}\s+{_NUMBER}\s+{_NUMBER}\s*\)[ \t]*(-?\d+)?")


def _body(path):
    """The list of an OpenFOAM field file: its size and the text after '('."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise CloudError(f"{path}: {e.strerror}")
    header = re.search(r"FoamFile\s*\{[^}]*\}", text)
    if not header:
        raise CloudError(f"{path}: no FoamFile header")
    if re.search(r"format\s+binary", header.group(0)):
        raise CloudError(f"{path}: written in binary; this reader reads ASCII")
    m = re.search(r"(\d+)\s*\(", text[header.end():])
    if not m:
        raise CloudError(f"{path}: no list")
    return int(m.group(1)), text[header.end() + m.end():]


def _vectors(path):
    n, body = _body(path)
    out = []
    for m in _VECTOR.finditer(body):
        if len(out) == n:
            break
        out.append(((float(m.group(1)), float(m.group(2)), float(m.group(3))),
                    int(m.group(4)) if m.group(4) is not None else -1))
    if len(out) != n:
        raise CloudError(f"{path}: {len(out)} vectors, the list says {n}")
    return out


def _labels(path):
    n, body = _body(path)
    values = body.split(")", 1)[0].split()
    if len(values) != n:
        raise CloudError(f"{path}: {len(values)} values, the list says {n}")
    return [int(v) for v in values]


def read_cloud(case, time, cloud="fibers"):
    d = os.path.join(case, str(time), "lagrangian", cloud)
    if not os.path.isdir(d):
        raise CloudError(f"no cloud {d}")
    fiber = _labels(os.path.join(d, "fiberId"))
    segment = _labels(os.path.join(d, "segmentIndex"))
    position = _vectors(os.path.join(d, "positions"))
    unwrapped = _vectors(os.path.join(d, "unwrappedCentre"))
    if not len(fiber) == len(segment) == len(position) == len(unwrapped):
        raise CloudError(f"{d}: fields of different sizes")
    fibres = {}
    for f, s, (p, cell), (u, _) in zip(fiber, segment, position, unwrapped):
        fibres.setdefault(f, []).append(
            {"segment": s, "position": p, "unwrapped": u, "cell": cell})
    for segs in fibres.values():
        segs.sort(key=lambda s: s["segment"])
    return fibres


def periods(unwrapped, position, translations):
    """Whole numbers n_k with unwrapped - position = sum n_k t_k, for orthogonal
    translations t_k; and the largest |n_k - round(n_k)| and the distance left
    over (m) perpendicular to the translations."""
    d = [u - p for u, p in zip(unwrapped, position)]
    ns, off = [], 0.0
    rest = list(d)
    for t in translations:
        tt = sum(c * c for c in t)
        n = sum(a * b for a, b in zip(d, t)) / tt
        ns.append(round(n))
        off = max(off, abs(n - round(n)))
        rest = [r - n * c for r, c in zip(rest, t)]
    return ns, off, math.sqrt(sum(r * r for r in rest))


def main():
    if len(sys.argv) not in (3, 4):
        print(__doc__)
        return 2
    try:
        fibres = read_cloud(sys.argv[1], sys.argv[2], *sys.argv[3:])
    except CloudError as e:
        print(f"lagrangianCloud.py: ERROR: {e}", file=sys.stderr)
        return 1
    print(f"{len(fibres)} fibres, {sum(len(s) for s in fibres.values())} segments")
    return 0


if __name__ == "__main__":
    sys.exit(main())
