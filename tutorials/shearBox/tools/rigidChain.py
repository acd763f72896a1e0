#!/usr/bin/env python3
"""Orbit period of a rigid chain of segments in simple shear, the model's own value.

    rigidChain.py --segments N --length L --diameter D --shear-rate G
                  [--viscosity ETA] [--curvature-radius R]
                  [--hydrodynamics segments|slender_body]

The fibre model of fiberfoam (Andric et al. 2013) with its joints frozen: N
equal cylindrical segments of length l = L/N and diameter D, each a Cox
spheroid of its own aspect ratio l/D (rust-core/fiber/src/drag_viscous.rs), in
the plane of the shear v = (G y, 0, 0). The chain is straight, or a circular
arc of radius R in the flow-gradient plane (consecutive segments turned by
2 asin(l / 2R), as the core builds it). Per segment i, centre x_i, axis p_i:
    force   F_i = 3 pi eta l (Y^A I + (X^A - Y^A) p_i p_i) (L x_i - V - w z x x_i)
    torque  T_i = pi eta l^3 (Y^C (Omega - w) + Y^H p_i x (E p_i))
with L the velocity gradient, E its symmetric part and Omega = -G/2 its
rotation. With --hydrodynamics slender_body (the core's default,
rust-core/fiber/src/drag_slender_body.rs) the resistances are instead the
whole fibre's slender-body shares: 3 pi eta l Y^A -> zeta_perp l and
3 pi eta l X^A -> zeta_par l (Cox's cylinder drag per length with the fibre's
L/D), pi eta l^3 Y^C -> zeta_perp l^3 / 12 and pi eta l^3 Y^H ->
zeta_perp l^3 / 12 - (1 - lambda) zeta_perp (l^3 / 12 + l s_i^2), s_i the
arclength from the middle, lambda Bretherton's factor of the whole fibre's
Cox r_e. A straight chain then turns with Jeffery + Cox for any N. A free rigid body has sum F_i = 0 and sum (x_i x F_i + T_i) = 0,
three linear equations for its velocity V and angular velocity w at each
orientation phi of its chord; the period is
    T = integral over phi from 0 to 2 pi of d phi / |w(phi)|
(trapezoidal rule on the periodic integrand, converged to round-off at the
default resolution). Inertia is left out: the segment's relaxation time
m/(eta l) (Eq. 32, 7e-8 s for the tutorials' fibres) is 1e-7 of 1/G.

What the model adds to a rigid body is only its flexibility, so a stiff fibre
of the model turns with this period up to its small elastic deformation and the
time-step error; Jeffery's period with Cox's equivalent aspect ratio of the
whole fibre is a different, continuum value (jeffery_cox_period).

Standard library only; importable (rigid_chain_period, jeffery_cox_period).
"""

import argparse
import math
import sys


def cox_equivalent_aspect_ratio(r_c):
    """Cox (1971): r_e = 1.24 r_c / sqrt(ln r_c)."""
    return 1.24 * r_c / math.sqrt(math.log(r_c))


def spheroid_coefficients(r_c):
    """(X^A, Y^A, Y^C, Y^H) of the Cox spheroid of a cylinder of aspect ratio r_c."""
    r_e = cox_equivalent_aspect_ratio(r_c)
    e = math.sqrt(1.0 - 1.0 / (r_e * r_e))
    e2, e3 = e * e, e ** 3
    log = 2.0 * math.atanh(e)
    d_xa = -2.0 * e + (1.0 + e2) * log
    xa = 8.0 / 3.0 * e3 / d_xa
    ya = 16.0 / 3.0 * e3 / (2.0 * e + (3.0 * e2 - 1.0) * log)
    yc = 4.0 / 3.0 * e3 * (2.0 - e2) / d_xa
    yh = 4.0 / 3.0 * e3 * e2 / d_xa
    return xa, ya, yc, yh


