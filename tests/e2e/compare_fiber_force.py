#!/usr/bin/env python3
"""Largest difference of two ascii volVectorFields (internal field), relative to the largest
magnitude component of the first: compare_fiber_force.py A B -> prints it."""
import re
import sys


def read(path):
    text = open(path).read()
    i = text.index("internalField")
    rest = text[i:]
    m = re.search(r"nonuniform List<vector>\s*(\d+)", rest)
    if not m:
        sys.exit(f"{path}: no nonuniform internalField")
    n = int(m.group(1))
    body = rest[m.end():].split("(", 1)[1]
    values = re.findall(r"\(([^()]*)\)", body)[:n]
    return [[float(x) for x in v.split()] for v in values]


a, b = read(sys.argv[1]), read(sys.argv[2])
if len(a) != len(b):
    sys.exit(f"{len(a)} cells against {len(b)}")
scale = max(abs(x) for v in a for x in v)
diff = max(abs(x - y) for u, v in zip(a, b) for x, y in zip(u, v))
print(f"{diff / scale:.3e} {scale:.6e}")
