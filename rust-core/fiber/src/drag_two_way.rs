//! The drag of a segment under two-way coupling: slender-body theory's local resistance out to
//! the radius beyond which the mesh flow carries the fibre's own disturbance.
//!
//! # The double counting
//! With [`crate::Hydrodynamics::SlenderBody`] each segment feels the drag per length of the whole
//! fibre, `zeta_perp = 4 pi eta / (ln 2r + 0.193)`, `zeta_par = 2 pi eta / (ln 2r - 0.807)`
//! (`drag_slender_body.rs`), relative to the UNDISTURBED flow. The logarithm is the fibre's
//! interaction with itself: the velocity its own line of force induces at its surface, from the
//! radius a = d/2 out to the fibre's length. Under two-way coupling the segment samples the MESH
//! velocity instead, and the mesh flow already holds the fibre's disturbance, smoothed over the
//! spreading's scale. Counted again by the drag law, the fibre's self-interaction above that
//! scale is there twice: the fibre moves with too little resistance, by more the finer the mesh
//! (a settling fibre 1.19 x its one-way speed at L/dx = 2, 1.34 x at L/dx = 4, measured).
//!
//! # A drag consistent with the spreading
//! The mesh's answer to the fibre's forces is the flow of a regularised line of force: each
//! force spread over a blob of width sigma. At its own centre such a line moves like a rigid
//! circular cylinder of radius `R` carrying the same force per length. For a Gaussian blob,
//! `R = sqrt(2) exp(-gamma/2) sigma = 1.0597 sigma` (gamma Euler's constant), across the line and
//! along it alike: in a periodic square array of period lp both a rigid cylinder of radius a and
//! a Gaussian line move, relative to the mean, at `f/(4 pi eta) (ln(lp/a) - 1.3105)` across and
//! twice that along (Hasimoto 1959; Drummond & Tahir 1984), with a replaced by R for the line
//! (lattice sums over Gaussian lines of widths lp/25 to lp/100 converge to 1.0594 sigma).
//! The fibre, radius a, moves relative to the fluid at its own surface as that cylinder moves
//! relative to the fluid at radius R, plus what the fluid between a and R gives. For an infinite
//! cylinder (two-dimensional Stokes flow) that difference is exact:
//! ```text
//! v - u_mesh = f_perp ln(R/a) / (4 pi eta) + f_par ln(R/a) / (2 pi eta)
//! zeta_perp = 4 pi eta / ln(R/a),   zeta_par = 2 pi eta / ln(R/a)      (N s/m2)
//! ```
//! Everything beyond R, the end effects of a finite fibre included, is the mesh flow's.
//!
//! # R on a mesh
//! The discrete kernel (the cellPoint spreading of each segment's force at its centre, the
//! finite-volume Stokes operator, the cellPoint interpolation back) is not a Gaussian, so R is
//! measured, once, for the line itself: a straight fibre as long as a periodic box of cubic
//! cells (with its images an infinite line), settling across and along its axis with pisoFoam,
//! one-way and two-way; the difference of its speeds less the fluid's mean is the mesh's
//! velocity on the line, and the periodic array's formula above turns it into R
//! (`tools/calibrate-spreading.sh`). Averaged over where the line crosses the cells,
//! `R = SPREADING_RADIUS_ACROSS_PER_CELL * dx` across and `SPREADING_RADIUS_ALONG_PER_CELL * dx`
//! along (the table of the measurement is in docs/two-way.md).
//! A point force is no measure of it: a single point's self-mobility changes fourfold with its
//! place in a cell (at a cell centre the cellPoint weights put all of it on the cell value),
//! which a line of forces closer than a cell does not see. The adapter gives each fibre the cell
//! size `dx = V^(1/3)`, V the volume of its middle segment's cell.
//!
//! # When it holds
//! - `d` well below dx: `ln(R/a)` is the log of a resolved scale ratio.
//!   [`check_two_way_cell_size`] asks `R >= e a` (the local log at least 1); a thicker fibre is
//!   not slender on the mesh's scale.
//! - A Reynolds number on the spreading scale `rho |v - u| R / eta` well below 1: the inner flow
//!   is Stokes flow. Above it the inner region's resistance is Oseen's, not the log.
//! - A disturbance that has had time to build: the mesh flow needs `R^2 / nu` to carry the
//!   regularised line's disturbance. Earlier the mesh holds less of it and the fibre is slower
//!   than it should be (at the start of a run, or for a fibre that changes its motion faster).
//! - A fibre much longer than R (the mesh resolves its disturbance). Where the local resistance
//!   would be below the whole fibre's (R above 0.45 L along the axis, 1.2 L across) the whole
//!   fibre's is used: a fibre short on the mesh's scale is then a point force to the mesh, which
//!   adds at most a point's self-interaction, `F / (6 pi eta R_p)`, on top of the fibre's own.
//! - Segments no longer than about half a cell: each segment's force is spread at its centre,
//!   so segments longer than a cell make a row of point forces, not a line (the calibration
//!   uses 4 segments per cell; docs/two-way.md gives R at 2 and 1).
//! - Where the line crosses the cells: R is the mean over the offsets of a line in a cell's
//!   cross-section; a line through cell centres moves as R 15 % larger, one along the cell edges
//!   as R 15 % smaller. A fibre that crosses cells at many offsets averages them.
//! - Cubic cells: on stretched cells `V^(1/3)` is only a measure of the kernel's width.

