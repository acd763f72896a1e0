//! A small dense linear complementarity problem solved directly: the frictionless contacts of
//! one group on their measured Delassus block (`delassus.rs`).
//!
//! The problem: find `f >= 0` with `r = q + W f >= 0` and `f_k r_k = 0` for every k, W the
//! group's n x n block (n small). W is the contacts' normal mobility `J M J^T`, M the fibres'
//! mobility over the step (positive definite: the step dissipates), so W is positive
//! semi-definite; it is singular or nearly so for nearly dependent contacts (two points of one
//! joint on one segment, the three points of a nearly parallel pair), where the
//! projected-gradient passes crawl along the near null space. And
//! it is measured (finite differences of the fibre step, which is only nearly linear and not
//! exactly reciprocal): in the benchmark's box its entries are unsymmetric by up to about 1 %
//! of the largest diagonal entry, while its symmetric part stays positive semi-definite (the
//! smallest eigenvalue of the blocks solved was above -3e-16 of the largest diagonal entry,
//! and below 1e-10 of it in 20 of 4066 solves: dependent contacts).
//!
//! # The method
//!
//! Murty's least-index principal pivoting (Murty 1974; Cottle, Pang & Stone, The Linear
//! Complementarity Problem, 4.2): a guess of the active set A (the contacts that carry force)
//! gives `f_A = -W_AA^-1 q_A`, `f` zero elsewhere; if some `f_k < 0` (k in A) or some
//! `r_k < 0` (k not in A), the one of least index changes sides, and again. For a P-matrix
//! (every principal minor positive) this ends in finitely many pivots from any start; a
//! matrix whose symmetric part is positive definite is one (`x.Wx > 0`: the unsymmetric part
//! does not enter). So the pivoting runs on `W + eps I`, with `eps` a millionth of W's
//! largest diagonal entry: its symmetric part then is positive definite by a margin ten
//! orders above the round-off seen, and the blocks `W_AA + eps I` are solved with a
//! condition number of about a million times n at most (relative errors near 1e-9).
//!
//! The regularisation is then taken off by the proximal point iteration: the problem with
//! `W + eps I` and `q - eps f_m` (f_m the solution before) has a solution `f_{m+1}` whose
//! residual for the problem wanted is `r = r_eps - eps (f_{m+1} - f_m)`: complementarity holds
//! for `r_eps` exactly, so the true residual is off by at most `eps |f_{m+1} - f_m|`, and the
//! iteration goes on until that is below `accuracy` (one iteration in the benchmark). Its fixed
//! points are the solutions of the problem wanted, and it converges to one (Rockafellar 1976,
//! for a monotone problem as this is). For a singular W (dependent contacts) there are many;
//! the proximal term keeps the answer near the start (the forces of the step before, or of
//! the last anchoring), so dependent contacts keep about the split they had: a well-defined
//! answer where the plain problem has none.
//!
//! Columns of W are asked for (`column`) only for the contacts that ever carry force: a
//! contact that stays open costs no measured response, as in the projected-gradient passes.

/// Pivots of one principal-pivoting solve before giving up, per contact and in all: from the
/// warm start a few per contact are enough (the bound is finite for a P-matrix but may be
/// exponential in n; a solve that hits this falls back to the projected-gradient passes).
const MAX_PIVOTS_PER_CONTACT: usize = 10;
const MAX_PIVOTS: usize = 100;

/// Proximal iterations before giving up.
const MAX_PROXIMAL: usize = 50;

/// The regularisation, relative to W's largest diagonal entry (module docs).
const REGULARISATION: f64 = 1e-6;

/// Writes column j of W into its second argument.
pub(crate) type ColumnOf<'a, E> = dyn FnMut(usize, &mut [f64]) -> Result<(), E> + 'a;

/// The columns of W, asked for when first needed.
struct Columns<'a, E> {
    n: usize,
    /// Column j at `w[j * n..(j + 1) * n]`, valid when `have[j]`.
    w: Vec<f64>,
    have: Vec<bool>,
    column: &'a mut ColumnOf<'a, E>,
}

