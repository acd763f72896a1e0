//! Where contacts are looked for: all of space, or a periodic box, sheared (Lees & Edwards,
//! J. Phys. C 5, 1972) when the flow is simple shear.
//!
//! The fibres keep their unbounded coordinates: in the linear shear `v = (g y, 0, 0)` a fibre
//! one box height `Ly` above another moves `g Ly` faster in x, which is exactly what a
//! Lees-Edwards image does, so the dynamics need no wrapping. Only the distances are taken
//! between minimum images: across the y faces an image is shifted in x by the offset
//! `g Ly t` (t the cloud time), then x, y and z are wrapped as usual.

use crate::{Error, Vec3};

/// `x.round()` (half away from zero, the sign of zero kept), without the library call that
/// `f64::round` is on the default x86-64 target: the minimum image takes three per pair and
/// they were a tenth of the contacts' search. Below 2^52 the truncation by a cast and
/// `x - trunc(x)` are exact; above, x is an integer already.
#[inline]
pub(crate) fn round(x: f64) -> f64 {
    if x.abs() < 4_503_599_627_370_496.0 {
        let t = x as i64 as f64;
        let d = x - t;
        let r = if d >= 0.5 {
            t + 1.0
        } else if d <= -0.5 {
            t - 1.0
        } else {
            t
        };
        r.copysign(x)
    } else {
        x.round()
    }
}

/// `x.floor()` without the library call `f64::floor` is on the default x86-64 target (as
/// [`round`]): the cell search wraps every centre into the box with three.
#[inline]
pub(crate) fn floor(x: f64) -> f64 {
    if x.abs() < 4_503_599_627_370_496.0 {
        let t = x as i64 as f64;
        if t > x {
            t - 1.0
        } else {
            t.copysign(x)
        }
    } else {
        x.floor()
    }
}

/// A periodic box for contacts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodicBox {
    /// Edge lengths Lx, Ly, Lz, m.
    pub size: Vec3,
    /// The shear rate g of a Lees-Edwards box, 1/s (v = (g y, 0, 0)); 0: a plain periodic box.
    pub shear_rate: f64,
}

/// All of space or a periodic box.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum ContactDomain {
    /// No images (the default).
    #[default]
    Unbounded,
    /// A periodic box, sheared or not.
    Periodic(PeriodicBox),
}

impl ContactDomain {
    /// Checks the box: finite positive edges, a finite shear rate.
    pub fn validate(&self) -> Result<(), Error> {
        if let ContactDomain::Periodic(b) = self {
            if !b.size.iter().all(|c| c.is_finite() && *c > 0.0) {
                return Err(Error::invalid(
                    "box.size",
                    format!("{:?}", b.size.as_slice()),
                    "three finite edge lengths > 0 m",
                ));
            }
            if !b.shear_rate.is_finite() {
                return Err(Error::invalid(
                    "box.shear_rate",
                    b.shear_rate,
                    "a finite shear rate, 1/s",
                ));
            }
        }
        Ok(())
    }

    /// The shortest edge of the box (infinite when unbounded), m.
    pub(crate) fn shortest_edge(&self) -> f64 {
        match self {
            ContactDomain::Unbounded => f64::INFINITY,
            ContactDomain::Periodic(b) => b.size.min(),
        }
    }

    /// The x shift of the image one box above at time `time`, wrapped into [0, Lx), m.
    pub(crate) fn shear_offset(&self, time: f64) -> f64 {
        match self {
            ContactDomain::Unbounded => 0.0,
            ContactDomain::Periodic(b) => (b.shear_rate * b.size.y * time).rem_euclid(b.size.x),
        }
    }

    /// The minimum image of the separation `r` at time `time` (module docs).
    pub fn minimum_image(&self, r: &Vec3, time: f64) -> Vec3 {
        match self {
            ContactDomain::Unbounded => *r,
            ContactDomain::Periodic(b) => {
                let mut r = *r;
                let ky = round(r.y / b.size.y);
                r.y -= ky * b.size.y;
                // The offset's remainder is a library call too; most pairs do not cross.
                if ky != 0.0 {
                    r.x -= ky * self.shear_offset(time);
                }
                r.x -= round(r.x / b.size.x) * b.size.x;
                r.z -= round(r.z / b.size.z) * b.size.z;
                r
            }
        }
    }

