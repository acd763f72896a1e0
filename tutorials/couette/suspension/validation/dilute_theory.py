"""Dilute slender-body theory for the Couette suspension's rigid fibres in Jeffery orbits.

Each fibre, free of its neighbours, turns in the undisturbed shear u = (g y, 0, 0) on Jeffery's
orbit of Cox's equivalent aspect ratio r_e = 1.24 r / sqrt(ln r),

    p' = Omega p + lambda (E p - (p.E p) p),   lambda = (r_e^2 - 1) / (r_e^2 + 1),

and carries the stresslet S = c (p.E p) p p, whose S_xy is c g p_x^2 p_y^2. Three coefficients c:
Batchelor's leading order in slender-body theory, pi mu L^3 / (6 ln 2r); Batchelor's (1970) for a
circular cylinder to higher order, pi mu L^3 / 6 [e (1 + 0.64 e) / (1 - 1.5 e) + 1.659 e^3] with
e = 1 / ln 2r (the fibre's own stretching disturbance, which shields less than a uniform
translation's: 2.10, 1.83 and 1.54 x the leading order at r = 20, 40 and 180); and the model's
own, zeta_par L^3 / 12 with zeta_par = 2 pi mu / (ln 2r - 0.807) (docs/fibre-stress.md), the
translation's constant applied to the stretching. The suspension's relative viscosity is then
1 + n c <p_x^2 p_y^2> / mu, n the fibres per volume.

Two averages of <p_x^2 p_y^2>:
- over a window, each fibre followed on its orbit from its measured direction at the window's
  start (RK4, renormalised);
- over whole orbits for an isotropic start (the long-time viscosity of the dilute suspension,
  Leal & Hinch 1971): on an orbit of constant C, tan phi = r_e tan psi and
  tan theta = C r_e / sqrt(r_e^2 cos^2 phi + sin^2 phi) with psi = 2 pi t / T uniform in time
  (theta from the vorticity axis z, phi from the gradient axis y), averaged over psi by the
  trapezoidal rule and over the starts by a Fibonacci lattice on the sphere.
Only the Python standard library is used.
"""
import math


class Orbits:
    def __init__(self, length, diameter, mu, shear_rate):
        self.r = length / diameter
        self.r_e = 1.24 * self.r / math.sqrt(math.log(self.r))
        self.lam = (self.r_e**2 - 1) / (self.r_e**2 + 1)
        self.g = shear_rate
        self.mu = mu
        log2r = math.log(2 * self.r)
        self.batchelor = math.pi * mu * length**3 / (6 * log2r)
        e = 1 / log2r
        self.batchelor_cylinder = (math.pi * mu * length**3 / 6
                                   * (e * (1 + 0.64 * e) / (1 - 1.5 * e) + 1.659 * e**3))
        self.model = 2 * math.pi * mu / (log2r - 0.807) * length**3 / 12
        self.period = 2 * math.pi * (self.r_e + 1 / self.r_e) / shear_rate

    def _rate(self, p):
        g, lam = self.g, self.lam
        ep = (0.5 * g * p[1], 0.5 * g * p[0], 0.0)
        pep = p[0] * ep[0] + p[1] * ep[1]
        return (0.5 * g * p[1] + lam * (ep[0] - pep * p[0]),
                -0.5 * g * p[0] + lam * (ep[1] - pep * p[1]),
                -lam * pep * p[2])

    def step(self, p, h):
        """p after a time h on its orbit (RK4, renormalised)."""
        k1 = self._rate(p)
        k2 = self._rate([p[i] + 0.5 * h * k1[i] for i in range(3)])
        k3 = self._rate([p[i] + 0.5 * h * k2[i] for i in range(3)])
        k4 = self._rate([p[i] + h * k3[i] for i in range(3)])
        q = [p[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(3)]
        n = math.sqrt(sum(x * x for x in q))
        return [x / n for x in q]

    def window_sums(self, starts, times, h=1e-4):
        """sum over the fibres of p_x^2 p_y^2 at each of times (times[0]: the starts')."""
        ps = [list(p) for p in starts]
        t = times[0]
        sums = []
        for target in times:
            while t < target - 1e-12:
                dt = min(h, target - t)
                ps = [self.step(p, dt) for p in ps]
                t += dt
            sums.append(sum(p[0] ** 2 * p[1] ** 2 for p in ps))
        return sums

    def orbit_mean(self, p, phases=1000):
        """<p_x^2 p_y^2> over the whole orbit through direction p."""
        r_e = self.r_e
        theta0 = math.acos(max(-1.0, min(1.0, p[2])))
        phi0 = math.atan2(p[0], p[1])
        c = math.tan(theta0) * math.sqrt(r_e**2 * math.cos(phi0) ** 2 + math.sin(phi0) ** 2) / r_e
        total = 0.0
        for i in range(phases):
            psi = 2 * math.pi * (i + 0.5) / phases
            phi = math.atan2(r_e * math.sin(psi), math.cos(psi))
            theta = math.atan2(c * r_e, math.sqrt(r_e**2 * math.cos(phi) ** 2 + math.sin(phi) ** 2))
            total += math.sin(theta) ** 4 * (math.sin(phi) * math.cos(phi)) ** 2
        return total / phases

    def isotropic_orbit_mean(self, starts=2000):
        """<p_x^2 p_y^2> over whole orbits, the starts isotropic."""
        golden = math.pi * (3 - math.sqrt(5))
        total = 0.0
        for i in range(starts):
            z = 1 - (2 * i + 1) / starts
            s = math.sqrt(1 - z * z)
            total += self.orbit_mean((s * math.cos(i * golden), s * math.sin(i * golden), z))
        return total / starts

    def check_orbit_mean(self, p=(0.3, 0.5, math.sqrt(0.66)), steps=20000):
        """The orbit's mean by parametrisation against a time average along RK4 over a period."""
        h = self.period / steps
        q, total = list(p), 0.0
        for _ in range(steps):
            total += q[0] ** 2 * q[1] ** 2
            q = self.step(q, h)
        return self.orbit_mean(p), total / steps