impl<E> Columns<'_, E> {
    fn get(&mut self, j: usize) -> Result<&[f64], E> {
        let n = self.n;
        if !self.have[j] {
            (self.column)(j, &mut self.w[j * n..(j + 1) * n])?;
            self.have[j] = true;
        }
        Ok(&self.w[j * n..(j + 1) * n])
    }
}

/// Solves `a x = b` in place (a row-major m x m, overwritten) by Gaussian elimination with
/// partial pivoting; false when a pivot vanishes.
fn solve_dense(a: &mut [f64], b: &mut [f64], m: usize) -> bool {
    for c in 0..m {
        let p = (c..m)
            .max_by(|&i, &j| a[i * m + c].abs().total_cmp(&a[j * m + c].abs()))
            .expect("a row");
        if a[p * m + c] == 0.0 || !a[p * m + c].is_finite() {
            return false;
        }
        if p != c {
            for k in 0..m {
                a.swap(p * m + k, c * m + k);
            }
            b.swap(p, c);
        }
        for i in c + 1..m {
            let l = a[i * m + c] / a[c * m + c];
            if l != 0.0 {
                for k in c..m {
                    a[i * m + k] -= l * a[c * m + k];
                }
                b[i] -= l * b[c];
            }
        }
    }
    for c in (0..m).rev() {
        let mut v = b[c];
        for k in c + 1..m {
            v -= a[c * m + k] * b[k];
        }
        b[c] = v / a[c * m + c];
    }
    true
}

/// One principal-pivoting solve of the problem with `W + eps I` and `q` (module docs), from
/// the active set `active`; `f` and `r` its solution and residual. Ok(false) when it did not
/// end within its pivots or met a singular block.
fn pivot<E>(
    cols: &mut Columns<E>,
    q: &[f64],
    eps: f64,
    slack: f64,
    active: &mut [bool],
    f: &mut [f64],
    r: &mut [f64],
) -> Result<bool, E> {
    let n = q.len();
    let mut a = Vec::with_capacity(n * n);
    let mut rhs = Vec::with_capacity(n);
    let mut set = Vec::with_capacity(n);
    for _ in 0..MAX_PIVOTS + MAX_PIVOTS_PER_CONTACT * n {
        set.clear();
        set.extend((0..n).filter(|&k| active[k]));
        let m = set.len();
        a.clear();
        a.resize(m * m, 0.0);
        rhs.clear();
        for (i, &k) in set.iter().enumerate() {
            rhs.push(-q[k]);
            a[i * m + i] += eps;
        }
        for (jj, &j) in set.iter().enumerate() {
            let col = cols.get(j)?;
            for (i, &k) in set.iter().enumerate() {
                a[i * m + jj] += col[k];
            }
        }
        if !solve_dense(&mut a, &mut rhs, m) {
            return Ok(false);
        }
        f.fill(0.0);
        for (i, &k) in set.iter().enumerate() {
            f[k] = rhs[i];
        }
        r.copy_from_slice(q);
        for &j in &set {
            let col = cols.get(j)?;
            for k in 0..n {
                r[k] += col[k] * f[j];
            }
            r[j] += eps * f[j];
        }
        // The least index that breaks the complementarity changes sides.
        match (0..n).find(|&k| if active[k] { f[k] < 0.0 } else { r[k] < -slack }) {
            None => return Ok(true),
            Some(k) => active[k] = !active[k],
        }
    }
    Ok(false)
}