def _solve3(m, b):
    """Cramer's rule for a 3 x 3 system."""
    def det(a):
        return (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
                - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
                + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
    d = det(m)
    if d == 0.0:
        raise ValueError("singular resistance matrix")
    out = []
    for k in range(3):
        mk = [row[:] for row in m]
        for r in range(3):
            mk[r][k] = b[r]
        out.append(det(mk) / d)
    return out


def _cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def chain_shape(segments, length, curvature_radius=None):
    """Segment centres (relative to the chord's middle) and axis angles, chord along x."""
    l = length / segments
    bend = 2.0 * math.asin(0.5 * l / curvature_radius) if curvature_radius else 0.0
    angles = [(i - 0.5 * (segments - 1)) * bend for i in range(segments)]
    centres, end = [], (0.0, 0.0)
    for a in angles:
        centres.append((end[0] + 0.5 * l * math.cos(a), end[1] + 0.5 * l * math.sin(a)))
        end = (end[0] + l * math.cos(a), end[1] + l * math.sin(a))
    chord = math.atan2(end[1], end[0])
    c, s = math.cos(-chord), math.sin(-chord)
    mid = (0.5 * end[0], 0.5 * end[1])
    body = [(c * (x - mid[0]) - s * (y - mid[1]), s * (x - mid[0]) + c * (y - mid[1]))
            for x, y in centres]
    return body, [a - chord for a in angles]


def segment_resistances(segments, length, diameter, viscosity, hydrodynamics):
    """Per segment (transverse, axial, rotational, strain-coupling) resistances."""
    l = length / segments
    if hydrodynamics == "segments":
        xa, ya, yc, yh = spheroid_coefficients(l / diameter)
        t3 = 3.0 * math.pi * viscosity * l
        r3 = math.pi * viscosity * l ** 3
        return [(t3 * ya, t3 * xa, r3 * yc, r3 * yh)] * segments
    if hydrodynamics != "slender_body":
        raise ValueError(f"hydrodynamics '{hydrodynamics}' (segments or slender_body)")
    log = math.log(2.0 * length / diameter)
    perp = 4.0 * math.pi * viscosity / (log + 0.193)
    axial = 2.0 * math.pi * viscosity / (log - 0.807)
    r_e = cox_equivalent_aspect_ratio(length / diameter)
    lam = (r_e * r_e - 1.0) / (r_e * r_e + 1.0)
    own = perp * l ** 3 / 12.0
    out = []
    for i in range(segments):
        s = (i + 0.5) * l - 0.5 * length
        out.append((perp * l, axial * l, own, own - (1.0 - lam) * (own + perp * l * s * s)))
    return out


def rigid_chain_period(segments, length, diameter, shear_rate, viscosity=1.0,
                       curvature_radius=None, resolution=2048, hydrodynamics="segments"):
    """The period, s, of the rigid chain described in the module docs."""
    if segments < 1 or length <= 0 or diameter <= 0 or shear_rate <= 0 or viscosity <= 0:
        raise ValueError("segments >= 1 and positive length, diameter, shear rate, viscosity")
    resistances = segment_resistances(segments, length, diameter, viscosity, hydrodynamics)
    body, axis_angles = chain_shape(segments, length, curvature_radius)
    g = shear_rate

    def angular_velocity(phi):
        m = [[0.0] * 3 for _ in range(3)]
        b = [0.0] * 3
        c, s = math.cos(phi), math.sin(phi)
        for (bx, by), alpha, (perp, axial, rot, strain) in zip(body, axis_angles, resistances):
            x = (c * bx - s * by, s * bx + c * by)
            p = (math.cos(alpha + phi), math.sin(alpha + phi))
            a = [[perp * (i == j) + (axial - perp) * p[i] * p[j] for j in range(2)]
                 for i in range(2)]
            z_cross_x = (-x[1], x[0])
            grad_x = (g * x[1], 0.0)
            a_zx = [a[i][0] * z_cross_x[0] + a[i][1] * z_cross_x[1] for i in range(2)]
            a_gx = [a[i][0] * grad_x[0] + a[i][1] * grad_x[1] for i in range(2)]
            for i in range(2):
                m[i][0] += a[i][0]
                m[i][1] += a[i][1]
                m[i][2] += a_zx[i]
                b[i] += a_gx[i]
            m[2][0] += _cross(x, (a[0][0], a[1][0]))
            m[2][1] += _cross(x, (a[0][1], a[1][1]))
            m[2][2] += _cross(x, a_zx) + rot
            strain_p = (0.5 * g * p[1], 0.5 * g * p[0])
            b[2] += _cross(x, a_gx) - 0.5 * g * rot + strain * _cross(p, strain_p)
        return _solve3(m, b)[2]

    # w(phi + pi) = w(phi): the shear is symmetric under a half turn about z.
    h = math.pi / resolution
    return 2.0 * sum(h / abs(angular_velocity(k * h)) for k in range(resolution))


def jeffery_cox_period(length, diameter, shear_rate):
    """Jeffery's period with Cox's equivalent aspect ratio of the whole fibre, s."""
    r_e = cox_equivalent_aspect_ratio(length / diameter)
    return 2.0 * math.pi * (r_e + 1.0 / r_e) / shear_rate


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--segments", type=int, required=True)
    parser.add_argument("--length", type=float, required=True, help="m")
    parser.add_argument("--diameter", type=float, required=True, help="m")
    parser.add_argument("--shear-rate", type=float, required=True, help="1/s")
    parser.add_argument("--viscosity", type=float, default=1.0, help="Pa s")
    parser.add_argument("--curvature-radius", type=float, default=None, help="m")
    parser.add_argument("--hydrodynamics", choices=["segments", "slender_body"],
                        default="segments")
    args = parser.parse_args()
    try:
        t = rigid_chain_period(args.segments, args.length, args.diameter, args.shear_rate,
                               args.viscosity, args.curvature_radius,
                               hydrodynamics=args.hydrodynamics)
    except ValueError as e:
        print(f"rigidChain.py: error: {e}", file=sys.stderr)
        return 2
    t_j = jeffery_cox_period(args.length, args.diameter, args.shear_rate)
    print(f"rigid chain period T = {t:.6f} s; Jeffery + Cox T_J = {t_j:.6f} s;"
          f" T/T_J - 1 = {t / t_j - 1:+.4%}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
