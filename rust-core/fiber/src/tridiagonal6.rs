//! Block-tridiagonal solve with 6x6 blocks, O(N): the system of implicit bending, whose unknowns
//! per block are a segment's angular velocity and a joint's connectivity force.

use nalgebra::{Matrix3, Matrix6, Vector6};

pub(crate) type Mat6 = Matrix6<f64>;
pub(crate) type Vec6 = Vector6<f64>;

/// Storage for `U_{b-1}^T x_{b-1} + diag_b x_b + U_b x_{b+1} = rhs_b` with 6-vectors
/// `x_b = (w_b, G_b)` and couplings `U_b` of the structure [`Coupling`], resized (never shrunk)
/// between steps so a step allocates nothing.
///
/// The systems solved here are symmetric quasi-definite, `[[A, B], [B^T, -S]]` with A positive
/// definite (rotational drag, inertia and the linearised elastic stiffness) and S positive
/// semi-definite (the joints' translational compliance). Such a matrix has a factorisation in
/// any symmetric ordering of its unknowns (Vanderbei 1995), so block elimination without
/// pivoting is safe; each 6x6 pivot is itself quasi-definite and is inverted through its 3x3
/// Schur complement.
#[derive(Clone, Debug, Default)]
pub(crate) struct BlockTridiagonal6 {
    pub diag: Vec<Mat6>,
    pub upper: Vec<Coupling>,
    pub rhs: Vec<Vec6>,
    /// The elimination's inverted pivots and `P_b^-1 U_b`, kept for [`Factors6`].
    pivot_inv: Vec<Mat6>,
    c_prime: Vec<Mat6>,
    d_prime: Vec<Vec6>,
    pub solution: Vec<Vec6>,
}

/// The block elimination of a system [`BlockTridiagonal6::solve`] solved, kept to solve it
/// again for another right-hand side at O(N) without inverting a pivot (the fibre step's
/// response to a load, `step/linear_response.rs`): the inverted pivots and the couplings,
/// `P_b^-1 U_b` applied as its two factors (kept for every fibre of a cloud with contacts, so
/// the smaller store). Its vectors are reused: copying a system's factors into them allocates
/// only when a longer fibre comes.
#[derive(Clone, Debug, Default)]
pub(crate) struct Factors6 {
    pivot_inv: Vec<Mat6>,
    upper: Vec<Coupling>,
}

impl Factors6 {
    /// The block rows kept.
    pub(crate) fn rows(&self) -> usize {
        self.pivot_inv.len()
    }

    /// Solves the kept system for the right-hand side in `x` (one block per row), in place.
    pub(crate) fn solve_in_place(&self, x: &mut [Vec6]) {
        let n = self.rows();
        for b in 0..n {
            let reduced = if b > 0 {
                x[b] - self.upper[b - 1].transpose_mul(&x[b - 1])
            } else {
                x[b]
            };
            x[b] = self.pivot_inv[b] * reduced;
        }
        for b in (0..n.saturating_sub(1)).rev() {
            x[b] -= self.pivot_inv[b] * self.upper[b].mul(&x[b + 1]);
        }
    }
}

/// The inverse of a 6x6 matrix `[[P, Q], [R, T]]` with P and its Schur complement
/// `T - R P^-1 Q` invertible (true of a quasi-definite pivot), from two 3x3 inverses.
#[inline]
fn inverse_by_schur(m: &Mat6) -> Option<Mat6> {
    let p: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into_owned();
    let q: Matrix3<f64> = m.fixed_view::<3, 3>(0, 3).into_owned();
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(3, 0).into_owned();
    let t: Matrix3<f64> = m.fixed_view::<3, 3>(3, 3).into_owned();
    let p_inv = p.try_inverse()?;
    let p_inv_q = p_inv * q;
    let r_p_inv = r * p_inv;
    let x_inv = (t - r * p_inv_q).try_inverse()?;
    let top_right = -(p_inv_q * x_inv);
    let bottom_left = -(x_inv * r_p_inv);
    let top_left = p_inv - top_right * r_p_inv;
    let mut out = Mat6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&top_left);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&top_right);
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&bottom_left);
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&x_inv);
    Some(out)
}

/// The coupling `U_b` of block b to block b+1 in the structure of the implicit-bending system,
/// `[[C, -[hz]x], [0, M]]` (the lower coupling of block b+1 is its transpose).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Coupling {
    /// Rotation-rotation coupling C.
    pub rot: Matrix3<f64>,
    /// The lever `hz` of the rotation-force coupling `-[hz]x`.
    pub lever: nalgebra::Vector3<f64>,
    /// Force-force coupling M (symmetric).
    pub force: Matrix3<f64>,
}