/// Solves the frictionless contact problem `f >= 0`, `q + W f >= 0`, complementary (module
/// docs) to within `accuracy` in the residual: `f` the start (the forces now) and the answer.
/// `column(j, out)` writes W's column j. Ok(false) when the pivoting failed (`f` unchanged).
pub(crate) fn solve<E>(
    q: &[f64],
    f: &mut [f64],
    accuracy: f64,
    column: &mut ColumnOf<'_, E>,
) -> Result<bool, E> {
    let n = q.len();
    let mut cols = Columns {
        n,
        w: vec![0.0; n * n],
        have: vec![false; n],
        column,
    };
    // W's largest diagonal entry, over the columns the start needs.
    let mut scale = 0.0f64;
    for j in (0..n).filter(|&j| f[j] > 0.0) {
        scale = scale.max(cols.get(j)?[j]);
    }
    if scale <= 0.0 {
        // Nothing carries force yet: a column of a closed contact gives the scale.
        match (0..n).find(|&k| q[k] < 0.0) {
            None => {
                // Every gap open at zero force: the answer.
                f.fill(0.0);
                return Ok(true);
            }
            Some(j) => scale = cols.get(j)?[j],
        }
    }
    if !(scale > 0.0 && scale.is_finite()) {
        return Ok(false);
    }
    let eps = REGULARISATION * scale;
    let mut active: Vec<bool> = f.iter().map(|&x| x > 0.0).collect();
    let mut previous: Vec<f64> = f.to_vec();
    let mut shifted = vec![0.0; n];
    let mut next = vec![0.0; n];
    let mut r = vec![0.0; n];
    for _ in 0..MAX_PROXIMAL {
        for k in 0..n {
            shifted[k] = q[k] - eps * previous[k];
        }
        // The slack, a hundredth of the accuracy, keeps round-off in r from flipping an
        // open contact in and out.
        if !pivot(
            &mut cols,
            &shifted,
            eps,
            0.01 * accuracy,
            &mut active,
            &mut next,
            &mut r,
        )? {
            return Ok(false);
        }
        let change = next
            .iter()
            .zip(&previous)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        previous.copy_from_slice(&next);
        if eps * change <= accuracy {
            f.copy_from_slice(&next);
            return Ok(true);
        }
    }
    Ok(false)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(w: &[f64], q: &[f64], f: &mut [f64]) -> bool {
        let n = q.len();
        let mut col = |j: usize, out: &mut [f64]| -> Result<(), ()> {
            out.copy_from_slice(&w[j * n..(j + 1) * n]);
            Ok(())
        };
        solve(q, f, 1e-12, &mut col).unwrap()
    }

    fn residual(w: &[f64], q: &[f64], f: &[f64]) -> Vec<f64> {
        let n = q.len();
        (0..n)
            .map(|k| q[k] + (0..n).map(|j| w[j * n + k] * f[j]).sum::<f64>())
            .collect()
    }

    #[test]
    fn positive_definite_problem_is_solved_exactly() {
        // Column-major 3 x 3, symmetric positive definite.
        let w = [4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0];
        let q = [-1.0, 0.5, -2.0];
        let mut f = [0.0; 3];
        assert!(run(&w, &q, &mut f));
        let r = residual(&w, &q, &f);
        for k in 0..3 {
            assert!(f[k] >= 0.0 && r[k] >= -1e-10 && (f[k] * r[k]).abs() <= 1e-10);
        }
        assert_eq!(f[1], 0.0);
    }

    #[test]
    fn dependent_contacts_share_the_load_and_close_the_gap() {
        // Two identical contacts (W singular): any split of the force closes both gaps; from
        // equal forces the split stays equal.
        let w = [1.0, 1.0, 1.0, 1.0];
        let q = [-1.0, -1.0];
        let mut f = [0.1, 0.1];
        assert!(run(&w, &q, &mut f));
        let r = residual(&w, &q, &f);
        assert!(r.iter().all(|x| x.abs() <= 1e-10), "{r:?}");
        assert!((f[0] - f[1]).abs() <= 1e-9, "{f:?}");
        // Nearly dependent, from rest.
        let w = [1.0, 1.0 - 1e-9, 1.0 - 1e-9, 1.0];
        let mut f = [0.0, 0.0];
        assert!(run(&w, &q, &mut f));
        let r = residual(&w, &q, &f);
        assert!(r.iter().all(|x| x.abs() <= 1e-10), "{r:?}");
        assert!(f.iter().all(|&x| x >= 0.0));
    }
}
