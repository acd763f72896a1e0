//! Tests of the exported functions, called as a C caller would.
//!
//! Longer than the project's 700 lines: one test group per exported function, with the
//! helpers they share; split, the helpers would be written twice.

use std::ffi::{c_char, CStr};
use std::ptr::{null, null_mut};

use crate::fiberfoam_status::*;
use crate::*;

/// A cloud and its fibres, freed on drop.
struct Owned(*mut fiberfoam_cloud);

impl Drop for Owned {
    fn drop(&mut self) {
        unsafe { fiberfoam_cloud_free(self.0) };
    }
}

fn cloud_params() -> fiberfoam_cloud_params {
    let mut p = fiberfoam_cloud_params::default();
    assert_eq!(
        unsafe { fiberfoam_cloud_params_default(&mut p) },
        FIBERFOAM_OK
    );
    p
}

/// A fibre of 4 segments (aspect ratio 5 each), 1 mm long, along `direction`.
fn fiber_params(direction: [f64; 3], centre: [f64; 3]) -> fiberfoam_fiber_params {
    let mut p = fiberfoam_fiber_params::default();
    assert_eq!(
        unsafe { fiberfoam_fiber_params_default(&mut p) },
        FIBERFOAM_OK
    );
    p.segments = 4;
    p.length = 1e-3;
    p.diameter = 5e-5;
    p.youngs_modulus = 1e6;
    p.direction = direction;
    p.centre = centre;
    p
}

fn new_cloud(params: &fiberfoam_cloud_params) -> Owned {
    let mut c = null_mut();
    assert_eq!(unsafe { fiberfoam_cloud_new(params, &mut c) }, FIBERFOAM_OK);
    assert!(!c.is_null());
    Owned(c)
}

fn add(cloud: &Owned, p: &fiberfoam_fiber_params) -> usize {
    let mut f = usize::MAX;
    let st = unsafe { fiberfoam_cloud_add_fiber(cloud.0, p, &mut f) };
    assert_eq!(st, FIBERFOAM_OK, "{}", last_error(cloud));
    f
}

fn last_error(cloud: &Owned) -> String {
    let mut buf = [0 as c_char; 512];
    let mut n = usize::MAX;
    let st = unsafe { fiberfoam_cloud_last_error(cloud.0, buf.as_mut_ptr(), buf.len(), &mut n) };
    assert_eq!(st, FIBERFOAM_OK);
    let s = unsafe { CStr::from_ptr(buf.as_ptr()) }
        .to_str()
        .unwrap()
        .to_string();
    assert_eq!(s.len(), n);
    s
}

fn thread_error() -> String {
    let mut buf = [0 as c_char; 512];
    let mut n = usize::MAX;
    assert_eq!(
        unsafe { fiberfoam_last_error(buf.as_mut_ptr(), buf.len(), &mut n) },
        FIBERFOAM_OK
    );
    let s = unsafe { CStr::from_ptr(buf.as_ptr()) }
        .to_str()
        .unwrap()
        .to_string();
    assert_eq!(s.len(), n);
    s
}

fn segment_count(cloud: &Owned) -> usize {
    let mut n = usize::MAX;
    assert_eq!(
        unsafe { fiberfoam_cloud_segment_count(cloud.0, &mut n) },
        FIBERFOAM_OK
    );
    n
}

fn states(cloud: &Owned) -> Vec<fiberfoam_segment_state> {
    let n = segment_count(cloud);
    let mut s = vec![fiberfoam_segment_state::default(); n];
    let st = unsafe { fiberfoam_cloud_segment_states(cloud.0, s.as_mut_ptr(), n) };
    assert_eq!(st, FIBERFOAM_OK, "{}", last_error(cloud));
    s
}

/// Simple shear `U = (rate y, 0, 0)` sampled at the current centres, in OpenFOAM's convention:
/// `grad(U)_yx = dU_x/dy = rate`, i.e. component 3 of the row-major tensor.
fn shear_inputs(cloud: &Owned, rate: f64) -> (Vec<f64>, Vec<f64>) {
    let n = segment_count(cloud);
    let mut centres = vec![0.0; 3 * n];
    let st = unsafe { fiberfoam_cloud_segment_centres(cloud.0, centres.as_mut_ptr(), 3 * n) };
    assert_eq!(st, FIBERFOAM_OK);
    let mut velocity = vec![0.0; 3 * n];
    let mut grad_u = vec![0.0; 9 * n];
    for s in 0..n {
        velocity[3 * s] = rate * centres[3 * s + 1];
        grad_u[9 * s + 3] = rate;
    }
    (velocity, grad_u)
}

fn step(cloud: &Owned, dt: f64, v: &[f64], g: &[f64]) -> (fiberfoam_status, fiberfoam_step_report) {
    let mut r = fiberfoam_step_report::default();
    let st = unsafe {
        fiberfoam_cloud_step(
            cloud.0,
            dt,
            v.as_ptr(),
            v.len(),
            g.as_ptr(),
            g.len(),
            &mut r,
        )
    };
    (st, r)
}

fn end_to_end(cloud: &Owned, fiber: usize) -> [f64; 3] {
    let mut d = fiberfoam_fiber_diagnostics::default();
    let st = unsafe { fiberfoam_cloud_fiber_diagnostics(cloud.0, fiber, &mut d) };
    assert_eq!(st, FIBERFOAM_OK);
    d.end_to_end
}

#[test]
fn create_and_free() {
    let c = new_cloud(&cloud_params());
    assert_eq!(segment_count(&c), 0);
    let mut n = usize::MAX;
    assert_eq!(
        unsafe { fiberfoam_cloud_fiber_count(c.0, &mut n) },
        FIBERFOAM_OK
    );
    assert_eq!(n, 0);
    assert_eq!(last_error(&c), "");
    drop(c);
    // NULL is accepted.
    unsafe { fiberfoam_cloud_free(null_mut()) };
}

#[test]
fn defaults_are_the_core_defaults() {
    let p = cloud_params();
    assert_eq!(p.to_core().unwrap(), fiberfoam_core::CloudParams::default());
    let f = fiber_params([1.0, 0.0, 0.0], [0.0; 3]);
    let spec = f.to_core().unwrap();
    let mut expected = fiberfoam_core::FiberSpec::straight(4, 1e-3, 5e-5);
    expected.youngs_modulus = 1e6;
    assert_eq!(spec, expected);
    let d = fiberfoam_fiber_params::default();
    assert_eq!((d.segments, d.length, d.diameter), (0, 0.0, 0.0));
    assert_eq!((d.density, d.youngs_modulus), (1380.0, 2e9));
}

#[test]
fn null_pointers_are_reported() {
    let p = cloud_params();
    // Functions without a handle report in the thread slot.
    assert_eq!(
        unsafe { fiberfoam_cloud_params_default(null_mut()) },
        FIBERFOAM_NULL_POINTER
    );
    assert!(thread_error().contains("params_out"), "{}", thread_error());
    assert_eq!(
        unsafe { fiberfoam_fiber_params_default(null_mut()) },
        FIBERFOAM_NULL_POINTER
    );
    let mut c = null_mut();
    assert_eq!(
        unsafe { fiberfoam_cloud_new(null(), &mut c) },
        FIBERFOAM_NULL_POINTER
    );
    assert!(thread_error().contains("'params'"), "{}", thread_error());
    assert!(c.is_null());
    assert_eq!(
        unsafe { fiberfoam_cloud_new(&p, null_mut()) },
        FIBERFOAM_NULL_POINTER
    );
    assert!(thread_error().contains("cloud_out"), "{}", thread_error());

    // A NULL handle, for every function that takes one.
    let f = fiber_params([1.0, 0.0, 0.0], [0.0; 3]);
    let (mut n, mut active, mut t) = (0usize, 0i32, 0.0f64);
    let mut buf = [0 as c_char; 8];
    let nc: *mut fiberfoam_cloud = null_mut();
    let statuses = unsafe {
        [
            fiberfoam_cloud_add_fiber(nc, &f, &mut n),
            fiberfoam_cloud_fiber_count(nc, &mut n),
            fiberfoam_cloud_segment_count(nc, &mut n),
            fiberfoam_cloud_fiber_active(nc, 0, &mut active),
            fiberfoam_cloud_deactivate_fiber(nc, 0),
            fiberfoam_cloud_time(nc, &mut t),
            fiberfoam_cloud_set_time(nc, 1.0),
            fiberfoam_cloud_segment_centres(nc, null_mut(), 0),
            fiberfoam_cloud_step(nc, 1.0, null(), 0, null(), 0, null_mut()),
            fiberfoam_cloud_segment_states(nc, null_mut(), 0),
            fiberfoam_cloud_restore_fiber(nc, 0, null(), 0),
            fiberfoam_cloud_fiber_diagnostics(nc, 0, null_mut()),
            fiberfoam_cloud_time_step_limits(nc, 0, null_mut()),
            fiberfoam_cloud_write_vtk(nc, c"d".as_ptr(), c"n".as_ptr(), 0.0),
            fiberfoam_cloud_last_error(nc, buf.as_mut_ptr(), buf.len(), &mut n),
        ]
    };
    for (i, st) in statuses.iter().enumerate() {
        assert_eq!(*st, FIBERFOAM_NULL_POINTER, "function {i}");
    }
    assert_eq!(thread_error(), "argument 'cloud' is NULL");

    // NULL outputs on a live handle are reported on the handle.
    let c = new_cloud(&p);
    let f0 = add(&c, &f);
    type Call<'a> = Box<dyn Fn() -> fiberfoam_status + 'a>;
    let (cc, cp) = (c.0, &f as *const fiberfoam_fiber_params);
    let cases: Vec<(Call, &str)> = unsafe {
        vec![
            (
                Box::new(|| fiberfoam_cloud_add_fiber(cc, null(), &mut 0)),
                "params",
            ),
            (
                Box::new(|| fiberfoam_cloud_add_fiber(cc, cp, null_mut())),
                "fiber_out",
            ),
            (
                Box::new(|| fiberfoam_cloud_fiber_count(cc, null_mut())),
                "count_out",
            ),
            (
                Box::new(|| fiberfoam_cloud_segment_count(cc, null_mut())),
                "count_out",
            ),
            (
                Box::new(|| fiberfoam_cloud_fiber_active(cc, f0, null_mut())),
                "active_out",
            ),
            (
                Box::new(|| fiberfoam_cloud_time(cc, null_mut())),
                "time_out",
            ),
            (
                Box::new(|| fiberfoam_cloud_segment_centres(cc, null_mut(), 12)),
                "centres",
            ),
            (
                Box::new(|| fiberfoam_cloud_step(cc, 1e-3, null(), 12, null(), 36, null_mut())),
                "velocity",
            ),
            (
                Box::new(|| {
                    let v = [0.0; 12];
                    fiberfoam_cloud_step(cc, 1e-3, v.as_ptr(), 12, null(), 36, null_mut())
                }),
                "grad_u",
            ),
            (
                Box::new(|| fiberfoam_cloud_segment_states(cc, null_mut(), 4)),
                "states",
            ),
            (
                Box::new(|| fiberfoam_cloud_restore_fiber(cc, f0, null(), 4)),
                "states",
            ),
            (
                Box::new(|| fiberfoam_cloud_fiber_diagnostics(cc, f0, null_mut())),
                "diagnostics_out",
            ),
            (
                Box::new(|| fiberfoam_cloud_time_step_limits(cc, f0, null_mut())),
                "limits_out",
            ),
            (
                Box::new(|| fiberfoam_cloud_write_vtk(cc, null(), c"n".as_ptr(), 0.0)),
                "directory",
            ),
            (
                Box::new(|| fiberfoam_cloud_write_vtk(cc, c"d".as_ptr(), null(), 0.0)),
                "name",
            ),
        ]
    };
    for (call, name) in cases {
        assert_eq!(call(), FIBERFOAM_NULL_POINTER, "{name}");
        assert_eq!(last_error(&c), format!("argument '{name}' is NULL"));
    }
    // The last-error functions themselves.
    assert_eq!(
        unsafe { fiberfoam_cloud_last_error(c.0, null_mut(), 8, &mut n) },
        FIBERFOAM_NULL_POINTER
    );
    assert_eq!(
        unsafe { fiberfoam_cloud_last_error(c.0, buf.as_mut_ptr(), 8, null_mut()) },
        FIBERFOAM_NULL_POINTER
    );
    assert_eq!(
        unsafe { fiberfoam_cloud_last_error(c.0, buf.as_mut_ptr(), 0, &mut n) },
        FIBERFOAM_BUFFER_LENGTH
    );
    assert_eq!(
        unsafe { fiberfoam_last_error(null_mut(), 8, &mut n) },
        FIBERFOAM_NULL_POINTER
    );
    // ... which leave the stored message alone.
    assert_eq!(last_error(&c), "argument 'name' is NULL");
}