impl Coupling {
    /// `U v` = `[C v1 - hz x v2; M v2]`.
    #[inline]
    fn mul(&self, v: &Vec6) -> Vec6 {
        let v1 = v.fixed_rows::<3>(0).into_owned();
        let v2 = v.fixed_rows::<3>(3).into_owned();
        let top = self.rot * v1 - self.lever.cross(&v2);
        let bottom = self.force * v2;
        Vec6::new(top.x, top.y, top.z, bottom.x, bottom.y, bottom.z)
    }

    /// `U^T v` = `[C^T v1; hz x v1 + M v2]`.
    #[inline]
    fn transpose_mul(&self, v: &Vec6) -> Vec6 {
        let v1 = v.fixed_rows::<3>(0).into_owned();
        let v2 = v.fixed_rows::<3>(3).into_owned();
        let top = self.rot.transpose() * v1;
        let bottom = self.lever.cross(&v1) + self.force * v2;
        Vec6::new(top.x, top.y, top.z, bottom.x, bottom.y, bottom.z)
    }

    /// `U^T Y` for the product `Y = P^-1 U` of [`BlockTridiagonal6::solve`] (symmetric).
    #[inline]
    fn transpose_mul_mat(&self, y: &Mat6) -> Mat6 {
        let y11: Matrix3<f64> = y.fixed_view::<3, 3>(0, 0).into_owned();
        let y12: Matrix3<f64> = y.fixed_view::<3, 3>(0, 3).into_owned();
        let y22: Matrix3<f64> = y.fixed_view::<3, 3>(3, 3).into_owned();
        let ct = self.rot.transpose();
        let top_left = ct * y11;
        let top_right = ct * y12;
        let h = cross_matrix(&self.lever);
        let bottom_right = h * y12 + self.force * y22;
        let mut out = Mat6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&top_left);
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&top_right);
        out.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&top_right.transpose());
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&bottom_right);
        out
    }

    /// `P^-1 U` from the blocks of the symmetric `P^-1 = [[T, R], [R^T, B]]`.
    #[inline]
    fn premul_by(&self, p_inv: &Mat6) -> Mat6 {
        let t: Matrix3<f64> = p_inv.fixed_view::<3, 3>(0, 0).into_owned();
        let r: Matrix3<f64> = p_inv.fixed_view::<3, 3>(0, 3).into_owned();
        let rt: Matrix3<f64> = p_inv.fixed_view::<3, 3>(3, 0).into_owned();
        let b: Matrix3<f64> = p_inv.fixed_view::<3, 3>(3, 3).into_owned();
        let h = cross_matrix(&self.lever);
        let mut out = Mat6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&(t * self.rot));
        out.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(r * self.force - t * h));
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(rt * self.rot));
        out.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(b * self.force - rt * h));
        out
    }
}

