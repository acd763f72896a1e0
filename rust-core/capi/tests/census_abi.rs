//! The bad-input census of the C ABI: each case is a call with bad input, the status it must
//! return and a substring of `fiberfoam_cloud_last_error` (or `fiberfoam_last_error`), and the
//! cloud's state must be unchanged by the failing call. Classified as clear / vague (right
//! status, message lacks the text) / silent (FIBERFOAM_OK) / crash (FIBERFOAM_PANIC) / data loss
//! (the state changed). Run with `-- --nocapture` for the table.

use fiberfoam_capi::fiberfoam_status::*;
use fiberfoam_capi::*;
use std::ffi::{c_char, CStr};
use std::ptr::{null, null_mut};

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

fn fiber_params() -> fiberfoam_fiber_params {
    let mut p = fiberfoam_fiber_params::default();
    assert_eq!(
        unsafe { fiberfoam_fiber_params_default(&mut p) },
        FIBERFOAM_OK
    );
    p.segments = 4;
    p.length = 1e-3;
    p.diameter = 5e-5;
    p
}

/// A cloud with one good fibre of 4 segments.
fn cloud() -> Owned {
    let mut c = null_mut();
    assert_eq!(
        unsafe { fiberfoam_cloud_new(&cloud_params(), &mut c) },
        FIBERFOAM_OK
    );
    let mut f = 0;
    assert_eq!(
        unsafe { fiberfoam_cloud_add_fiber(c, &fiber_params(), &mut f) },
        FIBERFOAM_OK
    );
    Owned(c)
}