#[test]
fn wrong_lengths_name_the_buffer() {
    let c = new_cloud(&cloud_params());
    let f0 = add(&c, &fiber_params([1.0, 0.0, 0.0], [0.0; 3]));
    add(&c, &fiber_params([0.0, 1.0, 0.0], [0.0, 0.0, 1e-3]));
    assert_eq!(segment_count(&c), 8);
    let mut centres = vec![7.0; 25];
    let st = unsafe { fiberfoam_cloud_segment_centres(c.0, centres.as_mut_ptr(), 25) };
    assert_eq!(st, FIBERFOAM_BUFFER_LENGTH);
    assert_eq!(
        last_error(&c),
        "buffer 'centres' has length 25, expected 24"
    );
    assert!(
        centres.iter().all(|&v| v == 7.0),
        "output written on failure"
    );

    let v = vec![0.0; 24];
    let g = vec![0.0; 72];
    let (st, _) = step(&c, 1e-3, &v[..21], &g);
    assert_eq!(st, FIBERFOAM_BUFFER_LENGTH);
    assert_eq!(
        last_error(&c),
        "buffer 'velocity' has length 21, expected 24"
    );
    let (st, _) = step(&c, 1e-3, &v, &g[..71]);
    assert_eq!(st, FIBERFOAM_BUFFER_LENGTH);
    assert_eq!(last_error(&c), "buffer 'grad_u' has length 71, expected 72");

    let mut s = vec![fiberfoam_segment_state::default(); 9];
    let st = unsafe { fiberfoam_cloud_segment_states(c.0, s.as_mut_ptr(), 9) };
    assert_eq!(st, FIBERFOAM_BUFFER_LENGTH);
    assert_eq!(last_error(&c), "buffer 'states' has length 9, expected 8");
    assert!(s.iter().all(|x| *x == fiberfoam_segment_state::default()));

    let good = states(&c);
    let st = unsafe { fiberfoam_cloud_restore_fiber(c.0, f0, good.as_ptr(), 3) };
    assert_eq!(st, FIBERFOAM_BUFFER_LENGTH);
    assert_eq!(last_error(&c), "buffer 'states' has length 3, expected 4");

    let mut buf = [1 as c_char; 4];
    let mut n = 99;
    assert_eq!(
        unsafe { fiberfoam_cloud_last_error(c.0, buf.as_mut_ptr(), 4, &mut n) },
        FIBERFOAM_OK
    );
    assert_eq!(n, 3, "truncated to buf_len - 1 bytes");
    assert_eq!(
        unsafe { CStr::from_ptr(buf.as_ptr()) }.to_str().unwrap(),
        "buf"
    );
}

#[test]
fn bad_parameters_name_the_field() {
    let base = cloud_params();
    let cases: Vec<(fiberfoam_cloud_params, &str)> = vec![
        (
            fiberfoam_cloud_params { inertia: 2, ..base },
            "'cloud_params.inertia' = 2",
        ),
        (
            fiberfoam_cloud_params {
                inertial_drag: 3,
                ..base
            },
            "'cloud_params.inertial_drag' = 3",
        ),
        (
            fiberfoam_cloud_params {
                twisting: -1,
                ..base
            },
            "'cloud_params.twisting' = -1",
        ),
        (
            fiberfoam_cloud_params { bending: 2, ..base },
            "'cloud_params.bending' = 2",
        ),
        (
            fiberfoam_cloud_params { gravity: 5, ..base },
            "'cloud_params.gravity' = 5",
        ),
        (
            fiberfoam_cloud_params {
                automatic_substepping: 7,
                ..base
            },
            "'cloud_params.automatic_substepping' = 7",
        ),
        (
            fiberfoam_cloud_params {
                viscosity: -1.0,
                ..base
            },
            "'fluid.viscosity' = -1",
        ),
        (
            fiberfoam_cloud_params {
                substep_safety: 2.0,
                ..base
            },
            "'substepping.safety' = 2",
        ),
        (
            fiberfoam_cloud_params {
                max_substeps: 0,
                ..base
            },
            "'substepping.max_substeps' = 0",
        ),
        (
            fiberfoam_cloud_params {
                gravity: 1,
                gravity_vector: [0.0, f64::NAN, 0.0],
                ..base
            },
            "'physics.gravity'",
        ),
    ];
    for (p, expected) in cases {
        let mut c = std::ptr::dangling_mut::<fiberfoam_cloud>();
        assert_eq!(
            unsafe { fiberfoam_cloud_new(&p, &mut c) },
            FIBERFOAM_INVALID_PARAMETER
        );
        assert_eq!(
            c,
            std::ptr::dangling_mut::<fiberfoam_cloud>(),
            "cloud_out written on failure"
        );
        let e = thread_error();
        assert!(e.contains(expected), "`{e}` should contain `{expected}`");
    }

    let c = new_cloud(&base);
    let f = fiber_params([1.0, 0.0, 0.0], [0.0; 3]);
    let cases: Vec<(fiberfoam_fiber_params, &str)> = vec![
        (fiberfoam_fiber_params::default(), "'fiber.segments' = 0"),
        (
            fiberfoam_fiber_params { diameter: 0.0, ..f },
            "'fiber.diameter' = 0",
        ),
        (
            fiberfoam_fiber_params {
                has_shear_modulus: 2,
                ..f
            },
            "'fiber.has_shear_modulus' = 2",
        ),
        (
            fiberfoam_fiber_params {
                has_bend_plane_normal: 9,
                ..f
            },
            "'fiber.has_bend_plane_normal' = 9",
        ),
        (
            fiberfoam_fiber_params { constraint: 4, ..f },
            "'fiber.constraint' = 4",
        ),
        (
            fiberfoam_fiber_params {
                constraint: 1,
                clamped_segment: 4,
                ..f
            },
            "'fiber.clamped' = 4",
        ),
        (
            fiberfoam_fiber_params {
                curvature_radius: -1.0,
                ..f
            },
            "'fiber.curvature_radius' = -1",
        ),
        (
            fiberfoam_fiber_params {
                curvature_radius: f64::NAN,
                ..f
            },
            "'fiber.curvature_radius' = NaN",
        ),
        (
            fiberfoam_fiber_params {
                direction: [0.0; 3],
                ..f
            },
            "'fiber.direction'",
        ),
    ];
    for (p, expected) in cases {
        let mut idx = 77;
        let st = unsafe { fiberfoam_cloud_add_fiber(c.0, &p, &mut idx) };
        assert_eq!(st, FIBERFOAM_INVALID_PARAMETER, "{expected}");
        assert_eq!(idx, 77, "fiber_out written on failure");
        let e = last_error(&c);
        assert!(e.contains(expected), "`{e}` should contain `{expected}`");
    }
    let mut n = 9;
    assert_eq!(
        unsafe { fiberfoam_cloud_fiber_count(c.0, &mut n) },
        FIBERFOAM_OK
    );
    assert_eq!(n, 0, "a rejected fibre was added");

    assert_eq!(
        unsafe { fiberfoam_cloud_set_time(c.0, f64::INFINITY) },
        FIBERFOAM_INVALID_PARAMETER
    );
    assert!(
        last_error(&c).contains("'time' = inf"),
        "{}",
        last_error(&c)
    );

    // Translation of the enum-like fields.
    let p = fiberfoam_cloud_params {
        inertial_drag: FIBERFOAM_INERTIAL_DRAG_AUTO,
        ..base
    };
    assert_eq!(
        p.to_core().unwrap().physics.inertial_drag,
        fiberfoam_core::InertialDrag::Auto
    );
    let s = fiberfoam_fiber_params {
        curvature_radius: 0.1,
        constraint: 1,
        clamped_segment: 2,
        ..f
    }
    .to_core()
    .unwrap();
    assert_eq!(
        s.shape,
        fiberfoam_core::EquilibriumShape::Arc { radius: 0.1 }
    );
    assert_eq!(
        s.constraint,
        fiberfoam_core::Constraint::Clamped { segment: 2 }
    );
}

