//! Block-tridiagonal solve with 6x6 blocks, O(N): the system of implicit bending, whose unknowns
//! per block are a segment's angular velocity and a joint's connectivity force.

use nalgebra::{Matrix3, Matrix6, Vector6};

pub(crate) type Mat6 = Matrix6<f64>;
pub(crate) type Vec6 = Vector6<f64>;

/// Storage for `lower_b x_{b-1} + diag_b x_b + upper_b x_{b+1} = rhs_b` with 6-vectors
/// `x_b = (w_b, G_b)`, resized (never shrunk) between steps so a step allocates nothing.
///
/// The systems solved here are symmetric quasi-definite, `[[A, B], [B^T, -S]]` with A positive
/// definite (rotational drag, inertia and the linearised elastic stiffness) and S positive
/// semi-definite (the joints' translational compliance). Such a matrix has a factorisation in
/// any symmetric ordering of its unknowns (Vanderbei 1995), so block elimination without
/// pivoting is safe; each 6x6 pivot is itself quasi-definite and is inverted through its 3x3
/// Schur complement.
#[derive(Clone, Debug, Default)]
pub(crate) struct BlockTridiagonal6 {
    pub lower: Vec<Mat6>,
    pub diag: Vec<Mat6>,
    pub upper: Vec<Mat6>,
    pub rhs: Vec<Vec6>,
    c_prime: Vec<Mat6>,
    d_prime: Vec<Vec6>,
    pub solution: Vec<Vec6>,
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

impl BlockTridiagonal6 {
    pub(crate) fn with_rows(n: usize) -> Self {
        BlockTridiagonal6 {
            lower: vec![Mat6::zeros(); n],
            diag: vec![Mat6::zeros(); n],
            upper: vec![Mat6::zeros(); n],
            rhs: vec![Vec6::zeros(); n],
            c_prime: vec![Mat6::zeros(); n],
            d_prime: vec![Vec6::zeros(); n],
            solution: vec![Vec6::zeros(); n],
        }
    }

    /// Solves the first `n` block rows by block Gaussian elimination (block Thomas). The caller
    /// scales the unknowns so that the blocks are O(1). Returns false when a pivot is singular
    /// or the solution is not finite.
    pub(crate) fn solve(&mut self, n: usize) -> bool {
        if n == 0 {
            return true;
        }
        let Some(inv) = inverse_by_schur(&self.diag[0]) else {
            return false;
        };
        self.c_prime[0] = inv * self.upper[0];
        self.d_prime[0] = inv * self.rhs[0];
        for b in 1..n {
            let l = &self.lower[b];
            let den = self.diag[b] - l * self.c_prime[b - 1];
            let Some(inv) = inverse_by_schur(&den) else {
                return false;
            };
            self.c_prime[b] = inv * self.upper[b];
            self.d_prime[b] = inv * (self.rhs[b] - l * self.d_prime[b - 1]);
        }
        self.solution[n - 1] = self.d_prime[n - 1];
        for b in (0..n - 1).rev() {
            self.solution[b] = self.d_prime[b] - self.c_prime[b] * self.solution[b + 1];
        }
        self.solution[..n]
            .iter()
            .all(|x| x.iter().all(|c| c.is_finite()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A random symmetric quasi-definite block-tridiagonal system: the block solve agrees with a
    /// dense LU solve to round-off.
    #[test]
    fn agrees_with_a_dense_solve() {
        let mut rng = crate::SeededRng::new(8);
        let n = 7;
        let mut sys = BlockTridiagonal6::with_rows(n);
        let dim = 6 * n;
        // Build the dense symmetric matrix first: A blocks SPD-ish, S blocks PSD.
        let mut dense = nalgebra::DMatrix::<f64>::zeros(dim, dim);
        for b in 0..n {
            for c in b.saturating_sub(1)..(b + 2).min(n) {
                if c < b {
                    continue;
                }
                let mut m = Mat6::from_fn(|_, _| rng.uniform(-0.3, 0.3));
                if c == b {
                    m = (m + m.transpose()) * 0.5;
                    for k in 0..3 {
                        m[(k, k)] += 3.0;
                        m[(k + 3, k + 3)] -= 3.0;
                    }
                } else {
                    // Off-diagonal coupling keeps the sign structure: A-A and S-S blocks small.
                    m *= 0.5;
                }
                dense.view_mut((6 * b, 6 * c), (6, 6)).copy_from(&m);
                dense
                    .view_mut((6 * c, 6 * b), (6, 6))
                    .copy_from(&m.transpose());
            }
        }
        let rhs = nalgebra::DVector::<f64>::from_fn(dim, |_, _| rng.uniform(-1.0, 1.0));
        for b in 0..n {
            sys.diag[b] = dense.fixed_view::<6, 6>(6 * b, 6 * b).into_owned();
            if b > 0 {
                sys.lower[b] = dense.fixed_view::<6, 6>(6 * b, 6 * (b - 1)).into_owned();
            }
            if b + 1 < n {
                sys.upper[b] = dense.fixed_view::<6, 6>(6 * b, 6 * (b + 1)).into_owned();
            }
            sys.rhs[b] = rhs.fixed_rows::<6>(6 * b).into_owned();
        }
        assert!(sys.solve(n));
        let x = dense.lu().solve(&rhs).unwrap();
        for b in 0..n {
            let err = (sys.solution[b] - x.fixed_rows::<6>(6 * b)).amax();
            assert!(err < 1e-12, "block {b}: {err:e}");
        }
    }
}
