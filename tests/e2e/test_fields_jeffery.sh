#!/usr/bin/env bash
# End-to-end test: the orientation field fiberOrientation of 400 short straight rigid
# fibres (L = 0.4 mm, d = 20 um: r = L/d = 20; 4 segments; E = 2 GPa, elastoviscous number
# about 1: rigid) generated at random centres and in random directions (seed 11) in the
# periodic shear box (gamma_dot = 4.69 1/s), hydrodynamics slenderBody (the default),
# timeIntegration extrapolated (second order), pisoFoam to t = 10 s (about half a Jeffery
# period, 19.3 s), fields written every 0.5 s (check_jeffery.py):
# - at t = 0 (writeAtStart) the domain-averaged a2 is I/3 within 4 standard errors of the
#   mean of p p over 400 uniform random directions (diagonal 4 sqrt(4/45/400) = 0.060,
#   off-diagonal 4 sqrt(1/15/400) = 0.052);
# - at every write time the domain-averaged a2 (segment-length weighted) equals the mean
#   of p p over the exact Jeffery orbits of the fibres' initial directions, for Cox's
#   equivalent aspect ratio of the whole fibre r_e = 1.24 r / sqrt(ln r) = 14.33 (what the
#   slenderBody resistance gives a straight rigid chain; nothing fitted), to 1e-3 at
#   dt = 0.01 s. Measured on this project's machine: 3.1e-4 at dt = 0.01 s and 1.25e-3 at
#   dt = 0.02 s (root mean square over the times 5.7e-5 and 2.3e-4: 4.0 times, the second
#   order of the integrator), so the tolerance is about 3 times the time-step error, and
#   the rest of the model (flexibility, inertia at a Stokes number of 3e-6, the written 12
#   digits) is far below it. A 1 % larger r_e would give 6.4e-2, the fibres' own r = 20
#   instead of r_e 0.54;
# - the same fibres at dt = 0.02 s: the root mean square deviation is at least 3 times
#   that at 0.01 s, so what is left at 0.01 s is the time-step error and not a wrong
#   effective aspect ratio (whose deviation would not fall with the step).
. "$(dirname "$0")/common.sh"
e2e_init fields_jeffery
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"

for c in fine coarse; do
    dir="$box/$c"
    cp -r "$box/periodic" "$dir"
    python3 - "$dir/system/fiberCloud" <<'PY' || e2e_fail "$c: cannot set the fibres"
import sys
path = sys.argv[1]
t = open(path).read()
i = t.index("    fiberProperties\n")
open(path, "w").write(t[:i] + """    fields          (volumeFraction orientation);
    timeIntegration extrapolated;
    writeVTK        no;
    fiberProperties
    {
        segments        4;          // l/d = 5
        length          4e-4;
        diameter        2e-5;
        density         1380;
        youngsModulus   2e9;
    }
    generate
    {
        number          400;
        seed            11;
        positions       random;
        // the walls at +-5 mm less L/2 = 0.2 mm and 0.3 mm to spare
        box             ((-0.005 -0.0045 -0.005) (0.005 0.0045 0.005));
        directions      random;
    }
}
""")
PY
done
printf 'endTime 10;\nwriteInterval 0.5;\ndeltaT 0.01;\n' > "$box/fine/system/testMode"
printf 'endTime 10;\nwriteInterval 0.5;\ndeltaT 0.02;\n' > "$box/coarse/system/testMode"
for c in fine coarse; do
    e2e_prepare "$box/$c" "$c"
    (cd "$box/$c" && pisoFoam > log.pisoFoam 2>&1) \
        || { tail -n 20 "$box/$c/log.pisoFoam"; e2e_fail "$c: pisoFoam failed"; }
done
shear="$(foamDictionary -entry shearRate -value "$box/fine/system/shearBoxParameters")"
r="$(python3 "$E2E_ROOT/tests/e2e/check_jeffery.py" "$box/fine" "$shear" 1e-3 --coarser "$box/coarse" 2>&1)" \
    || e2e_fail "$r"
e2e_pass "$r"