/// Jeffery's orbit in simple shear `U = (rate y, 0, 0)`, from the angle `phi0` in the x-y
/// plane: `atan(r tan phi) = atan(r tan phi0) - rate t r / (r^2 + 1)`.
fn jeffery_angle(r: f64, phi0: f64, strain: f64) -> f64 {
    (((r * phi0.tan()).atan() - strain * r / (r * r + 1.0)).tan() / r).atan()
}

/// In simple shear a fibre in the x-y plane at 45 degrees turns towards the flow direction
/// (clockwise seen from +z) as Jeffery's orbit says, with Cox's equivalent aspect ratio of
/// l/d = 20. A single segment turns through the velocity gradient alone, so it also checks the
/// gradient convention: OpenFOAM's grad(U) passed without the transpose turns it the other way.
#[test]
fn shear_step_turns_fibres_as_jeffery_says() {
    let mut p = cloud_params();
    p.inertia = 0;
    let c = new_cloud(&p);
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let f0 = add(&c, &fiber_params([s, s, 0.0], [0.0, 0.0, 0.0]));
    let mut single = fiber_params([s, -s, 0.0], [0.0, 2e-3, 0.0]);
    single.segments = 1;
    let f1 = add(&c, &single);
    let rate = 10.0;
    let angle = |e: [f64; 3]| e[1].atan2(e[0]);
    let (a0, a1) = (angle(end_to_end(&c, f0)), angle(end_to_end(&c, f1)));
    let mut time = 0.0;
    for _ in 0..50 {
        let (v, g) = shear_inputs(&c, rate);
        let (st, r) = step(&c, 1e-3, &v, &g);
        assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&c));
        time += 1e-3;
        assert!((r.time - time).abs() < 1e-12);
        assert!(r.max_substeps >= 1 && r.total_substeps >= 2);
    }
    let r_e = fiberfoam_core::cox_equivalent_aspect_ratio(20.0);
    for (fiber, before) in [(f0, a0), (f1, a1)] {
        let after = angle(end_to_end(&c, fiber));
        let expected = jeffery_angle(r_e, before, rate * time);
        let (turn, expected_turn) = (after - before, expected - before);
        assert!(expected_turn < -0.19, "Jeffery turn {expected_turn}");
        let tol = if fiber == f1 { 0.01 } else { 0.02 };
        assert!(
            (turn - expected_turn).abs() < tol * expected_turn.abs(),
            "fibre {fiber} turned by {turn} rad, Jeffery {expected_turn} rad"
        );
    }
    // The single segment sits at y = 2 mm: it is carried along x at rate * y.
    let st = states(&c);
    assert_eq!(st.len(), 5);
    let x = st[4].position[0];
    assert!(
        (x - rate * 2e-3 * time).abs() < 0.01 * rate * 2e-3 * time,
        "x = {x}"
    );
    for s in &st {
        let all = s.position.iter().chain(&s.frame).chain(&s.velocity);
        assert!(all.chain(&s.angular_velocity).all(|v| v.is_finite()));
        assert!(s.position[2].abs() < 1e-12, "left the x-y plane");
    }
    let mut t = 0.0;
    assert_eq!(unsafe { fiberfoam_cloud_time(c.0, &mut t) }, FIBERFOAM_OK);
    assert!((t - 0.05).abs() < 1e-12);
}

#[test]
fn frames_are_row_major_with_the_axes_as_columns() {
    let c = new_cloud(&cloud_params());
    let d = [0.6, 0.0, 0.8];
    add(&c, &fiber_params(d, [1.0, 2.0, 3.0]));
    for s in states(&c) {
        // Column 2 (entries 2, 5, 8) is the segment axis, here the fibre direction.
        let axis = [s.frame[2], s.frame[5], s.frame[8]];
        for k in 0..3 {
            assert!((axis[k] - d[k]).abs() < 1e-12, "axis {axis:?}");
        }
        assert!((s.length - 2.5e-4).abs() < 1e-15);
        assert_eq!(s.diameter, 5e-5);
        assert_eq!((s.bend_angle, s.twist_angle), (0.0, 0.0));
    }
}

/// A two-segment fibre whose second segment is turned by 0.1 rad about the joint reports that
/// bend on segment 1 and none on segment 0; restoring the states read back is the identity.
#[test]
fn restore_round_trip_and_bend_angles() {
    let c = new_cloud(&cloud_params());
    let mut f = fiber_params([1.0, 0.0, 0.0], [0.0; 3]);
    f.segments = 2;
    f.length = 4e-4;
    let f0 = add(&c, &f);
    let mut s = states(&c);
    assert_eq!(s.len(), 2);
    let theta: f64 = 0.1;
    let (co, si) = (theta.cos(), theta.sin());
    // Rotation about z by theta, applied to segment 1 about the joint at x = 0.
    let rot = |v: [f64; 3]| [co * v[0] - si * v[1], si * v[0] + co * v[1], v[2]];
    s[1].position = rot(s[1].position);
    let mut frame = [0.0; 9];
    for j in 0..3 {
        let col = rot([s[1].frame[j], s[1].frame[3 + j], s[1].frame[6 + j]]);
        for i in 0..3 {
            frame[3 * i + j] = col[i];
        }
    }
    s[1].frame = frame;
    s[0].velocity = [1e-3, 2e-3, -3e-3];
    s[1].angular_velocity = [0.5, -0.25, 2.0];
    let st = unsafe { fiberfoam_cloud_restore_fiber(c.0, f0, s.as_ptr(), 2) };
    assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&c));
    let back = states(&c);
    assert_eq!(back[0].bend_angle, 0.0);
    assert!(
        (back[1].bend_angle - theta).abs() < 1e-9,
        "bend {}",
        back[1].bend_angle
    );
    assert!(back[1].twist_angle.abs() < 1e-9);
    for (a, b) in s.iter().zip(&back) {
        assert_eq!((a.fiber, a.segment), (b.fiber, b.segment));
        let pairs = a
            .position
            .iter()
            .zip(&b.position)
            .chain(a.frame.iter().zip(&b.frame));
        for (x, y) in pairs.chain(a.velocity.iter().zip(&b.velocity)) {
            assert!((x - y).abs() < 1e-12 * (1.0 + x.abs()), "{x} != {y}");
        }
        assert_eq!(a.angular_velocity, b.angular_velocity);
    }
    // The states read back restore to themselves.
    let st = unsafe { fiberfoam_cloud_restore_fiber(c.0, f0, back.as_ptr(), 2) };
    assert_eq!(st, FIBERFOAM_OK);
    let again = states(&c);
    for (a, b) in back.iter().zip(&again) {
        for (x, y) in a
            .position
            .iter()
            .zip(&b.position)
            .chain(a.frame.iter().zip(&b.frame))
        {
            assert!((x - y).abs() < 1e-15, "{x} != {y}");
        }
    }

    // Mismatched indices, a NaN, a broken chain: rejected, fibre unchanged.
    let mut bad = back.clone();
    bad[1].segment = 0;
    assert_eq!(
        unsafe { fiberfoam_cloud_restore_fiber(c.0, f0, bad.as_ptr(), 2) },
        FIBERFOAM_INVALID_PARAMETER
    );
    assert!(
        last_error(&c).contains("'states[1].segment' = 0"),
        "{}",
        last_error(&c)
    );
    let mut bad = back.clone();
    bad[0].fiber = 3;
    assert_eq!(
        unsafe { fiberfoam_cloud_restore_fiber(c.0, f0, bad.as_ptr(), 2) },
        FIBERFOAM_INVALID_PARAMETER
    );
    assert!(
        last_error(&c).contains("'states[0].fiber' = 3"),
        "{}",
        last_error(&c)
    );
    let mut bad = back.clone();
    bad[1].velocity[2] = f64::NAN;
    assert_eq!(
        unsafe { fiberfoam_cloud_restore_fiber(c.0, f0, bad.as_ptr(), 2) },
        FIBERFOAM_NON_FINITE
    );
    assert!(
        last_error(&c).contains("states[1].velocity"),
        "{}",
        last_error(&c)
    );
    let mut bad = back.clone();
    bad[1].position[1] += 1e-4;
    assert_eq!(
        unsafe { fiberfoam_cloud_restore_fiber(c.0, f0, bad.as_ptr(), 2) },
        FIBERFOAM_INVALID_PARAMETER
    );
    assert!(
        last_error(&c).contains("restart state positions"),
        "{}",
        last_error(&c)
    );
    assert_eq!(states(&c), again);
    assert_eq!(
        unsafe { fiberfoam_cloud_restore_fiber(c.0, 5, back.as_ptr(), 2) },
        FIBERFOAM_FIBER_INDEX
    );
}

