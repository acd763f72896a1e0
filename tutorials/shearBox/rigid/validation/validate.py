#!/usr/bin/env python3
"""Validation of the shear-box case 'rigid': prints PASS/FAIL with the numbers.

    validation/validate.py [--test] [--case DIR] [--shear-rate-factor F]
                           [--standalone-only | --skip-standalone]

1. Coupled against standalone. The fibre of system/fiberCloud is run by the
   standalone runner (`fiberfoam run`, rust-core/cli) in the analytic simple shear
   with the case's shear rate, fluid and time step; its end-to-end vector is
   compared with the one the function object wrote at every time step:
       max_t |e_coupled(t) - e_standalone(t)| / L  <=  1e-6.
   Both integrate the same linear flow: OpenFOAM keeps the exact shear (Allrun
   checks it to round-off), cell-point interpolation and the Gauss gradient of a
   linear field are exact, and the core carries the sampled velocity across a
   step with the sampled gradient (v + L dx), exact for a linear flow. What is
   left is round-off, amplified at the flip: the time of the flip depends on the
   tiny angle the fibre has when it leaves the flow direction, so a relative
   difference of 1e-15 in a step becomes up to about 1e-9 of L at the flip (seen:
   1.6e-11 to 1.7e-9 with different builds of the core and the runner). A 0.1 % change of the shear rate moves the fibre
   by 0.175 L at the flip: 1e-6 lies orders of magnitude from both
   (--shear-rate-factor 1.001 makes the standalone run differ on purpose; the
   comparison must then FAIL).
2. Orbit period (full run only). From the times at which the end-to-end x
   component changes sign (a quarter and three quarters of an orbit; half a
   period apart for any rigid shape, as the shear is symmetric under a half
   turn), the period T is compared with the model's own value for a rigid chain
   of the case's N segments and shape (straight, or the arc of curvatureRadius),
   T_chain of ../../tools/rigidChain.py (the model's resistances, segments or
   slender_body as the function object's hydrodynamics entry, summed over the
   frozen chain):
       |T / T_chain - 1| <= 1e-4.
   What separates the two is the fibre's small elastic deformation and the
   time-step error: measured 1.7e-6 (standalone, the case's fibre) and 8e-7
   for a straight one. One segment more or fewer moves T_chain by 1.3 %, the
   R_u = 100 L imperfection by 1.4 %, a 0.1 % change of the shear rate by
   0.1 %: each is far outside the tolerance.
   Printed apart, not checked: the departure from Jeffery's period with Cox's
   equivalent aspect ratio of the whole fibre,
       T_J = 2 pi (r_e + 1/r_e) / gamma_dot,  r_e = 1.24 r_f / sqrt(ln r_f),
   r_f = L/d, a property of the discretisation (+13.8 % for this case;
   docs/segments.md: +0 % at N = 1, growing with N). Andric et al. (2013)
   report their one-way coupled chain about 20 % slower than T_J.
Also printed: the largest length error and bend angle (rigid: both small).

The standalone runner is `cargo run --release -p fiberfoam-cli --` in the
repository, or the command in $FIBERFOAM_CLI. Its output goes to
validation/output/standalone/. Allrun runs it beside the solver
(--standalone-only) and then compares (--skip-standalone).
Exit code 0 when every check passes.
"""

import argparse
import math
import os
import shlex
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import fiberSeries  # noqa: E402
import rigidChain  # noqa: E402
from foamCase import fail, foam_value  # noqa: E402

TRAJECTORY_TOLERANCE = 1e-6     # of the fibre length, see above
PERIOD_TOLERANCE = 1e-4         # |T / T_chain - 1|, see above


def foam_scalar(case, path, entry):
    text = foam_value(case, path, entry)
    try:
        return float(text)
    except ValueError:
        fail(f"{path}: entry {entry} is '{text}', not a number")


