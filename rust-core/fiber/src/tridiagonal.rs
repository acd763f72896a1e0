//! Block-tridiagonal solve (3x3 blocks) of the connectivity system, O(N).

use crate::{Mat3, Vec3};

/// Storage for a block-tridiagonal system `lower_k x_{k-1} + diag_k x_k + upper_k x_{k+1} = rhs_k`,
/// resized (never shrunk) between steps so a step allocates nothing.
#[derive(Clone, Debug, Default)]
pub(crate) struct BlockTridiagonal {
    pub lower: Vec<Mat3>,
    pub diag: Vec<Mat3>,
    pub upper: Vec<Mat3>,
    pub rhs: Vec<Vec3>,
    c_prime: Vec<Mat3>,
    d_prime: Vec<Vec3>,
    pub solution: Vec<Vec3>,
}

impl BlockTridiagonal {
    pub(crate) fn with_rows(n: usize) -> Self {
        BlockTridiagonal {
            lower: vec![Mat3::zeros(); n],
            diag: vec![Mat3::zeros(); n],
            upper: vec![Mat3::zeros(); n],
            rhs: vec![Vec3::zeros(); n],
            c_prime: vec![Mat3::zeros(); n],
            d_prime: vec![Vec3::zeros(); n],
            solution: vec![Vec3::zeros(); n],
        }
    }

    /// Scales the first `n` rows to a dimensionless system (divided by the mean diagonal, so
    /// the blocks are O(1)), adds Tikhonov regularisation `epsilon I` to the diagonal, and
    /// solves by block Gaussian elimination without pivoting (the system is a Schur complement
    /// `J M^-1 J^T` of a positive definite mobility, so no pivoting is needed). Returns false
    /// when a pivot block is singular.
    pub(crate) fn solve(&mut self, n: usize, epsilon: f64) -> bool {
        if n == 0 {
            return true;
        }
        let mut scale = 0.0;
        for d in &self.diag[..n] {
            scale += d.trace();
        }
        scale /= 3.0 * n as f64;
        if !(scale.is_finite() && scale > 0.0) {
            return false;
        }
        let inv_scale = 1.0 / scale;
        let reg = Mat3::from_diagonal_element(epsilon);
        let lower = &self.lower;
        let diag = &self.diag;
        let upper = &self.upper;
        let rhs = &self.rhs;
        let Some(inv) = (diag[0] * inv_scale + reg).try_inverse() else {
            return false;
        };
        self.c_prime[0] = inv * upper[0] * inv_scale;
        self.d_prime[0] = inv * rhs[0] * inv_scale;
        for k in 1..n {
            let l = lower[k] * inv_scale;
            let den = diag[k] * inv_scale + reg - l * self.c_prime[k - 1];
            let Some(inv) = den.try_inverse() else {
                return false;
            };
            self.c_prime[k] = inv * upper[k] * inv_scale;
            self.d_prime[k] = inv * (rhs[k] * inv_scale - l * self.d_prime[k - 1]);
        }
        self.solution[n - 1] = self.d_prime[n - 1];
        for k in (0..n - 1).rev() {
            self.solution[k] = self.d_prime[k] - self.c_prime[k] * self.solution[k + 1];
        }
        true
    }
}

/// A scalar tridiagonal system `lower_k x_{k-1} + diag_k x_k + upper_k x_{k+1} = rhs_k`.
#[derive(Clone, Debug, Default)]
pub(crate) struct ScalarTridiagonal {
    pub lower: Vec<f64>,
    pub diag: Vec<f64>,
    pub upper: Vec<f64>,
    pub rhs: Vec<f64>,
    c_prime: Vec<f64>,
    pub solution: Vec<f64>,
}

impl ScalarTridiagonal {
    pub(crate) fn with_rows(n: usize) -> Self {
        ScalarTridiagonal {
            lower: vec![0.0; n],
            diag: vec![0.0; n],
            upper: vec![0.0; n],
            rhs: vec![0.0; n],
            c_prime: vec![0.0; n],
            solution: vec![0.0; n],
        }
    }

    /// Thomas' algorithm on the first `n` rows; the systems solved here are diagonally
    /// dominant, so no pivoting is needed. Returns false on a zero pivot.
    pub(crate) fn solve(&mut self, n: usize) -> bool {
        if n == 0 {
            return true;
        }
        if self.diag[0] == 0.0 {
            return false;
        }
        // One division per row: the recurrence is latency-bound on it.
        let inv = 1.0 / self.diag[0];
        self.c_prime[0] = self.upper[0] * inv;
        self.solution[0] = self.rhs[0] * inv;
        for k in 1..n {
            let den = self.diag[k] - self.lower[k] * self.c_prime[k - 1];
            if den == 0.0 {
                return false;
            }
            let inv = 1.0 / den;
            self.c_prime[k] = self.upper[k] * inv;
            self.solution[k] = (self.rhs[k] - self.lower[k] * self.solution[k - 1]) * inv;
        }
        for k in (0..n - 1).rev() {
            self.solution[k] -= self.c_prime[k] * self.solution[k + 1];
        }
        true
    }
}