#[test]
fn failed_steps_change_nothing() {
    let mut p = cloud_params();
    p.inertia = 0;
    let c = new_cloud(&p);
    add(&c, &fiber_params([1.0, 1.0, 0.0], [0.0; 3]));
    add(&c, &fiber_params([1.0, 0.0, 1.0], [0.0, 1e-3, 0.0]));
    let (v, g) = shear_inputs(&c, 10.0);
    assert_eq!(step(&c, 1e-3, &v, &g).0, FIBERFOAM_OK);
    let before = states(&c);
    let (v, g) = shear_inputs(&c, 10.0);

    let sentinel = fiberfoam_step_report {
        time: -7.0,
        max_substeps: 7,
        total_substeps: 7,
    };
    let try_step = |dt: f64, v: &[f64], g: &[f64]| {
        let mut r = sentinel;
        let st = unsafe {
            fiberfoam_cloud_step(c.0, dt, v.as_ptr(), v.len(), g.as_ptr(), g.len(), &mut r)
        };
        assert_eq!(r, sentinel, "report written on failure");
        st
    };
    let mut bad_v = v.clone();
    bad_v[3 * 5 + 1] = f64::NAN;
    assert_eq!(try_step(1e-3, &bad_v, &g), FIBERFOAM_NON_FINITE);
    let e = last_error(&c);
    assert!(
        e.contains("'velocity'") && e.contains("active segment 5"),
        "{e}"
    );
    let mut bad_g = g.clone();
    bad_g[9 * 7 + 4] = f64::INFINITY;
    assert_eq!(try_step(1e-3, &v, &bad_g), FIBERFOAM_NON_FINITE);
    let e = last_error(&c);
    assert!(
        e.contains("'grad_u'") && e.contains("active segment 7"),
        "{e}"
    );
    assert_eq!(try_step(0.0, &v, &g), FIBERFOAM_INVALID_PARAMETER);
    assert!(last_error(&c).contains("'dt' = 0"), "{}", last_error(&c));
    assert_eq!(try_step(f64::NAN, &v, &g), FIBERFOAM_INVALID_PARAMETER);
    assert_eq!(states(&c), before);
    let mut t = 0.0;
    assert_eq!(unsafe { fiberfoam_cloud_time(c.0, &mut t) }, FIBERFOAM_OK);
    assert!((t - 1e-3).abs() < 1e-15);
}

/// Too many sub-steps in the stiffer fibre: the step fails as a whole and neither fibre moves.
///
/// Regression: `Cloud::step` used to roll every fibre back to the copy saved when it was last
/// advanced, so a fibre the failing step never reached (the second one here), or an inactive
/// one, lost its previous step.
#[test]
fn too_many_substeps_changes_no_fibre() {
    let mut p = cloud_params();
    p.inertia = 0;
    p.max_substeps = 1;
    // The explicit scheme, whose bending limit needs sub-steps.
    p.bending = FIBERFOAM_BENDING_EXPLICIT;
    let c = new_cloud(&p);
    let mut stiff = fiber_params([1.0, 1.0, 0.0], [0.0; 3]);
    stiff.youngs_modulus = 2e9;
    let mut soft = fiber_params([1.0, 0.0, 1.0], [0.0, 1e-3, 0.0]);
    soft.youngs_modulus = 0.0;
    let f0 = add(&c, &stiff);
    add(&c, &soft);
    let mut limits = fiberfoam_time_step_limits::default();
    let st = unsafe { fiberfoam_cloud_time_step_limits(c.0, f0, &mut limits) };
    assert_eq!(st, FIBERFOAM_OK);
    assert_eq!(limits.binding, limits.bending.min(limits.twisting));
    let small = 0.25 * limits.binding;
    let (v, g) = shear_inputs(&c, 10.0);
    assert_eq!(
        step(&c, small, &v, &g).0,
        FIBERFOAM_OK,
        "{}",
        last_error(&c)
    );
    let before = states(&c);
    let (v, g) = shear_inputs(&c, 10.0);
    assert_eq!(
        step(&c, 100.0 * limits.binding, &v, &g).0,
        FIBERFOAM_TOO_MANY_SUBSTEPS
    );
    assert!(
        last_error(&c).contains("max_substeps = 1"),
        "{}",
        last_error(&c)
    );
    assert_eq!(states(&c), before, "a failed step changed the cloud");
}

#[test]
fn deactivation_and_indices() {
    let c = new_cloud(&cloud_params());
    let f0 = add(&c, &fiber_params([1.0, 0.0, 0.0], [0.0; 3]));
    let f1 = add(&c, &fiber_params([0.0, 1.0, 0.0], [0.0, 0.0, 1e-3]));
    assert_eq!((f0, f1), (0, 1));
    assert_eq!(
        unsafe { fiberfoam_cloud_deactivate_fiber(c.0, f0) },
        FIBERFOAM_OK
    );
    assert_eq!(segment_count(&c), 4);
    let mut active = 7;
    assert_eq!(
        unsafe { fiberfoam_cloud_fiber_active(c.0, f0, &mut active) },
        FIBERFOAM_OK
    );
    assert_eq!(active, 0);
    assert_eq!(
        unsafe { fiberfoam_cloud_fiber_active(c.0, f1, &mut active) },
        FIBERFOAM_OK
    );
    assert_eq!(active, 1);
    let s = states(&c);
    assert!(s.iter().all(|x| x.fiber == 1));
    assert_eq!(
        s.iter().map(|x| x.segment).collect::<Vec<_>>(),
        [0, 1, 2, 3]
    );
    let mut n = 0;
    assert_eq!(
        unsafe { fiberfoam_cloud_fiber_count(c.0, &mut n) },
        FIBERFOAM_OK
    );
    assert_eq!(n, 2);
    active = 7;
    assert_eq!(
        unsafe { fiberfoam_cloud_fiber_active(c.0, 2, &mut active) },
        FIBERFOAM_FIBER_INDEX
    );
    assert_eq!(active, 7);
    assert!(
        last_error(&c).contains("fibre index 2"),
        "{}",
        last_error(&c)
    );
    assert_eq!(
        unsafe { fiberfoam_cloud_deactivate_fiber(c.0, 9) },
        FIBERFOAM_FIBER_INDEX
    );
    let mut d = fiberfoam_fiber_diagnostics::default();
    assert_eq!(
        unsafe { fiberfoam_cloud_fiber_diagnostics(c.0, 2, &mut d) },
        FIBERFOAM_FIBER_INDEX
    );
    assert_eq!(d, fiberfoam_fiber_diagnostics::default());
    let mut l = fiberfoam_time_step_limits::default();
    assert_eq!(
        unsafe { fiberfoam_cloud_time_step_limits(c.0, 2, &mut l) },
        FIBERFOAM_FIBER_INDEX
    );
    // The inactive fibre still has its diagnostics.
    assert_eq!(
        unsafe { fiberfoam_cloud_fiber_diagnostics(c.0, f0, &mut d) },
        FIBERFOAM_OK
    );
    assert!((d.end_to_end[0] - 1e-3).abs() < 1e-15);
}

