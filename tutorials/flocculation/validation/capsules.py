"""Segments as capsules in a sheared periodic (Lees-Edwards) box: the geometry that
makeScenes.py (placing fibres without overlaps) and flocMeasure.py (touching pairs, clusters)
share. The runner's own definitions (docs/contacts.md): a segment is its axis swept by a
sphere of the fibre's radius, the gap of two is the distance of their axes less the radii, and
distances are taken between minimum images in a box whose image one box up in y is shifted by
g Ly t in x. An OpenFOAM case's box (cyclic in x and z, walls in y) is the same box bounded in
y: no images across y (the adapter looks for contacts in three times the span there).
Python standard library only.
"""
import math


def closest_distance(p1, q1, p2, q2):
    """The distance of the segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection
    5.1.9: the 2x2 normal equations, clamped, re-projected)."""
    d1 = [q1[k] - p1[k] for k in range(3)]
    d2 = [q2[k] - p2[k] for k in range(3)]
    r = [p1[k] - p2[k] for k in range(3)]
    a = sum(x * x for x in d1)
    e = sum(x * x for x in d2)
    f = sum(d2[k] * r[k] for k in range(3))
    c = sum(d1[k] * r[k] for k in range(3))
    b = sum(d1[k] * d2[k] for k in range(3))
    denom = a * e - b * b
    # Nearly parallel: any point of the overlap is as close (to round-off); start at s = 0.
    s = min(1.0, max(0.0, (b * f - c * e) / denom)) if denom > 1e-14 * a * e else 0.0
    t = (b * s + f) / e
    if t < 0.0:
        t, s = 0.0, min(1.0, max(0.0, -c / a))
    elif t > 1.0:
        t, s = 1.0, min(1.0, max(0.0, (b - c) / a))
    return math.sqrt(sum((r[k] + d1[k] * s - d2[k] * t) ** 2 for k in range(3)))


class Box:
    """The periodic box [0, L) of size L, its image one box up shifted by OFFSET in x; with
    BOUNDED_Y, periodic in x and z only (walls at y = 0 and Ly)."""

    def __init__(self, size, offset=0.0, bounded_y=False):
        self.size = size
        self.offset = offset
        self.bounded_y = bounded_y

    def minimum_image(self, d):
        """The separation D (b - a, unbounded coordinates) between the nearest images."""
        lx, ly, lz = self.size
        ky = 0 if self.bounded_y else round(d[1] / ly)
        x = d[0] - ky * self.offset
        return [x - round(x / lx) * lx, d[1] - ky * ly, d[2] - round(d[2] / lz) * lz]

    def wrap(self, x):
        """The image of the point X in [0, L)."""
        lx, ly, lz = self.size
        ky = 0 if self.bounded_y else math.floor(x[1] / ly)
        return [(x[0] - ky * self.offset) % lx, x[1] - ky * ly, x[2] % lz]


def gap(a, b, box, beyond=0.0):
    """The gap of capsules a and b, each (centre, half axis, radius), between nearest images;
    for a pair whose centres are so far apart that the gap is above BEYOND, a lower bound of it
    above BEYOND (the centres' distance less both reaches) instead: most pairs a search meets
    are far apart, and this skips their closest points."""
    d = box.minimum_image([b[0][k] - a[0][k] for k in range(3)])
    bound = math.sqrt(sum(x * x for x in d)) - math.sqrt(sum(x * x for x in a[1])) - a[2] \
        - math.sqrt(sum(x * x for x in b[1])) - b[2]
    if bound > beyond:
        return bound
    p1 = [a[0][k] - a[1][k] for k in range(3)]
    q1 = [a[0][k] + a[1][k] for k in range(3)]
    p2 = [a[0][k] + d[k] - b[1][k] for k in range(3)]
    q2 = [a[0][k] + d[k] + b[1][k] for k in range(3)]
    return closest_distance(p1, q1, p2, q2) - a[2] - b[2]


class Grid:
    """Capsules binned by their wrapped centres in cells at least WIDTH wide, so that two
    capsules whose centres are within WIDTH are in neighbouring cells. Across a y face the
    image is shifted in x by the box's offset: there every x cell of the row is a neighbour
    (the simple way; the rows at the faces are few); a box bounded in y has no neighbours
    across its y faces."""

    def __init__(self, box, width):
        self.box = box
        self.n = [max(1, int(box.size[k] // width)) for k in range(3)]
        self.cells = {}

    def cell(self, centre):
        w = self.box.wrap(centre)
        # Clamped: between walls a centre may lie a radius outside [0, Ly)
        return tuple(min(self.n[k] - 1, max(0, int(w[k] / self.box.size[k] * self.n[k])))
                     for k in range(3))

    def add(self, key, capsule):
        self.cells.setdefault(self.cell(capsule[0]), []).append((key, capsule))

    def near(self, centre):
        """The (key, capsule) entries in the cells neighbouring CENTRE's."""
        nx, ny, nz = self.n
        cx, cy, cz = self.cell(centre)
        seen = set()
        for dy in (-1, 0, 1):
            y = cy + dy
            across = y < 0 or y >= ny
            if across and self.box.bounded_y:
                continue
            xs = range(nx) if across else {(cx + dx) % nx for dx in (-1, 0, 1)}
            for dz in {(cz + dz) % nz for dz in (-1, 0, 1)}:
                for x in xs:
                    c = (x, y % ny, dz)
                    if c in seen:
                        continue
                    seen.add(c)
                    yield from self.cells.get(c, ())