fn message(c: *const fiberfoam_cloud) -> String {
    let mut buf = [0 as c_char; 1024];
    let mut n = 0;
    let st = if c.is_null() {
        unsafe { fiberfoam_last_error(buf.as_mut_ptr(), buf.len(), &mut n) }
    } else {
        unsafe { fiberfoam_cloud_last_error(c, buf.as_mut_ptr(), buf.len(), &mut n) }
    };
    assert_eq!(st, FIBERFOAM_OK);
    unsafe { CStr::from_ptr(buf.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

/// Everything a failing call must leave as it was.
fn state(c: &Owned) -> (usize, Vec<fiberfoam_segment_state>, f64) {
    let mut n = 0;
    unsafe { fiberfoam_cloud_fiber_count(c.0, &mut n) };
    let mut segments = 0;
    unsafe { fiberfoam_cloud_segment_count(c.0, &mut segments) };
    let mut s = vec![fiberfoam_segment_state::default(); segments];
    unsafe { fiberfoam_cloud_segment_states(c.0, s.as_mut_ptr(), s.len()) };
    let mut t = 0.0;
    unsafe { fiberfoam_cloud_time(c.0, &mut t) };
    (n, s, t)
}

type Call = Box<dyn Fn(&Owned) -> fiberfoam_status>;

fn step(c: &Owned, dt: f64, velocity: &[f64], grad: &[f64]) -> fiberfoam_status {
    unsafe {
        fiberfoam_cloud_step(
            c.0,
            dt,
            velocity.as_ptr(),
            velocity.len(),
            grad.as_ptr(),
            grad.len(),
            null_mut(),
        )
    }
}

fn add(c: &Owned, edit: impl Fn(&mut fiberfoam_fiber_params)) -> fiberfoam_status {
    let mut p = fiber_params();
    edit(&mut p);
    let mut f = usize::MAX;
    let st = unsafe { fiberfoam_cloud_add_fiber(c.0, &p, &mut f) };
    assert!(st != FIBERFOAM_OK || f != usize::MAX);
    st
}

fn restore(c: &Owned, edit: impl Fn(&mut [fiberfoam_segment_state])) -> fiberfoam_status {
    let mut s = vec![fiberfoam_segment_state::default(); 4];
    unsafe { fiberfoam_cloud_segment_states(c.0, s.as_mut_ptr(), 4) };
    edit(&mut s);
    unsafe { fiberfoam_cloud_restore_fiber(c.0, 0, s.as_ptr(), s.len()) }
}

fn cases() -> Vec<(&'static str, Call, fiberfoam_status, &'static str)> {
    let v12 = vec![0.0; 12];
    let g36 = vec![0.0; 36];
    vec![
        (
            "add: NULL params",
            Box::new(|c: &Owned| unsafe { fiberfoam_cloud_add_fiber(c.0, null(), &mut 0) }),
            FIBERFOAM_NULL_POINTER,
            "'params' is NULL",
        ),
        (
            "add: NULL fiber_out",
            Box::new(|c: &Owned| unsafe {
                fiberfoam_cloud_add_fiber(c.0, &fiber_params(), null_mut())
            }),
            FIBERFOAM_NULL_POINTER,
            "'fiber_out' is NULL",
        ),
        (
            "replace: an active fibre",
            Box::new(|c: &Owned| unsafe { fiberfoam_cloud_replace_fiber(c.0, 0, &fiber_params()) }),
            FIBERFOAM_INVALID_PARAMETER,
            "an inactive fibre",
        ),
        (
            "replace: NULL params",
            Box::new(|c: &Owned| unsafe { fiberfoam_cloud_replace_fiber(c.0, 0, null()) }),
            FIBERFOAM_NULL_POINTER,
            "'params' is NULL",
        ),
        (
            "replace: fibre index 7",
            Box::new(|c: &Owned| unsafe { fiberfoam_cloud_replace_fiber(c.0, 7, &fiber_params()) }),
            FIBERFOAM_FIBER_INDEX,
            "fibre index 7",
        ),
        (
            "add: segments 0",
            Box::new(|c: &Owned| add(c, |p| p.segments = 0)),
            FIBERFOAM_INVALID_PARAMETER,
            "fiber.segments",
        ),
        (
            "add: segments u32::MAX",
            Box::new(|c: &Owned| add(c, |p| p.segments = u32::MAX)),
            FIBERFOAM_INVALID_PARAMETER,
            "at most 100000",
        ),
        (
            "add: length NaN",
            Box::new(|c: &Owned| add(c, |p| p.length = f64::NAN)),
            FIBERFOAM_INVALID_PARAMETER,
            "fiber.length",
        ),
        (
            "add: length 1e308",
            Box::new(|c: &Owned| {
                add(c, |p| {
                    p.length = 1e308;
                    p.diameter = 1e305;
                })
            }),
            FIBERFOAM_INVALID_PARAMETER,
            "derived quantities are finite",
        ),
        (
            "add: direction NaN",
            Box::new(|c: &Owned| add(c, |p| p.direction = [f64::NAN, 0.0, 0.0])),
            FIBERFOAM_INVALID_PARAMETER,
            "fiber.direction",
        ),
        (
            "add: direction zero",
            Box::new(|c: &Owned| add(c, |p| p.direction = [0.0; 3])),
            FIBERFOAM_INVALID_PARAMETER,
            "a non-zero vector",
        ),
        (
            "add: centre 1e200",
            Box::new(|c: &Owned| add(c, |p| p.centre = [1e200, 0.0, 0.0])),
            FIBERFOAM_INVALID_PARAMETER,
            "fiber.centre",
        ),
        (
            "add: flag 2",
            Box::new(|c: &Owned| add(c, |p| p.has_shear_modulus = 2)),
            FIBERFOAM_INVALID_PARAMETER,
            "has_shear_modulus",
        ),
        (
            "add: constraint 7",
            Box::new(|c: &Owned| add(c, |p| p.constraint = 7)),
            FIBERFOAM_INVALID_PARAMETER,
            "constraint",
        ),
        (
            "step: velocity too short",
            Box::new(move |c: &Owned| step(c, 1e-3, &[0.0; 11], &[0.0; 36])),
            FIBERFOAM_BUFFER_LENGTH,
            "velocity",
        ),
        (
            "step: grad_u too long",
            Box::new(move |c: &Owned| step(c, 1e-3, &[0.0; 12], &[0.0; 37])),
            FIBERFOAM_BUFFER_LENGTH,
            "grad_u",
        ),
        (
            "step: NaN velocity",
            Box::new(move |c: &Owned| step(c, 1e-3, &[f64::NAN; 12], &[0.0; 36])),
            FIBERFOAM_NON_FINITE,
            "velocity",
        ),
        (
            "step: huge velocity 1e300",
            Box::new(move |c: &Owned| step(c, 1.0, &[1e300; 12], &[0.0; 36])),
            FIBERFOAM_NON_FINITE,
            "last good state is kept",
        ),
        (
            "step: dt 0",
            Box::new(move |c: &Owned| step(c, 0.0, &v12, &g36)),
            FIBERFOAM_INVALID_PARAMETER,
            "'dt' = 0",
        ),
        (
            "step: dt NaN",
            Box::new(|c: &Owned| step(c, f64::NAN, &[0.0; 12], &[0.0; 36])),
            FIBERFOAM_INVALID_PARAMETER,
            "'dt' = NaN",
        ),
        (
            "step: NULL velocity",
            Box::new(|c: &Owned| unsafe {
                fiberfoam_cloud_step(c.0, 1e-3, null(), 12, [0.0; 36].as_ptr(), 36, null_mut())
            }),
            FIBERFOAM_NULL_POINTER,
            "velocity",
        ),
        (
            "centres: wrong length",
            Box::new(|c: &Owned| unsafe {
                fiberfoam_cloud_segment_centres(c.0, [0.0; 6].as_mut_ptr(), 6)
            }),
            FIBERFOAM_BUFFER_LENGTH,
            "centres",
        ),
        (
            "active: no such fibre",
            Box::new(|c: &Owned| unsafe { fiberfoam_cloud_fiber_active(c.0, 99, &mut 0) }),
            FIBERFOAM_FIBER_INDEX,
            "99",
        ),
        (
            "set_time: inf",
            Box::new(|c: &Owned| unsafe { fiberfoam_cloud_set_time(c.0, f64::INFINITY) }),
            FIBERFOAM_INVALID_PARAMETER,
            "time",
        ),
        (
            "restore: NaN position",
            Box::new(|c: &Owned| restore(c, |s| s[1].position[0] = f64::NAN)),
            FIBERFOAM_NON_FINITE,
            "states",
        ),
        (
            "restore: wrong fibre field",
            Box::new(|c: &Owned| restore(c, |s| s[0].fiber = 3)),
            FIBERFOAM_INVALID_PARAMETER,
            "states[0].fiber",
        ),
        (
            "restore: broken chain",
            Box::new(|c: &Owned| restore(c, |s| s[2].position[1] += 1.0)),
            FIBERFOAM_INVALID_PARAMETER,
            "closed",
        ),
        (
            "restore: too few states",
            Box::new(|c: &Owned| unsafe {
                fiberfoam_cloud_restore_fiber(
                    c.0,
                    0,
                    [fiberfoam_segment_state::default(); 2].as_ptr(),
                    2,
                )
            }),
            FIBERFOAM_BUFFER_LENGTH,
            "states",
        ),
        (
            "write_vtk: bad UTF-8 name",
            Box::new(|c: &Owned| unsafe {
                fiberfoam_cloud_write_vtk(c.0, c"/tmp".as_ptr(), c"bad\xff".as_ptr(), 1.0)
            }),
            FIBERFOAM_INVALID_UTF8,
            "UTF-8",
        ),
        (
            "write_vtk: directory in a file",
            Box::new(|c: &Owned| unsafe {
                fiberfoam_cloud_write_vtk(c.0, c"/proc/version/dir".as_ptr(), c"f".as_ptr(), 1.0)
            }),
            FIBERFOAM_IO,
            "/proc/version/dir",
        ),
    ]
}

#[test]
fn census_of_the_c_abi() {
    let (mut clear, mut vague, mut silent, mut crash, mut lost) = (0, 0, 0, 0, 0);
    let mut table = String::new();
    let all = cases();
    for (name, call, status, expect) in &all {
        let c = cloud();
        let before = state(&c);
        let st = call(&c);
        let m = message(c.0);
        let changed = state(&c) != before;
        let verdict = if changed {
            lost += 1;
            "DATA LOSS"
        } else if st == FIBERFOAM_PANIC {
            crash += 1;
            "CRASH"
        } else if st == FIBERFOAM_OK {
            silent += 1;
            "SILENT"
        } else if st == *status && m.contains(expect) {
            clear += 1;
            "clear"
        } else {
            vague += 1;
            "VAGUE"
        };
        table.push_str(&format!("{verdict:9} {name:30} {st:?}: {m}\n"));
    }
    // The cloud constructor itself.
    let mut p = cloud_params();
    p.viscosity = f64::NAN;
    let mut out = null_mut();
    let st = unsafe { fiberfoam_cloud_new(&p, &mut out) };
    let m = message(null());
    if st == FIBERFOAM_INVALID_PARAMETER && m.contains("viscosity") && out.is_null() {
        clear += 1;
    } else {
        vague += 1;
    }
    table.push_str(&format!("cloud_new: NaN viscosity        {st:?}: {m}\n"));
    let total = all.len() + 1;
    table.push_str(&format!(
        "{total} cases: {clear} clear, {vague} vague, {silent} silent, {crash} crash, {lost} data loss\n"
    ));
    println!("census of the C ABI:\n{table}");
    assert_eq!(clear, total, "{table}");
}
