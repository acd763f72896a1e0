"""A rigid fibre's angle in the two-way Couette sweeps (tools/sweep-two-way-flip.sh and
tools/sweep-two-way-period.sh) and Jeffery's orbit it is held against.

The fibre turns in the shear plane (flow x, gradient y, shear rate GAMMA), clockwise: its axis'
angle from x, taken in (-180, 0] degrees, decreases, and jumps from -180 to 0 as it passes the
flow direction. The model's fibre follows Jeffery's orbit of Cox's equivalent aspect ratio r_e.
"""
import math

GAMMA = 10.0


def cox(r):
    """Cox's equivalent aspect ratio of a cylinder of aspect ratio r."""
    return 1.24 * r / math.sqrt(math.log(r))


def jeffery_time(r_e, a, b, n=200000):
    """The time Jeffery's fibre of r_e takes to turn from angle a to b (radians), in the shear
    plane: d theta/dt = -GAMMA (r_e^2 sin^2 + cos^2) / (r_e^2 + 1)."""
    h = (b - a) / n
    s = sum((r_e**2 + 1) / (GAMMA * (r_e**2 * math.sin(a + (i + 0.5) * h) ** 2
                                     + math.cos(a + (i + 0.5) * h) ** 2)) for i in range(n))
    return abs(s * h)


def half_period(r_e):
    """Half of Jeffery's period, pi (r_e + 1/r_e) / GAMMA: the axis' angle repeats modulo pi."""
    return math.pi * (r_e + 1 / r_e) / GAMMA


def angles(case, flow_angle=0.0):
    """The times and axis angles (degrees, in (-180, 0]) of the case's first fibre, from the flow
    direction (cos a, 0, sin a), a = flow_angle degrees from x in the walls' plane."""
    c, s = math.cos(math.radians(flow_angle)), math.sin(math.radians(flow_angle))
    t, th = [], []
    for line in open(case + "/postProcessing/fibers/0/fiber0.dat"):
        if line.startswith("#"):
            continue
        row = line.split()
        along = c * float(row[2]) + s * float(row[4])
        a = math.degrees(math.atan2(float(row[3]), along))
        t.append(float(row[0]))
        th.append(a - 180 if a > 0 else a)
    return t, th


def crossings(t, th, level):
    """The times the angle passes level (degrees) going down, interpolated linearly; the jump
    from -180 to 0 is not one."""
    return [t[i - 1] + (level - th[i - 1]) / (th[i] - th[i - 1]) * (t[i] - t[i - 1])
            for i in range(1, len(t)) if th[i - 1] > level >= th[i]]


def mean_shear_stresslet(case, t0, t1, flow_angle=0.0):
    """The time average over [t0, t1] of the case's first fibre's stresslet component along the
    flow and the gradient (N m; S_xy for the flow along x), by the trapezoidal rule: the fibre's
    share of a dilute suspension's extra shear stress per unit number density."""
    c, s = math.cos(math.radians(flow_angle)), math.sin(math.radians(flow_angle))
    t, v = [], []
    columns = None
    for line in open(case + "/postProcessing/fibers/0/fiber0.dat"):
        if line.startswith("# Time"):
            columns = line[1:].split()
        elif not line.startswith("#"):
            row = line.split()
            t.append(float(row[0]))
            v.append(c * float(row[columns.index("S_xy")]) + s * float(row[columns.index("S_yz")]))
    total = 0.0
    for i in range(1, len(t)):
        a, b = max(t[i - 1], t0), min(t[i], t1)
        if b > a:
            slope = (v[i] - v[i - 1]) / (t[i] - t[i - 1])
            va, vb = v[i - 1] + slope * (a - t[i - 1]), v[i - 1] + slope * (b - t[i - 1])
            total += 0.5 * (va + vb) * (b - a)
    return total / (t1 - t0)