#[test]
fn write_vtk_files_and_string_errors() {
    let c = new_cloud(&cloud_params());
    add(&c, &fiber_params([1.0, 0.0, 0.0], [0.0; 3]));
    let dir = std::env::temp_dir().join(format!("fiberfoam-capi-vtk-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let cdir = std::ffi::CString::new(dir.to_str().unwrap()).unwrap();
    for (i, t) in [0.0, 0.5].iter().enumerate() {
        let st = unsafe { fiberfoam_cloud_write_vtk(c.0, cdir.as_ptr(), c"fibers".as_ptr(), *t) };
        assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&c));
        assert!(dir.join(format!("fibers_{i}.vtp")).is_file());
    }
    let series = std::fs::read_to_string(dir.join("fibers.vtp.series")).unwrap();
    assert!(series.contains("fibers_1.vtp"), "{series}");

    let bad = [0x66u8, 0xff, 0x00];
    let st = unsafe { fiberfoam_cloud_write_vtk(c.0, cdir.as_ptr(), bad.as_ptr().cast(), 1.0) };
    assert_eq!(st, FIBERFOAM_INVALID_UTF8);
    assert!(
        last_error(&c).contains("'name' is not valid UTF-8"),
        "{}",
        last_error(&c)
    );
    let st = unsafe { fiberfoam_cloud_write_vtk(c.0, cdir.as_ptr(), c"a/b".as_ptr(), 1.0) };
    assert_eq!(st, FIBERFOAM_INVALID_PARAMETER);
    assert!(last_error(&c).contains("'name'"), "{}", last_error(&c));
    let st = unsafe { fiberfoam_cloud_write_vtk(c.0, cdir.as_ptr(), c"f".as_ptr(), f64::NAN) };
    assert_eq!(st, FIBERFOAM_INVALID_PARAMETER);
    // A directory that cannot be created: a regular file is in the way.
    let blocker = dir.join("file");
    std::fs::write(&blocker, "x").unwrap();
    let cblock = std::ffi::CString::new(blocker.join("sub").to_str().unwrap()).unwrap();
    let st = unsafe { fiberfoam_cloud_write_vtk(c.0, cblock.as_ptr(), c"f".as_ptr(), 1.0) };
    assert_eq!(st, FIBERFOAM_IO);
    assert!(last_error(&c).contains("file/sub"), "{}", last_error(&c));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A fibre added to a cloud that has stepped (injection over time) joins at the cloud's time:
/// the time stays, the per-segment buffers grow by its segments at the end, and the next step
/// takes it along, as a fresh cloud started at that time would.
#[test]
fn a_fibre_added_to_a_live_cloud_joins_at_its_time() {
    let c = new_cloud(&cloud_params());
    add(&c, &fiber_params([1.0, 0.0, 0.0], [0.0; 3]));
    for _ in 0..3 {
        let (v, g) = shear_inputs(&c, 2.0);
        assert_eq!(step(&c, 1e-3, &v, &g).0, FIBERFOAM_OK, "{}", last_error(&c));
    }
    let mut t = 0.0;
    unsafe { fiberfoam_cloud_time(c.0, &mut t) };
    let late = fiber_params([0.0, 1.0, 0.0], [0.0, 2e-3, 0.0]);
    assert_eq!(add(&c, &late), 1);
    let mut after = 0.0;
    unsafe { fiberfoam_cloud_time(c.0, &mut after) };
    assert_eq!(after, t);
    assert_eq!(segment_count(&c), 8);
    let fresh = new_cloud(&cloud_params());
    assert_eq!(
        unsafe { fiberfoam_cloud_set_time(fresh.0, t) },
        FIBERFOAM_OK
    );
    add(&fresh, &late);
    for _ in 0..3 {
        let (v, g) = shear_inputs(&c, 2.0);
        assert_eq!(step(&c, 1e-3, &v, &g).0, FIBERFOAM_OK, "{}", last_error(&c));
        let (v, g) = shear_inputs(&fresh, 2.0);
        assert_eq!(step(&fresh, 1e-3, &v, &g).0, FIBERFOAM_OK);
    }
    let joined: Vec<_> = states(&c)[4..]
        .iter()
        .map(|s| (s.position, s.frame, s.velocity))
        .collect();
    let alone: Vec<_> = states(&fresh)
        .iter()
        .map(|s| (s.position, s.frame, s.velocity))
        .collect();
    assert_eq!(joined, alone);
}

/// Labelled polylines: the caller's numbers in the `fiber` field; the label list must have one
/// entry per fibre ever added.
#[test]
fn write_vtk_labelled_writes_the_callers_numbers() {
    let c = new_cloud(&cloud_params());
    add(&c, &fiber_params([1.0, 0.0, 0.0], [0.0; 3]));
    add(&c, &fiber_params([0.0, 1.0, 0.0], [0.0, 2e-3, 0.0]));
    let dir = std::env::temp_dir().join(format!("fiberfoam-capi-vtkl-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let cdir = std::ffi::CString::new(dir.to_str().unwrap()).unwrap();
    let labels = [17usize, 4];
    let st = unsafe {
        fiberfoam_cloud_write_vtk_labelled(
            c.0,
            cdir.as_ptr(),
            c"f".as_ptr(),
            0.0,
            labels.as_ptr(),
            labels.len(),
        )
    };
    assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&c));
    let text = std::fs::read_to_string(dir.join("f_0.vtp")).unwrap();
    assert!(text.contains("Name=\"fiber\""), "{text}");
    let st = unsafe {
        fiberfoam_cloud_write_vtk_labelled(
            c.0,
            cdir.as_ptr(),
            c"f".as_ptr(),
            1.0,
            labels.as_ptr(),
            1,
        )
    };
    assert_eq!(st, FIBERFOAM_BUFFER_LENGTH);
    assert!(last_error(&c).contains("'labels'"), "{}", last_error(&c));
    let st = unsafe {
        fiberfoam_cloud_write_vtk_labelled(c.0, cdir.as_ptr(), c"f".as_ptr(), 1.0, null(), 2)
    };
    assert_eq!(st, FIBERFOAM_NULL_POINTER);
    let nc: *const fiberfoam_cloud = null();
    let st = unsafe {
        fiberfoam_cloud_write_vtk_labelled(
            nc,
            cdir.as_ptr(),
            c"f".as_ptr(),
            1.0,
            labels.as_ptr(),
            2,
        )
    };
    assert_eq!(st, FIBERFOAM_NULL_POINTER);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn status_descriptions_and_version() {
    let mut seen = std::collections::HashSet::new();
    for code in 0..=10 {
        let d = unsafe { CStr::from_ptr(fiberfoam_status_description(code)) };
        let d = d.to_str().unwrap();
        assert!(!d.is_empty() && d != "unknown status code", "code {code}");
        assert!(
            seen.insert(d.to_string()),
            "duplicate description for {code}"
        );
    }
    assert_eq!(FIBERFOAM_PANIC as i32, 8);
    assert_eq!(FIBERFOAM_INVALID_UTF8 as i32, 9);
    assert_eq!(FIBERFOAM_OUT_OF_MEMORY as i32, 10);
    for code in [-1, 11, 1000] {
        let d = unsafe { CStr::from_ptr(fiberfoam_status_description(code)) };
        assert_eq!(d.to_str().unwrap(), "unknown status code");
    }
    let v = unsafe { CStr::from_ptr(fiberfoam_version()) }
        .to_str()
        .unwrap();
    assert_eq!(v, env!("CARGO_PKG_VERSION"));
    assert_eq!(
        v,
        format!("{FIBERFOAM_VERSION_MAJOR}.{FIBERFOAM_VERSION_MINOR}.{FIBERFOAM_VERSION_PATCH}")
    );
    assert_eq!(
        FIBERFOAM_VERSION_MAJOR.to_string(),
        env!("CARGO_PKG_VERSION_MAJOR")
    );
    assert_eq!(
        FIBERFOAM_VERSION_MINOR.to_string(),
        env!("CARGO_PKG_VERSION_MINOR")
    );
    assert_eq!(
        FIBERFOAM_VERSION_PATCH.to_string(),
        env!("CARGO_PKG_VERSION_PATCH")
    );
}

#[test]
fn panics_become_a_status() {
    use crate::status::{guard, ErrorSlot, Sink};
    let slot = ErrorSlot::default();
    let st = guard(Sink::Handle(&slot), || panic!("deliberate"));
    assert_eq!(st, FIBERFOAM_PANIC);
    assert_eq!(slot.get(), "internal error (panic): deliberate");
    let st = guard(Sink::Thread, || panic!("{}", String::from("formatted")));
    assert_eq!(st, FIBERFOAM_PANIC);
    assert_eq!(thread_error(), "internal error (panic): formatted");
}

#[test]
fn too_many_substeps_is_reported_and_changes_nothing() {
    let mut p = cloud_params();
    p.inertia = 0;
    p.max_substeps = 3;
    // The explicit scheme, whose bending limit needs sub-steps.
    p.bending = FIBERFOAM_BENDING_EXPLICIT;
    let c = new_cloud(&p);
    let mut stiff = fiber_params([1.0, 1.0, 0.0], [0.0; 3]);
    stiff.youngs_modulus = 2e9;
    let f0 = add(&c, &stiff);
    let mut limits = fiberfoam_time_step_limits::default();
    assert_eq!(
        unsafe { fiberfoam_cloud_time_step_limits(c.0, f0, &mut limits) },
        FIBERFOAM_OK
    );
    assert!(limits.binding > 0.0 && limits.binding.is_finite());
    let (v, g) = shear_inputs(&c, 10.0);
    let (st, r) = step(&c, limits.binding, &v, &g);
    assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&c));
    assert_eq!(r.max_substeps, 2, "safety 0.5 halves the binding limit");
    let before = states(&c);
    let (v, g) = shear_inputs(&c, 10.0);
    let (st, _) = step(&c, 100.0 * limits.binding, &v, &g);
    assert_eq!(st, FIBERFOAM_TOO_MANY_SUBSTEPS);
    let e = last_error(&c);
    assert!(
        e.contains("fibre 0") && e.contains("max_substeps = 3"),
        "{e}"
    );
    assert_eq!(states(&c), before);
}

#[test]
fn diagnostics_count_the_segments_below_coxs_fit() {
    assert_eq!(
        FIBERFOAM_COX_FIT_MIN_ASPECT_RATIO,
        fiberfoam_core::COX_FIT_MIN_ASPECT_RATIO
    );
    // The paper's segment drag, which uses each segment's Cox fit.
    let mut p = cloud_params();
    p.hydrodynamics = FIBERFOAM_HYDRODYNAMICS_SEGMENTS;
    let c = new_cloud(&p);
    // 4 segments of 0.25 mm: l/d = 5 (inside the fit) and 2.5 (accepted, extrapolated).
    let inside = add(&c, &fiber_params([1.0, 0.0, 0.0], [0.0; 3]));
    let mut thick = fiber_params([0.0, 1.0, 0.0], [0.0, 0.0, 1e-3]);
    thick.diameter = 1e-4;
    let below = add(&c, &thick);
    for (f, count, ratio) in [(inside, 0, 5.0), (below, 4, 2.5)] {
        let mut d = fiberfoam_fiber_diagnostics::default();
        assert_eq!(
            unsafe { fiberfoam_cloud_fiber_diagnostics(c.0, f, &mut d) },
            FIBERFOAM_OK
        );
        assert_eq!(d.extrapolated_drag_segments, count);
        assert!((d.min_segment_aspect_ratio - ratio).abs() < 1e-12 * ratio);
    }
}

#[test]
fn huge_inputs_are_errors_not_nan_or_aborts() {
    let c = new_cloud(&cloud_params());
    // A huge direction is normalised without overflow: finite positions.
    add(&c, &fiber_params([1e200, 0.0, 0.0], [0.0; 3]));
    let mut centres = [0.0; 12];
    let st = unsafe { fiberfoam_cloud_segment_centres(c.0, centres.as_mut_ptr(), 12) };
    assert_eq!(st, FIBERFOAM_OK);
    assert!(centres.iter().all(|x| x.is_finite()), "{centres:?}");
    assert!((centres[9] - centres[0] - 0.75e-3).abs() < 1e-15);
    // A fibre beyond the segment limit is an error, before any allocation.
    let mut p = fiber_params([1.0, 0.0, 0.0], [0.0; 3]);
    p.segments = u32::MAX;
    let mut f = usize::MAX;
    let st = unsafe { fiberfoam_cloud_add_fiber(c.0, &p, &mut f) };
    assert_eq!(st, FIBERFOAM_INVALID_PARAMETER);
    assert!(
        last_error(&c).contains("at most 100000"),
        "{}",
        last_error(&c)
    );
    assert_eq!(f, usize::MAX);
    // A huge finite velocity: the step fails, the state is kept.
    let velocity = [1e300; 12];
    let grad = [0.0; 36];
    let st = unsafe {
        fiberfoam_cloud_step(
            c.0,
            1.0,
            velocity.as_ptr(),
            12,
            grad.as_ptr(),
            36,
            null_mut(),
        )
    };
    assert_eq!(st, FIBERFOAM_NON_FINITE, "{}", last_error(&c));
    let mut after = [0.0; 12];
    let st = unsafe { fiberfoam_cloud_segment_centres(c.0, after.as_mut_ptr(), 12) };
    assert_eq!(st, FIBERFOAM_OK);
    assert_eq!(after, centres);
}