def foam_vector(case, path, entry):
    text = foam_value(case, path, entry).strip("() ")
    try:
        return [float(v) for v in text.split()]
    except ValueError:
        fail(f"{path}: entry {entry} is '{text}', not a vector")


def foam_keywords(case, path, entry):
    try:
        out = subprocess.run(["foamDictionary", "-entry", entry, "-keywords", path],
                             cwd=case, capture_output=True, text=True, check=True)
    except subprocess.CalledProcessError as e:
        fail(f"foamDictionary -entry {entry} -keywords {path}: {e.stderr.strip()[-400:]}")
    return [line.strip() for line in out.stdout.split()]


def case_setup(case):
    cd = "system/controlDict"
    fo = "functions.fibers"
    fibres = foam_value(case, cd, f"{fo}.fibers").strip()
    names = foam_keywords(case, cd, f"{fo}.fibers")
    if len(names) != 1:
        fail(f"{cd}: expected one fibre in {fo}.fibers, found {names} ({fibres[:80]})")
    props = f"{fo}.fiberProperties"
    s = {
        "shear_rate": foam_scalar(case, "system/shearBoxParameters", "shearRate"),
        "rho": foam_scalar(case, cd, f"{fo}.rhoInf"),
        "nu": foam_scalar(case, "constant/transportProperties", "nu"),
        "dt": foam_scalar(case, cd, "deltaT"),
        "end": foam_scalar(case, cd, "endTime"),
        "segments": int(foam_scalar(case, cd, f"{props}.segments")),
        "length": foam_scalar(case, cd, f"{props}.length"),
        "diameter": foam_scalar(case, cd, f"{props}.diameter"),
        "density": foam_scalar(case, cd, f"{props}.density"),
        "youngs_modulus": foam_scalar(case, cd, f"{props}.youngsModulus"),
        "centre": foam_vector(case, cd, f"{fo}.fibers.{names[0]}.centre"),
        "direction": foam_vector(case, cd, f"{fo}.fibers.{names[0]}.direction"),
        "curvature_radius": None,
        "bend_plane_normal": None,
    }
    # The function object's hydrodynamics and bending scheme, as the scene names them, so that
    # the standalone run integrates alike.
    entries = foam_keywords(case, cd, fo)

    def choice(entry, default, scene_names):
        word = foam_value(case, cd, f"{fo}.{entry}") if entry in entries else default
        if word not in scene_names:
            fail(f"{cd}: {fo}.{entry} '{word}' is not {' or '.join(scene_names)}")
        return scene_names[word]

    s["hydrodynamics"] = choice("hydrodynamics", "slenderBody",
                                {"slenderBody": "slender_body", "segments": "segments"})
    s["bending"] = choice("bending", "implicit",
                          {"implicit": "implicit", "explicit": "explicit"})
    s["time_integration"] = choice("timeIntegration", "Euler",
                                   {"Euler": "euler", "extrapolated": "extrapolated"})
    keys = foam_keywords(case, cd, props)
    if "curvatureRadius" in keys:
        s["curvature_radius"] = foam_scalar(case, cd, f"{props}.curvatureRadius")
    if "bendPlaneNormal" in keys:
        s["bend_plane_normal"] = foam_vector(case, cd, f"{props}.bendPlaneNormal")
    return s


def scene_toml(s, shear_rate):
    def vec(v):
        return "[" + ", ".join(repr(float(c)) for c in v) + "]"
    return f"""# The fibre of system/fiberCloud in the analytic simple shear of the case
# (written by validation/validate.py)

[fluid]
viscosity = {s['nu'] * s['rho']!r}
density = {s['rho']!r}

[physics]
hydrodynamics = "{s['hydrodynamics']}"
bending = "{s['bending']}"

[substepping]
time_integration = "{s['time_integration']}"

[flow]
type = "shear"
shear_rate = {shear_rate!r}

[time]
dt = {s['dt']!r}
end = {s['end']!r}
write_interval = {s['dt']!r}

[[fiber]]
segments = {s['segments']}
length = {s['length']!r}
diameter = {s['diameter']!r}
density = {s['density']!r}
youngs_modulus = {s['youngs_modulus']!r}
centre = {vec(s['centre'])}
direction = {vec(s['direction'])}
""" + (f"curvature_radius = {s['curvature_radius']!r}\n" if s["curvature_radius"] else "") \
        + (f"bend_plane_normal = {vec(s['bend_plane_normal'])}\n"
           if s["bend_plane_normal"] else "")


