//! The points of a fibre as a polyline: first end, the joints, last end.

use fiberfoam_core::{Cloud, Error, Vec3};

/// One fibre as N+1 points (N segments) with per-point values.
#[derive(Clone, Debug, PartialEq)]
pub struct FiberPoints {
    /// First end, the N-1 joints, last end, m.
    pub positions: Vec<Vec3>,
    /// Velocity of each point, m/s: the rigid-body velocity `v + omega x r` of the segment(s)
    /// the point belongs to, averaged over the two segments at a joint.
    pub velocities: Vec<Vec3>,
    /// Arc length from the first end, m.
    pub arc_length: Vec<f64>,
    /// Deviation of the joint's bend from equilibrium, rad; 0 at the two ends.
    pub bend_angle: Vec<f64>,
    /// Deviation of the joint's twist from equilibrium, rad (signed); 0 at the two ends.
    pub twist_angle: Vec<f64>,
    /// Diameter at the point, m (mean of the two segments at a joint).
    pub diameter: Vec<f64>,
    /// Bending moment at the point, N m (k_b times the bend; 0 at the two ends).
    pub bending_moment: Vec<f64>,
}

/// The polyline of fibre `fiber` of `cloud`.
///
/// A joint point is the mean of the two segment end points that meet there (they coincide for
/// an intact chain; their distance is what the length error sums).
pub fn fiber_points(cloud: &Cloud, fiber: usize) -> Result<FiberPoints, Error> {
    let states = cloud.segments(fiber)?;
    let lengths = cloud.segment_lengths(fiber)?;
    let diameters = cloud.segment_diameters(fiber)?;
    let joints = cloud.joint_deviations(fiber)?;
    let bending_moment = cloud.joint_bending_moments(fiber)?;
    let n = states.len();
    // Start and end point of each segment with their rigid-body velocities.
    let ends: Vec<[(Vec3, Vec3); 2]> = states
        .iter()
        .zip(lengths)
        .map(|(s, &l)| {
            let r = s.axis() * (0.5 * l);
            [
                (s.position - r, s.velocity - s.angular_velocity.cross(&r)),
                (s.position + r, s.velocity + s.angular_velocity.cross(&r)),
            ]
        })
        .collect();
    let mut out = FiberPoints {
        positions: Vec::with_capacity(n + 1),
        velocities: Vec::with_capacity(n + 1),
        arc_length: Vec::with_capacity(n + 1),
        bend_angle: Vec::with_capacity(n + 1),
        twist_angle: Vec::with_capacity(n + 1),
        diameter: Vec::with_capacity(n + 1),
        bending_moment,
    };
    if n == 0 {
        out.bending_moment.clear();
        return Ok(out);
    }
    let mut arc = 0.0;
    for p in 0..=n {
        let (x, v, d, (bend, twist)) = if p == 0 {
            (ends[0][0].0, ends[0][0].1, diameters[0], (0.0, 0.0))
        } else if p == n {
            (
                ends[n - 1][1].0,
                ends[n - 1][1].1,
                diameters[n - 1],
                (0.0, 0.0),
            )
        } else {
            let (a, b) = (ends[p - 1][1], ends[p][0]);
            (
                0.5 * (a.0 + b.0),
                0.5 * (a.1 + b.1),
                0.5 * (diameters[p - 1] + diameters[p]),
                joints[p - 1],
            )
        };
        if p > 0 {
            arc += lengths[p - 1];
        }
        out.positions.push(x);
        out.velocities.push(v);
        out.arc_length.push(arc);
        out.bend_angle.push(bend);
        out.twist_angle.push(twist);
        out.diameter.push(d);
    }
    Ok(out)
}