/// A host that traps floating-point exceptions (OpenFOAM's FOAM_SIGFPE) gets error statuses,
/// not a SIGFPE, for inputs whose arithmetic overflows inside the core; its trap mask is kept.
#[cfg(all(target_os = "linux", target_env = "gnu", target_arch = "x86_64"))]
#[test]
fn host_floating_point_traps_are_masked_during_calls() {
    extern "C" {
        fn feenableexcept(excepts: i32) -> i32;
        fn fedisableexcept(excepts: i32) -> i32;
        fn fegetexcept() -> i32;
    }
    const TRAPS: i32 = 0x01 | 0x04 | 0x08; // FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW
    let c = new_cloud(&cloud_params());
    let mut p = fiber_params([1e200, 0.0, 0.0], [0.0; 3]);
    p.length = 1e300;
    p.diameter = 1e-5;
    let mut f = usize::MAX;
    let st = unsafe {
        feenableexcept(TRAPS);
        let st = fiberfoam_cloud_add_fiber(c.0, &p, &mut f);
        let kept = fegetexcept();
        fedisableexcept(TRAPS);
        assert_eq!(kept & TRAPS, TRAPS, "the host's traps were not restored");
        st
    };
    assert_eq!(st, FIBERFOAM_INVALID_PARAMETER, "{}", last_error(&c));
    assert!(last_error(&c).contains("derived quantities are finite"));
}

#[test]
fn elastoviscous_number_of_fibre_params() {
    let mut p = fiber_params([1.0, 0.0, 0.0], [0.0; 3]);
    p.length = 1.4e-3;
    p.diameter = 7.8e-6;
    p.youngs_modulus = 2e9;
    let mut mu = -1.0;
    // The rigid shear box: eta gamma = 4.69 Pa, mu_bar = 116.
    let st = unsafe { fiberfoam_fiber_params_elastoviscous_number(&p, 1e-3, 4690.0, &mut mu) };
    assert_eq!(st, FIBERFOAM_OK);
    assert!((mu - 115.7).abs() < 0.1, "{mu}");
    let st = unsafe { fiberfoam_fiber_params_elastoviscous_number(null(), 1e-3, 1.0, &mut mu) };
    assert_eq!(st, FIBERFOAM_NULL_POINTER);
    let st = unsafe { fiberfoam_fiber_params_elastoviscous_number(&p, 1e-3, 1.0, null_mut()) };
    assert_eq!(st, FIBERFOAM_NULL_POINTER);
    let before = mu;
    let st = unsafe { fiberfoam_fiber_params_elastoviscous_number(&p, 1e-3, f64::NAN, &mut mu) };
    assert_eq!(st, FIBERFOAM_INVALID_PARAMETER);
    assert!(thread_error().contains("strain_rate"), "{}", thread_error());
    p.diameter = 0.0;
    let st = unsafe { fiberfoam_fiber_params_elastoviscous_number(&p, 1e-3, 1.0, &mut mu) };
    assert_eq!(st, FIBERFOAM_INVALID_PARAMETER);
    assert!(thread_error().contains("params.diameter"));
    assert_eq!(mu, before, "written on failure");
}

#[test]
fn wall_contacts_move_the_fibre_and_bad_ones_change_nothing() {
    let c = new_cloud(&cloud_params());
    let f = add(&c, &fiber_params([1.0, 0.0, 0.0], [0.0; 3]));
    let before = states(&c);
    let contact = fiberfoam_wall_contact {
        segment: 0,
        offset: 0.0,
        normal: [0.0, 2.0, 0.0],
        depth: 1e-6,
        restitution: 1.0,
        friction: 0.0,
    };
    let mut t = [f64::NAN; 3];
    let st = unsafe { fiberfoam_cloud_resolve_wall_contacts(c.0, f, null(), 1, t.as_mut_ptr()) };
    assert_eq!(st, FIBERFOAM_NULL_POINTER);
    let bad = fiberfoam_wall_contact {
        restitution: 2.0,
        ..contact
    };
    let st = unsafe { fiberfoam_cloud_resolve_wall_contacts(c.0, f, &bad, 1, t.as_mut_ptr()) };
    assert_eq!(st, FIBERFOAM_INVALID_PARAMETER);
    assert!(
        last_error(&c).contains("contacts[0].restitution"),
        "{}",
        last_error(&c)
    );
    assert!(t[0].is_nan(), "written on failure");
    assert_eq!(states(&c), before);
    let st = unsafe { fiberfoam_cloud_resolve_wall_contacts(c.0, f, &contact, 1, t.as_mut_ptr()) };
    assert_eq!(st, FIBERFOAM_OK);
    assert_eq!(t, [0.0, 1e-6, 0.0]);
    let after = states(&c);
    assert!((after[0].position[1] - before[0].position[1] - 1e-6).abs() < 1e-18);
    // No contact: nothing moves, NULL accepted with length 0.
    let st = unsafe { fiberfoam_cloud_resolve_wall_contacts(c.0, f, null(), 0, null_mut()) };
    assert_eq!(st, FIBERFOAM_OK);
    assert_eq!(states(&c), after);
    let mut stuck = -1;
    let st = unsafe { fiberfoam_cloud_stick_fiber(c.0, f, 999, &mut stuck) };
    assert_eq!(st, FIBERFOAM_INVALID_PARAMETER);
    assert_eq!(stuck, -1);
    let st = unsafe { fiberfoam_cloud_stick_fiber(c.0, f, 0, &mut stuck) };
    assert_eq!(st, FIBERFOAM_OK);
    assert_eq!(stuck, 1);
    let st = unsafe { fiberfoam_cloud_stick_fiber(c.0, 7, 0, null_mut()) };
    assert_eq!(st, FIBERFOAM_FIBER_INDEX);
}

fn reactions(cloud: &Owned) -> Vec<fiberfoam_segment_reaction> {
    let n = segment_count(cloud);
    let mut r = vec![fiberfoam_segment_reaction::default(); n];
    let st = unsafe { fiberfoam_cloud_reactions(cloud.0, r.as_mut_ptr(), n) };
    assert_eq!(st, FIBERFOAM_OK, "{}", last_error(cloud));
    r
}

/// A fibre turning in shear: what is spread sums to the segments' impulses and its moment
/// carries their angular impulses (less the part along the straight fibre), to 1e-12.
#[test]
fn spread_impulses_carry_the_angular_impulses() {
    let c = new_cloud(&cloud_params());
    add(&c, &fiber_params([1.0, 1.0, 0.0], [0.0; 3]));
    assert_eq!(
        unsafe { fiberfoam_cloud_book_reactions(c.0, 1) },
        FIBERFOAM_OK
    );
    let (v, g) = shear_inputs(&c, 10.0);
    let (st, _) = step(&c, 1e-4, &v, &g);
    assert_eq!(st, FIBERFOAM_OK);
    let r = reactions(&c);
    let x = states(&c);
    let vec = |a: [f64; 3]| fiberfoam_core::Vec3::new(a[0], a[1], a[2]);
    let about = fiberfoam_core::Vec3::new(1e-3, -2e-3, 5e-4);
    let (mut own, mut spread) = (fiberfoam_core::Vec3::zeros(), fiberfoam_core::Vec3::zeros());
    let (mut own_moment, mut spread_moment, mut angular) = (own, own, own);
    for (s, state) in r.iter().zip(&x) {
        let arm = vec(state.position) - about;
        own += vec(s.impulse);
        spread += vec(s.spread_impulse);
        own_moment += arm.cross(&vec(s.impulse));
        spread_moment += arm.cross(&vec(s.spread_impulse));
        angular += vec(s.angular_impulse);
    }
    assert!(angular.norm() > 0.0);
    assert!((spread - own).norm() <= 1e-12 * own.norm().max(angular.norm() / 1e-3));
    let axis = fiberfoam_core::Vec3::new(1.0, 1.0, 0.0).normalize();
    let transverse = angular - axis * axis.dot(&angular);
    let carried = spread_moment - own_moment;
    assert!(
        (carried - transverse).norm() <= 1e-9 * transverse.norm(),
        "{carried} {transverse}"
    );
}

