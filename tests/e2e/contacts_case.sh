# Sourced by the contact tests (test_contacts.sh, test_contacts_restart.sh), after common.sh.

# e2e_crossing_fibres FILE CONTACTS D APART: replaces the fibres of the fiberCloud dictionary
# FILE (from its 'hydrodynamics segments;' line on) with CONTACTS (a 'contacts' dictionary, or
# nothing) and two straight fibres along z (L 1 mm, diameter D, 4 segments) APART diameters
# apart in x and their axes D/2 apart in y: in the shear along x they cross
e2e_crossing_fibres() {
    python3 - "$1" "$2" "$3" "$4" <<'PY' || e2e_fail "cannot write the fibres of $1"
import sys
path, contacts, d, apart = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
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
        upper {{ centre ({-apart / 2 * d} {h / 2} 0); direction (0 0 1); }}
        lower {{ centre ({apart / 2 * d} {-h / 2} 0); direction (0 0 1); }}
    }}
}}
"""
open(path, "w").write(t[:i] + fibres)
PY
}
