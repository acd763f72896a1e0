# Sourced by the contact tests (test_contacts.sh, test_contacts_restart.sh), after common.sh.

# e2e_crossing_fibres FILE CONTACTS D APART [SHIFT]: replaces the fibres of the fiberCloud
# dictionary FILE (from its 'hydrodynamics segments;' line on) with CONTACTS (a 'contacts'
# dictionary, or nothing) and two straight fibres along z (L 1 mm, diameter D, 4 segments)
# APART diameters apart in x about x = SHIFT (m, default 0) and their axes D/2 apart in y: in
# the shear along x they cross
e2e_crossing_fibres() {
    python3 - "$1" "$2" "$3" "$4" "${5:-0}" <<'PY' || e2e_fail "cannot write the fibres of $1"
import sys
path, contacts, d, apart = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
shift = float(sys.argv[5])
t = open(path).read()
i = t.index("    hydrodynamics   segments;")
h = d / 2
fibres = f"""    {contacts}
    fiberProperties
    {{
        segments 4; length 1e-3; diameter {d}; density 1000; youngsModulus 2e9;
    }}
    fibers
    {{
        upper {{ centre ({shift - apart / 2 * d} {h / 2} 0); direction (0 0 1); }}
        lower {{ centre ({shift + apart / 2 * d} {-h / 2} 0); direction (0 0 1); }}
    }}
}}
"""
open(path, "w").write(t[:i] + fibres)
PY
}

# e2e_random_fibres FILE CONTACTS COUNT SEED HX HY HZ: replaces the fibres of the fiberCloud
# dictionary FILE (from its 'hydrodynamics segments;' line on) with CONTACTS and COUNT straight
# fibres (L 1 mm, d 50 um, 4 segments) at random centres in |x| < HX, |y| < HY, |z| < HZ (m)
# and random directions, no two closer than 0.1 d (drawn again), seeded with SEED
e2e_random_fibres() {
    python3 - "$@" "$E2E_ROOT/tutorials/flocculation/validation" <<'PY' \
        || e2e_fail "cannot write the fibres of $1"
import math, random, sys
path, contacts, count, seed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
hx, hy, hz, shared = float(sys.argv[5]), float(sys.argv[6]), float(sys.argv[7]), sys.argv[8]
sys.path.insert(0, shared)
from capsules import closest_distance
length, d, segments = 1e-3, 5e-5, 4
rng = random.Random(seed)
def segment_ends(c, p):
    l = length / segments
    return [([c[k] + p[k] * (l * (i - segments / 2)) for k in range(3)],
             [c[k] + p[k] * (l * (i + 1 - segments / 2)) for k in range(3)]) for i in range(segments)]
placed, fibres = [], []
while len(fibres) < count:
    c = [rng.uniform(-hx, hx), rng.uniform(-hy, hy), rng.uniform(-hz, hz)]
    z = rng.uniform(-1, 1)
    phi = rng.uniform(0, 2 * math.pi)
    p = [math.sqrt(1 - z * z) * math.cos(phi), math.sqrt(1 - z * z) * math.sin(phi), z]
    ends = segment_ends(c, p)
    if all(closest_distance(a, b, e, f) > 1.1 * d for a, b in ends for e, f in placed):
        placed += ends
        fibres.append((c, p))
t = open(path).read()
i = t.index("    hydrodynamics   segments;")
rows = "\n".join(f"        f{k} {{ centre ({c[0]!r} {c[1]!r} {c[2]!r}); direction ({p[0]!r} {p[1]!r} {p[2]!r}); }}"
                 for k, (c, p) in enumerate(fibres))
open(path, "w").write(t[:i] + f"""    {contacts}
    fiberProperties
    {{
        segments {segments}; length {length}; diameter {d}; density 1000; youngsModulus 2e9;
    }}
    fibers
    {{
{rows}
    }}
}}
""")
PY
}