#[test]
fn reactions_are_booked_only_when_asked_and_oppose_the_drag() {
    let c = new_cloud(&cloud_params());
    add(&c, &fiber_params([1.0, 0.0, 0.0], [0.0; 3]));
    let n = segment_count(&c);
    // A fibre at rest in a uniform stream along y: the fluid gives it a drag along +y
    let v: Vec<f64> = (0..n).flat_map(|_| [0.0, 1e-3, 0.0]).collect();
    let g = vec![0.0; 9 * n];
    let (st, _) = step(&c, 1e-4, &v, &g);
    assert_eq!(st, FIBERFOAM_OK);
    assert!(reactions(&c)
        .iter()
        .all(|r| *r == fiberfoam_segment_reaction::default()));
    assert_eq!(
        unsafe { fiberfoam_cloud_book_reactions(c.0, 1) },
        FIBERFOAM_OK
    );
    let (st, _) = step(&c, 1e-4, &v, &g);
    assert_eq!(st, FIBERFOAM_OK);
    let r = reactions(&c);
    for s in &r {
        // What the fluid got: along -y, and the coefficient's yy entry positive
        assert!(s.impulse[1] < 0.0, "{s:?}");
        assert!(s.impulse[0].abs() < 1e-9 * s.impulse[1].abs(), "{s:?}");
        assert!(s.coefficient[4] > 0.0, "{s:?}");
        // Impulse = -coefficient (u - v) within the step's change of v: same order
        assert!(
            -s.impulse[1] <= s.coefficient[4] * 1e-3 * (1.0 + 1e-12),
            "{s:?}"
        );
    }
    // Wrong length: nothing written, the message names the buffer
    let mut short = vec![fiberfoam_segment_reaction::default(); n - 1];
    let st = unsafe { fiberfoam_cloud_reactions(c.0, short.as_mut_ptr(), n - 1) };
    assert_eq!(st, FIBERFOAM_BUFFER_LENGTH);
    assert!(last_error(&c).contains("reactions"), "{}", last_error(&c));
    assert_eq!(
        unsafe { fiberfoam_cloud_reactions(null(), null_mut(), 0) },
        FIBERFOAM_NULL_POINTER
    );
    // Off again: zero
    assert_eq!(
        unsafe { fiberfoam_cloud_book_reactions(c.0, 0) },
        FIBERFOAM_OK
    );
    assert!(reactions(&c)
        .iter()
        .all(|r| *r == fiberfoam_segment_reaction::default()));
}

#[test]
fn the_two_way_cell_size_sets_the_drag_and_is_checked() {
    let (mut across, mut along) = (0.0, 0.0);
    assert_eq!(
        unsafe { fiberfoam_two_way_radius_per_cell(&mut across, &mut along) },
        FIBERFOAM_OK
    );
    assert!(across > 0.0 && along > 0.0 && across < 1.0 && along < 1.0);
    assert_eq!(
        unsafe { fiberfoam_two_way_radius_per_cell(null_mut(), &mut along) },
        FIBERFOAM_NULL_POINTER
    );
    let c = new_cloud(&cloud_params());
    add(&c, &fiber_params([1.0, 0.0, 0.0], [0.0; 3]));
    let n = segment_count(&c);
    // A fibre at rest in a uniform stream across it: a finer cell gives the segments more drag
    let v: Vec<f64> = (0..n).flat_map(|_| [0.0, 1e-3, 0.0]).collect();
    let g = vec![0.0; 9 * n];
    let speed = |c: &Owned| states(c).iter().map(|s| s.velocity[1]).sum::<f64>() / n as f64;
    let before = states(&c);
    step(&c, 1e-6, &v, &g);
    let whole = speed(&c);
    let p = fiber_params([1.0, 0.0, 0.0], [0.0; 3]);
    let c2 = new_cloud(&cloud_params());
    add(&c2, &p);
    assert_eq!(
        unsafe { fiberfoam_cloud_set_two_way_cell_size(c2.0, 0, 0.3 * p.length) },
        FIBERFOAM_OK
    );
    step(&c2, 1e-6, &v, &g);
    assert!(speed(&c2) > whole, "{} vs {whole}", speed(&c2));
    // Cells too small for the fibre, a negative size, NaN: refused, named, nothing changed
    for bad in [0.5 * p.diameter, -1.0, f64::NAN] {
        assert_eq!(
            unsafe { fiberfoam_cloud_set_two_way_cell_size(c.0, 0, bad) },
            FIBERFOAM_INVALID_PARAMETER
        );
        assert!(last_error(&c).contains("cell size"), "{}", last_error(&c));
    }
    assert_eq!(
        unsafe { fiberfoam_cloud_set_two_way_cell_size(c.0, 7, p.length) },
        FIBERFOAM_FIBER_INDEX
    );
    assert_eq!(
        unsafe { fiberfoam_cloud_set_two_way_cell_size(null_mut(), 0, p.length) },
        FIBERFOAM_NULL_POINTER
    );
    // 0: the whole fibre's drag, as a fibre never given a size
    let c3 = new_cloud(&cloud_params());
    add(&c3, &p);
    for size in [0.3 * p.length, 0.0] {
        assert_eq!(
            unsafe { fiberfoam_cloud_set_two_way_cell_size(c3.0, 0, size) },
            FIBERFOAM_OK
        );
    }
    step(&c3, 1e-6, &v, &g);
    assert_eq!(speed(&c3), whole);
    assert_eq!(before.len(), n);
}

#[test]
fn stresslets_are_recorded_only_when_asked_and_sum_over_the_segments() {
    let c = new_cloud(&cloud_params());
    add(&c, &fiber_params([1.0, 1.0, 0.0], [0.0; 3]));
    let diagnostics = |c: &Owned| {
        let mut d = fiberfoam_fiber_diagnostics::default();
        assert_eq!(
            unsafe { fiberfoam_cloud_fiber_diagnostics(c.0, 0, &mut d) },
            FIBERFOAM_OK
        );
        d
    };
    let (v, g) = shear_inputs(&c, 10.0);
    assert_eq!(step(&c, 1e-4, &v, &g).0, FIBERFOAM_OK);
    assert_eq!(diagnostics(&c).stresslet, [0.0; 6]);
    assert!(states(&c).iter().all(|s| s.stresslet == [0.0; 6]));
    assert_eq!(
        unsafe { fiberfoam_cloud_record_stresslets(c.0, 1) },
        FIBERFOAM_OK
    );
    let (v, g) = shear_inputs(&c, 10.0);
    assert_eq!(step(&c, 1e-4, &v, &g).0, FIBERFOAM_OK);
    let s = diagnostics(&c).stresslet;
    // A fibre at 45 degrees in the shear (y, 0, 0) is stretched: S_xy > 0, in the plane
    assert!(s[1] > 0.0, "{s:?}");
    assert!(
        s[2].abs() < 1e-12 * s[1] && s[4].abs() < 1e-12 * s[1],
        "{s:?}"
    );
    let mut summed = [0.0; 6];
    for st in states(&c) {
        for (a, b) in summed.iter_mut().zip(st.stresslet) {
            *a += b;
        }
    }
    for (a, b) in summed.iter().zip(s) {
        assert!((a - b).abs() <= 1e-14 * s[1], "{summed:?} vs {s:?}");
    }
    assert_eq!(
        unsafe { fiberfoam_cloud_record_stresslets(null_mut(), 1) },
        FIBERFOAM_NULL_POINTER
    );
    assert_eq!(
        unsafe { fiberfoam_cloud_record_stresslets(c.0, 0) },
        FIBERFOAM_OK
    );
    assert_eq!(diagnostics(&c).stresslet, [0.0; 6]);
}

/// Two straight fibres along z in the shear (g y, 0, 0), their axes h = d/2 apart in y,
/// stepped until they have passed each other; returns their final y offset over d and the
/// smallest gap the census saw over d.
fn crossing_offset(contacts: Option<fiberfoam_contact_params>) -> (f64, f64) {
    let c = new_cloud(&cloud_params());
    let d = 5e-5;
    let h = 0.5 * d;
    let a = add(&c, &fiber_params([0.0, 0.0, 1.0], [-3.0 * d, 0.5 * h, 0.0]));
    let b = add(&c, &fiber_params([0.0, 0.0, 1.0], [3.0 * d, -0.5 * h, 0.0]));
    if let Some(p) = contacts {
        let st = unsafe { fiberfoam_cloud_set_contacts(c.0, &p) };
        assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&c));
    }
    let rate = 10.0;
    let mut least_gap = f64::INFINITY;
    let mut totals = fiberfoam_contact_totals::default();
    let mut per_fibre = [fiberfoam_fiber_contacts::default(); 2];
    for _ in 0..1000 {
        let (v, g) = shear_inputs(&c, rate);
        let (st, _) = step(&c, 2e-3, &v, &g);
        assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&c));
        let st =
            unsafe { fiberfoam_cloud_contact_census(c.0, per_fibre.as_mut_ptr(), 2, &mut totals) };
        assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&c));
        least_gap = least_gap.min(totals.min_gap);
        assert_eq!(per_fibre[0].contacts, per_fibre[1].contacts);
    }
    let s = states(&c);
    let (ya, yb) = (s[4 * a].position[1], s[4 * b].position[1]);
    assert!(
        s[4 * a].position[0] > s[4 * b].position[0] + 2.0 * d,
        "not passed yet"
    );
    ((ya - yb) / d, least_gap / d)
}

