"""Write the flocculation tutorial's two runnable scenes from scenes/*.toml: the same fibres
(straight, placed at random without overlaps, seeded) in the same Lees-Edwards box, the two
differing only in their [contacts] table.

    python3 makeScenes.py --fibres 500 --strain 40 --writes 40 --out DIR [--seed 2024]
    python3 makeScenes.py --foam CASE [--seed 2024]

Writes DIR/frictionless.toml and DIR/friction.toml: the physics of scenes/NAME.toml, then
[time] (g dt = 0.02, the docs' dense box; STRAIN strain units; WRITES writes evenly), [box]
(the cube holding FIBRES fibres at the crowding number N = (2/3) phi (L/d)^2 = 60) and the
fibres. With --foam, the fibres of the OpenFOAM case CASE instead (CASE/system/fibres, the
entries of its fiberCloud's 'fibers' dictionary): as many as fill its cube of side
2 halfHeight (CASE/system/shearBoxParameters, centred at the origin) at N = 60, placed the
same way but wholly between its walls in y (cyclic in x and z). Isotropic directions,
uniform centres; a fibre that overlaps one placed before (or reaches a wall) is drawn again
(the runner's constraint model would halve overlaps every step, but hundreds of deep ones at
once fail to resolve: docs/contacts.md). Python standard library only.
"""
import argparse
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsules import Box, Grid, gap  # noqa: E402
from runs import number  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SEGMENTS = 5
DIAMETER = 1e-5                 # m
LENGTH = 50 * DIAMETER          # m, L/d = 50
CROWDING = 60.0                 # N = (2/3) phi (L/d)^2
SHEAR_RATE = 1.0                # 1/s, as in scenes/*.toml
STEP_STRAIN = 0.02              # g dt


def capsules(centre, direction):
    """The fibre's segments as the runner places them: equal parts of the chord."""
    half = [0.5 * LENGTH / SEGMENTS * p for p in direction]
    return [([centre[k] + direction[k] * LENGTH * (i - (SEGMENTS - 1) / 2) / SEGMENTS
              for k in range(3)], half, 0.5 * DIAMETER) for i in range(SEGMENTS)]


def inside_walls(new, edge):
    """Every capsule of NEW clear of the walls at y = 0 and y = EDGE."""
    return all(r <= c[1] - abs(h[1]) and c[1] + abs(h[1]) <= edge - r for c, h, r in new)


def place(fibres, edge, seed, bounded_y=False):
    rng = random.Random(seed)
    box = Box([edge] * 3, bounded_y=bounded_y)
    reach = 0.5 * LENGTH / SEGMENTS + 0.5 * DIAMETER
    grid = Grid(box, 2 * reach)
    placed = []
    draws = 0
    while len(placed) < fibres:
        draws += 1
        centre = [rng.random() * edge for _ in range(3)]
        z = 2 * rng.random() - 1
        a = 2 * math.pi * rng.random()
        s = math.sqrt(1 - z * z)
        direction = [s * math.cos(a), s * math.sin(a), z]
        new = capsules(centre, direction)
        if bounded_y and not inside_walls(new, edge):
            continue
        if all(gap(c, other, box) > 0.0 for c in new for _, other in grid.near(c[0])):
            for c in new:
                grid.add(len(placed), c)
            placed.append((centre, direction))
    return placed, draws


def vec(v):
    return "[" + ", ".join(f"{x!r}" for x in v) + "]"


def foam_fibres(case, seed, phi):
    """The fibres of the OpenFOAM case: CASE/system/fibres, centred on the case's box."""
    path = os.path.join(case, "system", "shearBoxParameters")
    half = number(open(path).read(), "halfHeight", path)
    edge = 2 * half
    count = round(phi * edge ** 3 / (math.pi / 4 * DIAMETER ** 2 * LENGTH))
    placed, draws = place(count, edge, seed, bounded_y=True)
    with open(os.path.join(case, "system", "fibres"), "w") as f:
        f.write(f"// Written by validation/makeScenes.py --foam: {count} fibres, seed {seed}, "
                f"N = {CROWDING:g}; included into system/fiberCloud's fibers dictionary.\n")
        for i, (c, p) in enumerate(placed):
            centre = " ".join(f"{x - half!r}" for x in c)
            direction = " ".join(f"{x!r}" for x in p)
            f.write(f"fibre{i} {{ centre ({centre}); direction ({direction}); }}\n")
    print(f"makeScenes: {count} fibres of L/d = {LENGTH / DIAMETER:g} at N = {CROWDING:g} "
          f"(phi = {phi:.4f}) in the case's box of {edge / DIAMETER:.1f} d, placed without "
          f"overlaps and clear of the walls in {draws} draws (seed {seed}): {case}/system/fibres")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--fibres", type=int)
    parser.add_argument("--strain", type=float)
    parser.add_argument("--writes", type=int)
    parser.add_argument("--out")
    parser.add_argument("--foam", metavar="CASE")
    parser.add_argument("--seed", type=int, default=2024)
    args = parser.parse_args()
    phi = 1.5 * CROWDING / (LENGTH / DIAMETER) ** 2
    if args.foam:
        foam_fibres(args.foam, args.seed, phi)
        return
    if None in (args.fibres, args.strain, args.writes, args.out):
        parser.error("--fibres, --strain, --writes and --out are needed (or --foam CASE)")
    edge = (args.fibres * math.pi / 4 * DIAMETER ** 2 * LENGTH / phi) ** (1 / 3)
    placed, draws = place(args.fibres, edge, args.seed)
    end = args.strain / SHEAR_RATE
    fibres = "".join(
        f"\n[[fiber]]\nsegments = {SEGMENTS}\nlength = {LENGTH!r}\ndiameter = {DIAMETER!r}\n"
        f"centre = {vec(c)}\ndirection = {vec(p)}\n" for c, p in placed)
    os.makedirs(args.out, exist_ok=True)
    for name in ("frictionless", "friction"):
        with open(os.path.join(HERE, "..", "scenes", f"{name}.toml")) as f:
            physics = f.read()
        with open(os.path.join(args.out, f"{name}.toml"), "w") as f:
            f.write(f"# Written by validation/makeScenes.py from scenes/{name}.toml: "
                    f"{args.fibres} fibres, seed {args.seed}, N = {CROWDING:g}.\n\n")
            f.write(physics)
            f.write(f"\n[time]\ndt = {STEP_STRAIN / SHEAR_RATE!r}\nend = {end!r}\n"
                    f"write_interval = {end / args.writes!r}\n")
            f.write(f"\n[box]\nsize = {vec([edge] * 3)}   # m, {edge / DIAMETER:.1f} d\n")
            f.write(fibres)
    print(f"makeScenes: {args.fibres} fibres of L/d = {LENGTH / DIAMETER:g} at N = {CROWDING:g} "
          f"(phi = {phi:.4f}) in a box of {edge / DIAMETER:.1f} d, placed without overlaps in "
          f"{draws} draws (seed {args.seed}); {args.strain:g} strain units, "
          f"{args.writes} writes: {args.out}/frictionless.toml, {args.out}/friction.toml")


main()