def run_standalone(scene, out):
    root = os.environ.get("FIBERFOAM_ROOT", os.path.abspath(os.path.join(HERE, "..", "..", "..", "..")))
    cli = os.environ.get("FIBERFOAM_CLI")
    command = shlex.split(cli) if cli else \
        ["cargo", "run", "--release", "--quiet", "-p", "fiberfoam-cli", "--"]
    # The directory is this script's own: an earlier validation's output is replaced.
    command += ["run", scene, "--out", out, "--force"]
    print(f"standalone: {' '.join(command)}", flush=True)
    result = subprocess.run(command, cwd=root, capture_output=True, text=True)
    with open(os.path.join(os.path.dirname(out), "log.standalone"), "w") as f:
        f.write(result.stdout + result.stderr)
    if result.returncode != 0:
        fail(f"the standalone runner failed (exit {result.returncode}):\n"
             f"{(result.stdout + result.stderr).strip()[-2000:]}")


def compare(coupled, standalone, length, dt):
    by_time = {round(r["time"] / dt): r for r in standalone}
    worst = 0.0
    worst_time = None
    matched = 0
    for r in coupled:
        k = round(r["time"] / dt)
        s = by_time.get(k)
        if s is None or abs(s["time"] - r["time"]) > 1e-6 * dt:
            continue
        matched += 1
        d = math.sqrt(sum((a - b) ** 2 for a, b in zip(r["end_to_end"], s["end_to_end"])))
        if d / length >= worst:
            worst, worst_time = d / length, r["time"]
    return matched, worst, worst_time


def period_from_crossings(crossings):
    """The period from the sign changes of e_x, half a period apart."""
    return 2 * (crossings[-1] - crossings[0]) / (len(crossings) - 1)