#[test]
fn contacts_keep_crossing_fibres_apart_and_bad_ones_are_refused() {
    let mut p = fiberfoam_contact_params {
        model: -1,
        static_friction: 0.0,
        kinetic_friction: 0.0,
        repulsion: 0.0,
        repulsion_decay: 0.0,
        repulsion_range: 0.0,
        shear_rate: 0.0,
        tolerance: 0.0,
        max_passes: 0,
    };
    assert_eq!(
        unsafe { fiberfoam_contact_params_default(null_mut()) },
        FIBERFOAM_NULL_POINTER
    );
    assert_eq!(
        unsafe { fiberfoam_contact_params_default(&mut p) },
        FIBERFOAM_OK
    );
    assert_eq!(p.model, FIBERFOAM_CONTACTS_NONE);
    assert_eq!(p.tolerance, 1e-4);

    let c = new_cloud(&cloud_params());
    add(&c, &fiber_params([0.0, 0.0, 1.0], [0.0; 3]));
    let bad_model = fiberfoam_contact_params { model: 7, ..p };
    let st = unsafe { fiberfoam_cloud_set_contacts(c.0, &bad_model) };
    assert_eq!(st, FIBERFOAM_INVALID_PARAMETER);
    assert!(
        last_error(&c).contains("contact_params.model"),
        "{}",
        last_error(&c)
    );
    let bad_friction = fiberfoam_contact_params {
        model: FIBERFOAM_CONTACTS_CONSTRAINT,
        static_friction: 0.2,
        kinetic_friction: 0.3,
        ..p
    };
    let st = unsafe { fiberfoam_cloud_set_contacts(c.0, &bad_friction) };
    assert_eq!(st, FIBERFOAM_INVALID_PARAMETER);
    assert!(
        last_error(&c).contains("kinetic_friction"),
        "{}",
        last_error(&c)
    );
    assert_eq!(
        unsafe { fiberfoam_cloud_set_contacts(c.0, null()) },
        FIBERFOAM_NULL_POINTER
    );
    let bad_box = [1e-3, -1.0, 1e-3];
    let st = unsafe { fiberfoam_cloud_set_contact_box(c.0, bad_box.as_ptr(), 0.0) };
    assert_eq!(st, FIBERFOAM_INVALID_PARAMETER);
    assert!(last_error(&c).contains("box.size"), "{}", last_error(&c));
    let mut totals = fiberfoam_contact_totals {
        passes: 99,
        ..Default::default()
    };
    let mut one = [fiberfoam_fiber_contacts::default(); 2];
    let st = unsafe { fiberfoam_cloud_contact_census(c.0, one.as_mut_ptr(), 2, &mut totals) };
    assert_eq!(st, FIBERFOAM_BUFFER_LENGTH);
    assert_eq!(totals.passes, 99, "written on failure");
    let mut limit = f64::NAN;
    assert_eq!(
        unsafe { fiberfoam_cloud_contact_step_limit(c.0, &mut limit) },
        FIBERFOAM_OK
    );
    assert_eq!(limit, 0.0);

    // Frictionless hard contact: the fibres leave each other one diameter apart in y
    // (docs/contacts.md: the final offset is d, whatever h < d), never overlapping; without
    // contacts they pass through each other at their offset h = d/2.
    let on = fiberfoam_contact_params {
        model: FIBERFOAM_CONTACTS_CONSTRAINT,
        tolerance: 1e-5,
        ..p
    };
    let (offset, least) = crossing_offset(Some(on));
    println!("crossing with contacts: offset {offset:.5} d, smallest gap {least:.3e} d");
    assert!((offset - 1.0).abs() < 0.01, "offset {offset} d");
    assert!(least > -1e-3, "smallest gap {least} d");
    let (offset, least) = crossing_offset(None);
    assert!(
        (offset - 0.5).abs() < 1e-3,
        "offset without contacts {offset} d"
    );
    assert!(least < -0.4, "smallest gap without contacts {least} d");
}

fn contact_memory(c: &Owned) -> Vec<fiberfoam_remembered_contact> {
    let mut n = usize::MAX;
    let st = unsafe { fiberfoam_cloud_contact_memory_len(c.0, &mut n) };
    assert_eq!(st, FIBERFOAM_OK, "{}", last_error(c));
    let mut m = vec![fiberfoam_remembered_contact::default(); n];
    let st = unsafe { fiberfoam_cloud_contact_memory(c.0, m.as_mut_ptr(), n) };
    assert_eq!(st, FIBERFOAM_OK, "{}", last_error(c));
    m
}

/// The contact memory through the ABI: exported from fibres in contact with friction, restored
/// into another cloud (read back the same), and bad calls refused with the buffer or entry
/// named, nothing written and nothing changed.
#[test]
fn contact_memory_round_trips_and_bad_entries_are_refused() {
    let mut p = std::mem::MaybeUninit::<fiberfoam_contact_params>::uninit();
    assert_eq!(
        unsafe { fiberfoam_contact_params_default(p.as_mut_ptr()) },
        FIBERFOAM_OK
    );
    let p = unsafe { p.assume_init() };
    let on = fiberfoam_contact_params {
        model: FIBERFOAM_CONTACTS_CONSTRAINT,
        static_friction: 0.4,
        kinetic_friction: 0.3,
        tolerance: 1e-5,
        ..p
    };
    let d = 5e-5;
    let h = 0.5 * d;
    let build = || {
        let c = new_cloud(&cloud_params());
        add(&c, &fiber_params([0.0, 0.0, 1.0], [-3.0 * d, 0.5 * h, 0.0]));
        add(&c, &fiber_params([0.0, 0.0, 1.0], [3.0 * d, -0.5 * h, 0.0]));
        let st = unsafe { fiberfoam_cloud_set_contacts(c.0, &on) };
        assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&c));
        c
    };
    let c = build();
    assert!(
        contact_memory(&c).is_empty(),
        "nothing before the first step"
    );
    let mut steps = 0;
    while contact_memory(&c).is_empty() {
        let (v, g) = shear_inputs(&c, 10.0);
        let (st, _) = step(&c, 2e-3, &v, &g);
        assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&c));
        steps += 1;
        assert!(steps < 1000, "the fibres never touched");
    }
    let memory = contact_memory(&c);
    let m = memory[0];
    assert_eq!((m.first_fiber, m.second_fiber), (0, 1));
    assert!(m.normal_force > 0.0 && m.sliding <= 1);

    let other = build();
    let st =
        unsafe { fiberfoam_cloud_restore_contact_memory(other.0, memory.as_ptr(), memory.len()) };
    assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&other));
    assert_eq!(contact_memory(&other), memory);

    // The contacts' order by keys: the second fibre first, the memory turned round (the
    // friction on the new second segment); bad keys refused, named, nothing changed.
    let st = unsafe { fiberfoam_cloud_set_contact_order(other.0, [5u64, 2].as_ptr(), 2) };
    assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&other));
    let turned = contact_memory(&other);
    assert_eq!((turned[0].first_fiber, turned[0].second_fiber), (1, 0));
    assert_eq!(turned[0].first_segment, memory[0].second_segment);
    assert_eq!(turned[0].friction.map(|f| -f), memory[0].friction);
    for (keys, len, status, named) in [
        (&[1u64][..], 1, FIBERFOAM_INVALID_PARAMETER, "contact_order"),
        (
            &[3u64, 3][..],
            2,
            FIBERFOAM_INVALID_PARAMETER,
            "contact_order[1]",
        ),
    ] {
        let st = unsafe { fiberfoam_cloud_set_contact_order(other.0, keys.as_ptr(), len) };
        assert_eq!(st, status);
        assert!(last_error(&other).contains(named), "{}", last_error(&other));
    }
    let st = unsafe { fiberfoam_cloud_set_contact_order(other.0, null(), 2) };
    assert_eq!(st, FIBERFOAM_NULL_POINTER);
    assert_eq!(contact_memory(&other), turned, "changed by refused keys");
    let st = unsafe { fiberfoam_cloud_set_contact_order(other.0, [0u64, 1].as_ptr(), 2) };
    assert_eq!(st, FIBERFOAM_OK, "{}", last_error(&other));
    assert_eq!(contact_memory(&other), memory, "turned back");

    // Export: NULL and wrong lengths, the buffer untouched.
    let n = memory.len();
    assert_eq!(
        unsafe { fiberfoam_cloud_contact_memory_len(null(), &mut 0) },
        FIBERFOAM_NULL_POINTER
    );
    assert_eq!(
        unsafe { fiberfoam_cloud_contact_memory_len(c.0, null_mut()) },
        FIBERFOAM_NULL_POINTER
    );
    assert!(last_error(&c).contains("len_out"), "{}", last_error(&c));
    let marker = fiberfoam_remembered_contact {
        point: 77,
        ..Default::default()
    };
    let mut out = vec![marker; n + 1];
    let st = unsafe { fiberfoam_cloud_contact_memory(c.0, out.as_mut_ptr(), n + 1) };
    assert_eq!(st, FIBERFOAM_BUFFER_LENGTH);
    assert!(last_error(&c).contains("'out'"), "{}", last_error(&c));
    assert!(out.iter().all(|o| *o == marker), "written on failure");
    let st = unsafe { fiberfoam_cloud_contact_memory(c.0, null_mut(), n) };
    assert_eq!(st, FIBERFOAM_NULL_POINTER);

    // Restore: NULL, and bad entries named; the memory unchanged.
    let st = unsafe { fiberfoam_cloud_restore_contact_memory(other.0, null(), 1) };
    assert_eq!(st, FIBERFOAM_NULL_POINTER);
    assert!(
        last_error(&other).contains("memory"),
        "{}",
        last_error(&other)
    );
    let bad = [
        (
            fiberfoam_remembered_contact {
                second_fiber: 5,
                ..m
            },
            "memory[1].second",
        ),
        (
            fiberfoam_remembered_contact {
                first_segment: 4,
                ..m
            },
            "memory[1].first",
        ),
        (
            fiberfoam_remembered_contact { point: 3, ..m },
            "memory[1].point",
        ),
        (
            fiberfoam_remembered_contact { sliding: 2, ..m },
            "memory[1].sliding",
        ),
        (
            fiberfoam_remembered_contact {
                normal_force: -1.0,
                ..m
            },
            "memory[1].normal_force",
        ),
        (
            fiberfoam_remembered_contact {
                friction: [0.0, f64::NAN, 0.0],
                ..m
            },
            "memory[1].friction",
        ),
    ];
    let good = fiberfoam_remembered_contact {
        point: if m.point == 0 { 1 } else { 0 },
        ..m
    };
    for (entry, name) in bad {
        let both = [good, entry];
        let st = unsafe { fiberfoam_cloud_restore_contact_memory(other.0, both.as_ptr(), 2) };
        assert_eq!(st, FIBERFOAM_INVALID_PARAMETER, "{name}");
        assert!(
            last_error(&other).contains(name),
            "{} names {name}",
            last_error(&other)
        );
        assert_eq!(
            contact_memory(&other),
            memory,
            "changed by a refused {name}"
        );
    }
    // NULL with 0 forgets the memory.
    let st = unsafe { fiberfoam_cloud_restore_contact_memory(other.0, null(), 0) };
    assert_eq!(st, FIBERFOAM_OK);
    assert!(contact_memory(&other).is_empty());
}