/// `[v]x`, the matrix of the cross product `v x`.
#[inline]
pub(crate) fn cross_matrix(v: &nalgebra::Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

impl BlockTridiagonal6 {
    pub(crate) fn with_rows(n: usize) -> Self {
        BlockTridiagonal6 {
            diag: vec![Mat6::zeros(); n],
            upper: vec![Coupling::default(); n],
            rhs: vec![Vec6::zeros(); n],
            pivot_inv: vec![Mat6::zeros(); n],
            c_prime: vec![Mat6::zeros(); n],
            d_prime: vec![Vec6::zeros(); n],
            solution: vec![Vec6::zeros(); n],
        }
    }

    /// Solves the first `n` block rows of the symmetric system (`diag_b` symmetric, the
    /// coupling of b to b+1 `upper_b`, of b+1 to b its transpose) by block Gaussian elimination
    /// (block Thomas), using the zero block of the couplings. The caller scales the unknowns so
    /// that the blocks are O(1). Returns false when a pivot is singular or the solution is not
    /// finite.
    pub(crate) fn solve(&mut self, n: usize) -> bool {
        if n == 0 {
            return true;
        }
        let mut pivot = self.diag[0];
        for b in 0..n {
            if b > 0 {
                let coupling = &self.upper[b - 1];
                pivot = self.diag[b] - coupling.transpose_mul_mat(&self.c_prime[b - 1]);
            }
            let Some(inv) = inverse_by_schur(&pivot) else {
                return false;
            };
            let reduced = if b > 0 {
                self.rhs[b] - self.upper[b - 1].transpose_mul(&self.d_prime[b - 1])
            } else {
                self.rhs[b]
            };
            self.d_prime[b] = inv * reduced;
            self.pivot_inv[b] = inv;
            if b + 1 < n {
                self.c_prime[b] = self.upper[b].premul_by(&inv);
            }
        }
        self.solution[n - 1] = self.d_prime[n - 1];
        for b in (0..n - 1).rev() {
            self.solution[b] = self.d_prime[b] - self.c_prime[b] * self.solution[b + 1];
        }
        self.solution[..n]
            .iter()
            .all(|x| x.iter().all(|c| c.is_finite()))
    }

    /// The factors of the first `n` block rows of the last solve, into `out`.
    pub(crate) fn factors_into(&self, n: usize, out: &mut Factors6) {
        let m = n.saturating_sub(1);
        out.pivot_inv.clear();
        out.pivot_inv.extend_from_slice(&self.pivot_inv[..n]);
        out.upper.clear();
        out.upper.extend_from_slice(&self.upper[..m]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A random symmetric quasi-definite block-tridiagonal system: the block solve agrees with a
    /// dense LU solve to round-off.
    #[test]
    fn agrees_with_a_dense_solve() {
        let mut rng = fiberfoam_reference::SeededRng::new(8);
        let n = 7;
        let mut sys = BlockTridiagonal6::with_rows(n);
        let dim = 6 * n;
        // Diagonal blocks symmetric, [[A, B], [B^T, -S]]; couplings [[C, -[hz]x], [0, M]].
        let mut dense = nalgebra::DMatrix::<f64>::zeros(dim, dim);
        let mut random3 = |scale: f64| Matrix3::from_fn(|_, _| rng.uniform(-scale, scale));
        for b in 0..n {
            let mut m = Mat6::zeros();
            let a = random3(0.3);
            let s = random3(0.3);
            let q = random3(0.5);
            m.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&((a + a.transpose()) * 0.5 + Matrix3::identity() * 3.0));
            m.fixed_view_mut::<3, 3>(3, 3)
                .copy_from(&(-(s + s.transpose()) * 0.5 - Matrix3::identity() * 3.0));
            m.fixed_view_mut::<3, 3>(0, 3).copy_from(&q);
            m.fixed_view_mut::<3, 3>(3, 0).copy_from(&q.transpose());
            sys.diag[b] = m;
            dense.view_mut((6 * b, 6 * b), (6, 6)).copy_from(&m);
            if b + 1 < n {
                let f = random3(0.2);
                let c = Coupling {
                    rot: random3(0.3),
                    lever: nalgebra::Vector3::new(0.3, -0.2, 0.4),
                    force: (f + f.transpose()) * 0.5,
                };
                let mut u = Mat6::zeros();
                u.fixed_view_mut::<3, 3>(0, 0).copy_from(&c.rot);
                u.fixed_view_mut::<3, 3>(0, 3)
                    .copy_from(&(-cross_matrix(&c.lever)));
                u.fixed_view_mut::<3, 3>(3, 3).copy_from(&c.force);
                sys.upper[b] = c;
                dense.view_mut((6 * b, 6 * (b + 1)), (6, 6)).copy_from(&u);
                dense
                    .view_mut((6 * (b + 1), 6 * b), (6, 6))
                    .copy_from(&u.transpose());
            }
        }
        let rhs = nalgebra::DVector::<f64>::from_fn(dim, |_, _| rng.uniform(-1.0, 1.0));
        for b in 0..n {
            sys.rhs[b] = rhs.fixed_rows::<6>(6 * b).into_owned();
        }
        assert!(sys.solve(n));
        let lu = dense.lu();
        let x = lu.solve(&rhs).unwrap();
        for b in 0..n {
            let err = (sys.solution[b] - x.fixed_rows::<6>(6 * b)).amax();
            assert!(err < 1e-12, "block {b}: {err:e}");
        }
        // The kept factors solve the same system for another right-hand side.
        let mut factors = Factors6::default();
        sys.factors_into(n, &mut factors);
        assert_eq!(factors.rows(), n);
        let other = nalgebra::DVector::<f64>::from_fn(dim, |i, _| ((i * 7 % 11) as f64) - 5.0);
        let mut again: Vec<Vec6> = (0..n)
            .map(|b| other.fixed_rows::<6>(6 * b).into_owned())
            .collect();
        factors.solve_in_place(&mut again);
        let y = lu.solve(&other).unwrap();
        for (b, block) in again.iter().enumerate() {
            let err = (block - y.fixed_rows::<6>(6 * b)).amax();
            assert!(err < 1e-12, "block {b} again: {err:e}");
        }
    }
}