    /// How fast the minimum image of the raw separation `r` moves against `r` itself, m/s:
    /// an image `ky` boxes up or down is shifted by `ky g Ly t` in x, so the separation of the
    /// image changes by `-ky g Ly` per second more than the raw one. Zero unbounded and in a
    /// plain periodic box.
    pub fn image_velocity(&self, r: &Vec3) -> Vec3 {
        match self {
            ContactDomain::Periodic(b) if b.shear_rate != 0.0 => {
                let ky = round(r.y / b.size.y);
                Vec3::new(-ky * b.shear_rate * b.size.y, 0.0, 0.0)
            }
            _ => Vec3::zeros(),
        }
    }

    /// A point wrapped into the box [0, L) along every edge (its image there), m, `offset`
    /// the shear offset at its time (`shear_offset`: the same for every point, taken once for
    /// all of them). By floors without library calls; a tiny negative remainder that rounds
    /// to L is taken as 0.
    pub(crate) fn wrap(&self, x: &Vec3, offset: f64) -> Vec3 {
        match self {
            ContactDomain::Unbounded => *x,
            ContactDomain::Periodic(b) => {
                let mut x = *x;
                let ky = floor(x.y / b.size.y);
                x.y -= ky * b.size.y;
                x.x -= ky * offset;
                for k in 0..3 {
                    let l = b.size[k];
                    let mut r = x[k] - floor(x[k] / l) * l;
                    if r < 0.0 {
                        r += l;
                    }
                    if r >= l {
                        r = 0.0;
                    }
                    x[k] = r;
                }
                x
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{floor, round, ContactDomain, PeriodicBox};
    use crate::Vec3;

    /// A spread of magnitudes and fractions, both signs, and the edge cases of both.
    fn values() -> Vec<f64> {
        let mut values = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            -1.5,
            2.5,
            -2.5,
            0.49999999999999994,
            -0.49999999999999994,
            1e-300,
            -1e-300,
            4_503_599_627_370_495.5,
            -4_503_599_627_370_495.5,
            9.1e15,
            -9.1e15,
            1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        let mut x = 1.234_567e-3;
        while x < 1e17 {
            for f in [0.0, 0.25, 0.5, 0.75, 0.999_999_999_999] {
                values.push(x + f);
                values.push(-(x + f));
            }
            x *= 1.37;
        }
        values
    }

    #[test]
    fn floor_is_f64_floor() {
        for v in values() {
            assert_eq!(floor(v).to_bits(), v.floor().to_bits(), "{v:e}");
        }
        assert!(floor(f64::NAN).is_nan());
    }

    /// Wrapped points are within [0, L) along every edge and are images of the point: the
    /// point less whole boxes, an image across y shifted by the offset.
    #[test]
    fn wrapped_points_are_images_in_the_box() {
        let size = Vec3::new(3.0, 2.0, 5.0);
        let domain = ContactDomain::Periodic(PeriodicBox {
            size,
            shear_rate: 0.7,
        });
        let offset = domain.shear_offset(1.9);
        for (i, &v) in values().iter().filter(|v| v.abs() < 1e6).enumerate() {
            let x = Vec3::new(v, -0.37 * v + 1e-17 * i as f64, 1.1 * v - 5.0);
            let w = domain.wrap(&x, offset);
            for k in 0..3 {
                assert!((0.0..size[k]).contains(&w[k]), "{x:?} -> {w:?}");
            }
            let ky = ((x.y - w.y) / size.y).round();
            let dx = (x.x - ky * offset - w.x) / size.x;
            let dz = (x.z - w.z) / size.z;
            let tol = 1e-9 * (1.0 + v.abs());
            assert!((dx - dx.round()).abs() < tol, "{x:?} -> {w:?}");
            assert!((dz - dz.round()).abs() < tol, "{x:?} -> {w:?}");
        }
    }

    #[test]
    fn round_is_f64_round() {
        for v in values() {
            assert_eq!(round(v).to_bits(), v.round().to_bits(), "{v:e}");
        }
        assert!(round(f64::NAN).is_nan());
    }
}
