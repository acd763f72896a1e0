//! Time-step limits of the scheme, per fibre, and their derivation ([`Fiber::compute_limits`]).

use crate::fiber::Fiber;
use crate::{Bending, CloudParams};

/// The time-step limits of one fibre, s. `f64::INFINITY` where a limit does not apply.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeStepLimits {
    /// Explicit bending torque against the implicit rotational drag and inertia. Infinite with
    /// [`crate::Bending::Implicit`] (the default), which has no such limit.
    pub bending: f64,
    /// The bending limit of the explicit scheme, whichever scheme is selected: what
    /// [`crate::Bending::Explicit`] would need (for reports and `fiberfoam check`).
    pub explicit_bending: f64,
    /// Explicit twisting torque against the axial rotational drag and inertia. Infinite with
    /// [`crate::Physics::implicit_twisting`] (the default), which has no such limit.
    pub twisting: f64,
    /// Paper Eq. 32, m/(eta l): the relaxation time of segment velocity. With implicit drag this
    /// is an accuracy scale for inertial transients, not a stability limit.
    pub inertial_relaxation: f64,
}

impl TimeStepLimits {
    /// The limit that binds: the smaller of bending and twisting.
    pub fn binding(&self) -> f64 {
        self.bending.min(self.twisting)
    }
}

impl Fiber {
    /// Stability limits of the explicit elastic torques (see the module docs of
    /// [`crate::TimeStepLimits`] and `docs/stability.md`).
    ///
    /// With the torque explicit and drag and inertia implicit, a joint mode of stiffness k_eff
    /// against rotational drag zeta and inertia a obeys
    /// `(a/h + zeta) w_n = a/h w_{n-1} - k_eff theta_{n-1}`, `theta_n = theta_{n-1} + h w_n`,
    /// which is stable for `k_eff h^2 < 2 (2 a + zeta h)`, i.e.
    /// `h < (zeta + sqrt(zeta^2 + 4 a k_eff)) / k_eff`. The stiffest mode of a chain is the
    /// zig-zag one, where segments turn about their centres (no translation) and each segment
    /// feels its two joints: k_eff <= k_{j-1} + 2 k_j + k_{j+1} (Gershgorin), 4 k for a uniform
    /// chain, and zeta is the transverse (bending) or axial (twisting) rotational drag.
    pub(crate) fn compute_limits(&self, params: &CloudParams) -> TimeStepLimits {
        let inertia = params.physics.inertia;
        let nj = self.joints.len();
        let limit = |stiff: &dyn Fn(usize) -> f64,
                     drag: &dyn Fn(usize) -> f64,
                     inert: &dyn Fn(usize) -> f64| {
            let mut best = f64::INFINITY;
            for j in 0..nj {
                let k_eff = 2.0 * stiff(j)
                    + if j > 0 { stiff(j - 1) } else { 0.0 }
                    + if j + 1 < nj { stiff(j + 1) } else { 0.0 };
                if k_eff <= 0.0 {
                    continue;
                }
                let (a, b) = (j, j + 1);
                let free: Vec<usize> = [a, b]
                    .into_iter()
                    .filter(|&i| !self.props[i].clamped)
                    .collect();
                let zeta = free.iter().map(|&i| drag(i)).fold(f64::INFINITY, f64::min);
                let mass = if inertia {
                    free.iter().map(|&i| inert(i)).fold(f64::INFINITY, f64::min)
                } else {
                    0.0
                };
                if !zeta.is_finite() {
                    continue;
                }
                let h = (zeta + (zeta * zeta + 4.0 * mass * k_eff).sqrt()) / k_eff;
                best = best.min(h);
            }
            best
        };
        let explicit_bending = limit(
            &|j| self.joints[j].k_bend,
            &|i| self.props[i].viscous.rot_perp,
            &|i| self.props[i].inertia.perp,
        );
        // Implicit bending has no bending limit (see step/implicit_bending.rs); a single segment has
        // no joint, whatever the scheme.
        let bending = match params.physics.bending {
            Bending::Explicit => explicit_bending,
            Bending::Implicit => f64::INFINITY,
        };
        let twisting = if params.physics.twisting && !params.physics.implicit_twisting {
            limit(
                &|j| self.joints[j].k_twist,
                &|i| self.props[i].viscous.rot_axial,
                &|i| self.props[i].inertia.axial,
            )
        } else {
            f64::INFINITY
        };
        let inertial_relaxation = if inertia {
            self.props
                .iter()
                .map(|p| p.inertia.mass / p.viscous.trans_perp)
                .fold(f64::INFINITY, f64::min)
        } else {
            f64::INFINITY
        };
        TimeStepLimits {
            bending,
            explicit_bending,
            twisting,
            inertial_relaxation,
        }
    }
}