def period_matches(period, t_chain):
    """(passes, T / T_chain - 1) of the period check."""
    departure = period / t_chain - 1
    return abs(departure) <= PERIOD_TOLERANCE, departure


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--test", action="store_true", help="short run: no period check")
    parser.add_argument("--case", default=os.path.join(HERE, ".."))
    parser.add_argument("--shear-rate-factor", type=float, default=1.0,
                        help="run the standalone fibre at this multiple of the shear rate")
    phase = parser.add_mutually_exclusive_group()
    phase.add_argument("--standalone-only", action="store_true",
                       help="only run the standalone fibre (Allrun runs it beside the solver)")
    phase.add_argument("--skip-standalone", action="store_true",
                       help="use the standalone output of an earlier --standalone-only")
    args = parser.parse_args()
    case = os.path.abspath(args.case)

    s = case_setup(case)
    rate = s["shear_rate"]
    out_dir = os.path.join(case, "validation", "output")
    os.makedirs(out_dir, exist_ok=True)
    scene = os.path.join(out_dir, "scene.toml")
    text = scene_toml(s, rate * args.shear_rate_factor)
    if args.skip_standalone:
        try:
            with open(scene) as f:
                same = f.read() == text
        except OSError:
            same = False
        if not same:
            fail(f"{scene} is missing or not the scene of this case now:"
                 " run without --skip-standalone")
    else:
        with open(scene, "w") as f:
            f.write(text)
        run_standalone(scene, os.path.join(out_dir, "standalone"))
        if args.standalone_only:
            print(f"standalone run done: {out_dir}/standalone/fibers.csv")
            return 0

    try:
        _, coupled_all = fiberSeries.coupled_series(case)
        standalone_all = fiberSeries.standalone_series(
            os.path.join(out_dir, "standalone", "fibers.csv"))
    except (fiberSeries.SeriesError, OSError) as e:
        fail(str(e))
    coupled = coupled_all.get(0)
    standalone = standalone_all.get(0)
    if not coupled or not standalone:
        fail(f"no fibre 0 in the coupled ({sorted(coupled_all)}) or standalone "
             f"({sorted(standalone_all)}) series")

    ok = True
    L = s["length"]
    matched, worst, at = compare(coupled, standalone, L, s["dt"])
    last = coupled[-1]["time"]
    if matched < 0.9 * len(coupled) or last < s["end"] - 0.5 * s["dt"]:
        print(f"FAIL: coupled vs standalone: only {matched} of {len(coupled)} coupled rows have a"
              f" standalone row at the same time; coupled series ends at t = {last:g} s"
              f" (endTime {s['end']:g} s)")
        ok = False
    else:
        verdict = "PASS" if worst <= TRAJECTORY_TOLERANCE else "FAIL"
        ok &= verdict == "PASS"
        print(f"{verdict}: coupled vs standalone end-to-end vector: max |e_c - e_s| / L ="
              f" {worst:.3e} (at t = {at:g} s) over {matched} steps to t = {last:g} s;"
              f" tolerance {TRAJECTORY_TOLERANCE:g}"
              + ("" if args.shear_rate_factor == 1.0 else
                 f" [standalone at {args.shear_rate_factor:g} x the shear rate]"))

    r_f = L / s["diameter"]
    r_e = rigidChain.cox_equivalent_aspect_ratio(r_f)
    t_j = rigidChain.jeffery_cox_period(L, s["diameter"], rate)
    t_chain = rigidChain.rigid_chain_period(
        s["segments"], L, s["diameter"], rate, s["nu"] * s["rho"], s["curvature_radius"],
        hydrodynamics=s["hydrodynamics"])
    shape = ("straight" if not s["curvature_radius"] else
             f"arc R_u = {s['curvature_radius']:g} m = {s['curvature_radius'] / L:g} L")
    crossings = fiberSeries.zero_crossings(coupled)
    if args.test:
        print(f"period: not checked in test mode (rigid chain T_chain = {t_chain:.3f} s;"
              f" crossings of e_x so far at {[round(c, 3) for c in crossings]} s)")
    elif len(crossings) < 2:
        print(f"FAIL: orbit period: the end-to-end x component changed sign"
              f" {len(crossings)} times up to t = {last:g} s (need 2;"
              f" T_chain = {t_chain:.2f} s)")
        ok = False
    else:
        period = period_from_crossings(crossings)
        passes, departure = period_matches(period, t_chain)
        verdict = "PASS" if passes else "FAIL"
        ok &= verdict == "PASS"
        print(f"{verdict}: orbit period T = {period:.4f} s from e_x sign changes at"
              f" {', '.join(f'{c:.3f}' for c in crossings)} s; the model's rigid chain"
              f" (N = {s['segments']}, {shape}) T_chain = {t_chain:.4f} s;"
              f" T/T_chain - 1 = {departure:.2e} (tolerance {PERIOD_TOLERANCE:g})")
        print(f"Jeffery + Cox (not checked): r_f = {r_f:.1f}, r_e = {r_e:.2f},"
              f" T_J = {t_j:.3f} s; T/T_J - 1 = {period / t_j - 1:+.2%}"
              f" (the chain of N = {s['segments']} segments; the paper: about +20 %)")

    print(f"rigidity: max length error {max(r['length_error'] for r in coupled):.3e},"
          f" max bend angle {max(r['max_bend_angle'] for r in coupled):.3e} rad,"
          f" largest sub-step count per step {max(r['substeps'] for r in coupled):.0f}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