use std::f64::consts::PI;

/// `R / dx` across the line: the outer radius of the two-way drag across a segment's axis per
/// cell size, measured on cubic cells (module docs, `tools/calibrate-spreading.sh`).
pub const SPREADING_RADIUS_ACROSS_PER_CELL: f64 = 0.652;

/// `R / dx` along the line (module docs).
pub const SPREADING_RADIUS_ALONG_PER_CELL: f64 = 0.741;

/// Drag per unit length of a segment of diameter `d` under two-way coupling in cells of size
/// `cell_size`: (across, along), N s/m2; never below `whole`, the whole fibre's (module docs).
pub(crate) fn local_drag_per_length(
    viscosity: f64,
    cell_size: f64,
    d: f64,
    whole: (f64, f64),
) -> (f64, f64) {
    let log = |per_cell: f64| (2.0 * per_cell * cell_size / d).ln();
    (
        (4.0 * PI * viscosity / log(SPREADING_RADIUS_ACROSS_PER_CELL)).max(whole.0),
        (2.0 * PI * viscosity / log(SPREADING_RADIUS_ALONG_PER_CELL)).max(whole.1),
    )
}

/// The smallest cell size (m) at which a fibre whose thickest segment has diameter `thickest`
/// takes the two-way drag: both outer radii at least e d/2, so that the local logarithm is at
/// least 1 (module docs).
pub fn least_two_way_cell_size(thickest: f64) -> f64 {
    std::f64::consts::E * 0.5 * thickest
        / SPREADING_RADIUS_ACROSS_PER_CELL.min(SPREADING_RADIUS_ALONG_PER_CELL)
}

/// Checks the cell size of a fibre whose thickest segment has diameter `thickest`, m.
pub fn check_two_way_cell_size(cell_size: f64, thickest: f64) -> Result<(), crate::Error> {
    let least = least_two_way_cell_size(thickest);
    if cell_size.is_finite() && cell_size >= least {
        Ok(())
    } else {
        Err(crate::Error::invalid(
            "two-way drag cell size",
            format!("{cell_size:e} m"),
            &format!(
                "a finite size >= {least:e} m (outer radii of e d/2 at least): a fibre this \
                 thick against its cells is not slender on the spreading's scale; use coarser \
                 cells or coupling oneWay"
            ),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_local_drag_is_the_cylinder_between_the_fibre_and_the_outer_radius() {
        let (eta, d, dx) = (1e-3, 2e-5, 5e-4);
        let (perp, par) = local_drag_per_length(eta, dx, d, (0.0, 0.0));
        let across = SPREADING_RADIUS_ACROSS_PER_CELL * dx / (0.5 * d);
        let along = SPREADING_RADIUS_ALONG_PER_CELL * dx / (0.5 * d);
        assert!((perp - 4.0 * PI * eta / across.ln()).abs() < 1e-15 * perp);
        assert!((par - 2.0 * PI * eta / along.ln()).abs() < 1e-15 * par);
    }

    #[test]
    fn a_fibre_short_on_the_spreading_scale_keeps_the_whole_fibre_drag() {
        let (eta, d, length) = (1e-3, 2e-5, 1e-3);
        let whole = crate::cylinder_drag_per_length(eta, length / d);
        // Cells of 20 L: the local law would be weaker than the whole fibre's in both directions.
        assert_eq!(local_drag_per_length(eta, 20.0 * length, d, whole), whole);
        // Cells of L/8: stronger in both.
        let fine = local_drag_per_length(eta, length / 8.0, d, whole);
        assert!(fine.0 > whole.0 && fine.1 > whole.1);
    }

    #[test]
    fn cells_too_small_for_the_fibre_are_refused() {
        let d = 2e-5;
        let least = least_two_way_cell_size(d);
        assert!(check_two_way_cell_size(least, d).is_ok());
        let e = check_two_way_cell_size(0.99 * least, d)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("two-way drag cell size") && e.contains("coupling oneWay"),
            "{e}"
        );
        assert!(check_two_way_cell_size(f64::NAN, d).is_err());
    }
}
