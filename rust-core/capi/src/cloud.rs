//! The fibre cloud handle and its functions.
//!
//! Longer than the project's 700 lines on purpose: it is the whole exported surface of the
//! handle, each function its pointer and length checks, its panic boundary and one call into
//! the core, read together so that the ABI's conventions are seen to hold everywhere.

use std::ffi::{c_char, CStr};
use std::path::Path;

use fiberfoam_core::{Cloud, Mat3, SampledFlow, SegmentInternalLoad, SegmentState, Vec3};

use crate::params::{fiberfoam_cloud_params, fiberfoam_fiber_params};
use crate::status::{
    copy_message, fiberfoam_status, guard, set_thread_error, ErrorSlot, Failure, Sink,
};

/// A cloud of fibres in one fluid. Opaque: created by `fiberfoam_cloud_new`, owned by the
/// caller, released with `fiberfoam_cloud_free`. One thread at a time may call a function that
/// takes a non-const `fiberfoam_cloud *`; functions taking a `const fiberfoam_cloud *` may run
/// concurrently with each other.
pub struct fiberfoam_cloud {
    cloud: Cloud,
    /// Scratch: the active segment centres at the start of a step (3 per segment).
    centres: Vec<f64>,
    /// Scratch: the velocity gradient transposed into the core's `L_ij = dv_i/dx_j`.
    gradient: Vec<f64>,
    last_error: ErrorSlot,
}

impl fiberfoam_cloud {
    /// The core's cloud, for the functions of the other modules.
    pub(crate) fn cloud(&self) -> &Cloud {
        &self.cloud
    }
}

/// Step report: what one `fiberfoam_cloud_step` did.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct fiberfoam_step_report {
    /// Cloud time after the step, s.
    pub time: f64,
    /// Largest sub-step count of any fibre in this step.
    pub max_substeps: u32,
    /// Sub-steps summed over fibres.
    pub total_substeps: u64,
}

/// The state of one segment.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct fiberfoam_segment_state {
    /// Fibre index.
    pub fiber: usize,
    /// Segment index within the fibre.
    pub segment: usize,
    /// Centre, m.
    pub position: [f64; 3],
    /// Orientation, row-major 3x3; its COLUMNS are the segment's x, y, z axes (z along the
    /// segment): `frame[3 * i + j]` is component i of axis j.
    pub frame: [f64; 9],
    /// Velocity of the centre, m/s.
    pub velocity: [f64; 3],
    /// Angular velocity, rad/s.
    pub angular_velocity: [f64; 3],
    /// Segment length, m (output only).
    pub length: f64,
    /// Segment diameter, m (output only).
    pub diameter: f64,
    /// Deviation of the bend from equilibrium at the joint with the previous segment, rad; 0 for
    /// segment 0 (output only).
    pub bend_angle: f64,
    /// Deviation of the twist from equilibrium at the joint with the previous segment, rad; 0
    /// for segment 0 (output only).
    pub twist_angle: f64,
    /// Tension at the segment's centre in the fibre's last sub-step, N: the mean of the axial
    /// connectivity forces at its two ends (zero at a free end); negative is compression; 0
    /// before the first step (output only).
    pub tension: f64,
    /// Bending moment at the segment's centre, N m: the mean of the elastic moments k_b times
    /// the bend at its two ends (zero at the ends of the fibre; output only).
    pub bending_moment: f64,
    /// The segment's share of its fibre's stresslet in the last sub-step, N m, in OpenFOAM's
    /// symmTensor order xx, xy, xz, yy, yz, zz: the moment of the fluid's force on it about the
    /// fibre's centre plus its own moment (the shares of a fibre sum to the diagnostics'
    /// `stresslet`); zero unless `fiberfoam_cloud_record_stresslets` is on (output only).
    pub stresslet: [f64; 6],
}

/// Diagnostics of one fibre.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct fiberfoam_fiber_diagnostics {
    /// Last end point minus first end point, m.
    pub end_to_end: [f64; 3],
    /// Sum of the joint gaps divided by the fibre length.
    pub length_error: f64,
    /// Largest deviation of a bend from the equilibrium shape, rad.
    pub max_bend_angle: f64,
    /// Largest deviation of a twist from the equilibrium shape, rad.
    pub max_twist_angle: f64,
    /// Sub-steps of the last step.
    pub substeps: u32,
    /// Segments whose aspect ratio l/d lies below FIBERFOAM_COX_FIT_MIN_ASPECT_RATIO: accepted,
    /// but Cox's equivalent aspect ratio is extrapolated there (worth a warning). Constant in
    /// time; 0 when every segment is inside the fit's range.
    pub extrapolated_drag_segments: u32,
    /// The smallest segment aspect ratio l/d of the fibre.
    pub min_segment_aspect_ratio: f64,
    /// Centre of mass, m.
    pub centre: [f64; 3],
    /// The tension of the largest magnitude at the fibre's joints and ends in its last
    /// sub-step, N (negative: the largest compression); at least the largest of its segments'.
    pub max_tension: f64,
    /// The largest bending moment at a joint, N m.
    pub max_bending_moment: f64,
    /// The elastoviscous number 8 pi eta gamma L^4 / (E I c), c = -ln(eps^2 e), eps = d / 2L,
    /// with gamma the largest strain rate sqrt(2 E:E) at the fibre in its last sub-step (0
    /// before the first step; +inf for E = 0).
    pub elastoviscous_number: f64,
    /// The stresslet, N m: the symmetric first moment of the fluid's forces on the fibre about
    /// its centre in its last sub-step (the full moment, trace included; the deviatoric part is
    /// the particle stress of rheology), in OpenFOAM's symmTensor order xx, xy, xz, yy, yz, zz.
    /// Positive xy for a fibre aligned with p_x p_y > 0 in the shear (y, 0, 0): extra
    /// viscosity. Zero unless `fiberfoam_cloud_record_stresslets` is on, and before the first
    /// step.
    pub stresslet: [f64; 6],
}

/// Smallest segment aspect ratio l/d inside the range of Cox's fit (the core's
/// `COX_FIT_MIN_ASPECT_RATIO`, tested); fibres are accepted down to l/d = 2.
pub const FIBERFOAM_COX_FIT_MIN_ASPECT_RATIO: f64 = 3.0;

/// Time-step limits of one fibre, s; +inf where a limit does not apply.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct fiberfoam_time_step_limits {
    /// Explicit bending torque against the implicit rotational drag and inertia; +inf with
    /// FIBERFOAM_BENDING_IMPLICIT, which has no bending limit.
    pub bending: f64,
    /// Explicit twisting torque against the implicit axial drag and inertia.
    pub twisting: f64,
    /// Paper Eq. 32, m/(eta l): a relaxation time scale, not a limit.
    pub inertial_relaxation: f64,
    /// The limit that binds: min(bending, twisting).
    pub binding: f64,
    /// The bending limit of the explicit scheme, whichever scheme is selected (what
    /// FIBERFOAM_BENDING_EXPLICIT would need).
    pub explicit_bending: f64,
}

/// Runs `body` on a non-NULL handle; a NULL handle is reported in this thread's slot.
pub(crate) fn with_cloud<F>(cloud: *const fiberfoam_cloud, body: F) -> fiberfoam_status
where
    F: FnOnce(&fiberfoam_cloud) -> Result<(), Failure>,
{
    if cloud.is_null() {
        set_thread_error("argument 'cloud' is NULL".to_string());
        return fiberfoam_status::FIBERFOAM_NULL_POINTER;
    }
    // SAFETY: non-NULL; the caller passes a handle from `fiberfoam_cloud_new` not yet freed.
    let handle = unsafe { &*cloud };
    guard(Sink::Handle(&handle.last_error), || body(handle))
}

/// As `with_cloud`, for functions that change the cloud.
pub(crate) fn with_cloud_mut<F>(cloud: *mut fiberfoam_cloud, body: F) -> fiberfoam_status
where
    F: FnOnce(&mut Cloud, &mut Vec<f64>, &mut Vec<f64>) -> Result<(), Failure>,
{
    if cloud.is_null() {
        set_thread_error("argument 'cloud' is NULL".to_string());
        return fiberfoam_status::FIBERFOAM_NULL_POINTER;
    }
    // SAFETY: non-NULL; the caller passes a handle from `fiberfoam_cloud_new` not yet freed,
    // and no other thread uses it during this call.
    let handle = unsafe { &mut *cloud };
    let fiberfoam_cloud {
        cloud,
        centres,
        gradient,
        last_error,
    } = handle;
    guard(Sink::Handle(last_error), || body(cloud, centres, gradient))
}

pub(crate) fn check_out<T>(p: *mut T, name: &str) -> Result<(), Failure> {
    if p.is_null() {
        Err(Failure::null(name))
    } else {
        Ok(())
    }
}

/// A caller's input buffer as a slice, after the NULL and length checks. NULL is accepted for
/// an empty buffer.
///
/// # Safety
/// `p` must be NULL or valid for reading `len` values.
unsafe fn input<'a, T>(
    p: *const T,
    len: usize,
    name: &str,
    expected: usize,
) -> Result<&'a [T], Failure> {
    if p.is_null() && len != 0 {
        return Err(Failure::null(name));
    }
    if len != expected {
        return Err(Failure::buffer_length(name, expected, len));
    }
    if len == 0 {
        return Ok(&[]);
    }
    // SAFETY: non-NULL and valid for `len` values by the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts(p, len) })
}

/// A caller's output buffer as a slice, after the NULL and length checks.
///
/// # Safety
/// `p` must be NULL or valid for writing `len` values.
pub(crate) unsafe fn output<'a, T>(
    p: *mut T,
    len: usize,
    name: &str,
    expected: usize,
) -> Result<&'a mut [T], Failure> {
    if p.is_null() && len != 0 {
        return Err(Failure::null(name));
    }
    if len != expected {
        return Err(Failure::buffer_length(name, expected, len));
    }
    if len == 0 {
        return Ok(&mut []);
    }
    // SAFETY: non-NULL and valid for writing `len` values by the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, len) })
}

pub(crate) fn check_fiber(cloud: &Cloud, fiber: usize) -> Result<(), Failure> {
    if fiber < cloud.fiber_count() {
        Ok(())
    } else {
        Err(fiberfoam_core::Error::FiberIndex {
            index: fiber,
            count: cloud.fiber_count(),
        }
        .into())
    }
}

/// Fails with FIBERFOAM_NON_FINITE at the first non-finite value of a per-segment buffer.
fn check_finite(values: &[f64], per_segment: usize, name: &str) -> Result<(), Failure> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(Failure::new(
            fiberfoam_status::FIBERFOAM_NON_FINITE,
            format!(
                "buffer '{name}' holds the non-finite value {} at index {i} (active segment {}, \
                 component {})",
                values[i],
                i / per_segment,
                i % per_segment
            ),
        )),
    }
}

fn c_string<'a>(p: *const c_char, name: &str) -> Result<&'a str, Failure> {
    if p.is_null() {
        return Err(Failure::null(name));
    }
    // SAFETY: non-NULL; the caller passes a NUL-terminated string.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str().map_err(|e| {
        Failure::new(
            fiberfoam_status::FIBERFOAM_INVALID_UTF8,
            format!("argument '{name}' is not valid UTF-8: {e}"),
        )
    })
}

/// Creates an empty cloud. On success `*cloud_out` receives a new handle that the caller owns
/// and must release with `fiberfoam_cloud_free`; `params` is only read (the caller keeps it).
/// On failure `*cloud_out` is not written and the message is in `fiberfoam_last_error`.
///
/// Returns FIBERFOAM_NULL_POINTER (`params` or `cloud_out` NULL) or
/// FIBERFOAM_INVALID_PARAMETER (the message names the field).
///
/// # Safety
/// `params` must be NULL or point to a readable `fiberfoam_cloud_params`; `cloud_out` must be
/// NULL or point to a writable `fiberfoam_cloud *`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_new(
    params: *const fiberfoam_cloud_params,
    cloud_out: *mut *mut fiberfoam_cloud,
) -> fiberfoam_status {
    guard(Sink::Thread, || {
        if params.is_null() {
            return Err(Failure::null("params"));
        }
        check_out(cloud_out, "cloud_out")?;
        // SAFETY: non-NULL and readable by the caller's contract.
        let params = unsafe { params.read() };
        let cloud = Cloud::new(params.to_core()?)?;
        let handle = Box::new(fiberfoam_cloud {
            cloud,
            centres: Vec::new(),
            gradient: Vec::new(),
            last_error: ErrorSlot::default(),
        });
        // SAFETY: non-NULL and writable by the caller's contract.
        unsafe { cloud_out.write(Box::into_raw(handle)) };
        Ok(())
    })
}

/// Releases a cloud created by `fiberfoam_cloud_new`, with everything it owns. NULL is
/// accepted and does nothing. The handle must not be used afterwards.
///
/// # Safety
/// `cloud` must be NULL or a handle from `fiberfoam_cloud_new` that was not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_free(cloud: *mut fiberfoam_cloud) {
    if cloud.is_null() {
        return;
    }
    // Dropping owns no foreign resources; a panic here is caught so it cannot cross the ABI.
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        // SAFETY: a handle from `Box::into_raw` in `fiberfoam_cloud_new`, freed once.
        drop(unsafe { Box::from_raw(cloud) });
    }));
}

/// Adds a fibre in its equilibrium shape, at rest; `*fiber_out` receives its index (fibres are
/// numbered 0, 1, ... in the order they are added). `params` is only read. A cloud that has
/// stepped takes new fibres too (injection over time): the fibre joins at the cloud's time, its
/// segments after every active segment, and the next step takes it along as a fresh cloud
/// started at that time would.
///
/// Returns FIBERFOAM_NULL_POINTER or FIBERFOAM_INVALID_PARAMETER (the message names the field).
///
/// # Safety
/// `cloud` must be NULL or a live handle; `params` NULL or a readable
/// `fiberfoam_fiber_params`; `fiber_out` NULL or a writable `size_t`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_add_fiber(
    cloud: *mut fiberfoam_cloud,
    params: *const fiberfoam_fiber_params,
    fiber_out: *mut usize,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        if params.is_null() {
            return Err(Failure::null("params"));
        }
        check_out(fiber_out, "fiber_out")?;
        // SAFETY: non-NULL and readable by the caller's contract.
        let spec = unsafe { params.read() }.to_core()?;
        let index = cloud.add_fiber(&spec)?;
        // SAFETY: non-NULL and writable by the caller's contract.
        unsafe { fiber_out.write(index) };
        Ok(())
    })
}

/// Builds a new fibre from `params` in the place of the inactive fibre `fiber` (one given to
/// `fiberfoam_cloud_deactivate_fiber`), in its equilibrium shape at rest; it is active again
/// under the same index. A host that moves fibres between clouds (a decomposed run handing a
/// fibre to the processor it moved into) reuses the places of the fibres it gave away, so a
/// cloud holds as many fibres as it steps at once. `params` is only read. Restore the fibre's
/// state with `fiberfoam_cloud_restore_fiber`.
///
/// On error nothing changes. Returns FIBERFOAM_NULL_POINTER, FIBERFOAM_FIBER_INDEX or
/// FIBERFOAM_INVALID_PARAMETER (the fibre is active, or a field of `params` is invalid; the
/// message names it).
///
/// # Safety
/// `cloud` must be NULL or a live handle; `params` NULL or a readable `fiberfoam_fiber_params`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_replace_fiber(
    cloud: *mut fiberfoam_cloud,
    fiber: usize,
    params: *const fiberfoam_fiber_params,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        if params.is_null() {
            return Err(Failure::null("params"));
        }
        check_fiber(cloud, fiber)?;
        // SAFETY: non-NULL and readable by the caller's contract.
        let spec = unsafe { params.read() }.to_core()?;
        cloud.replace_fiber(fiber, &spec)?;
        Ok(())
    })
}

/// `*count_out` receives the number of fibres ever added, active or not.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `count_out` NULL or a writable `size_t`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_fiber_count(
    cloud: *const fiberfoam_cloud,
    count_out: *mut usize,
) -> fiberfoam_status {
    with_cloud(cloud, |h| {
        check_out(count_out, "count_out")?;
        // SAFETY: non-NULL and writable by the caller's contract.
        unsafe { count_out.write(h.cloud.fiber_count()) };
        Ok(())
    })
}

/// `*count_out` receives the number of active segments: the segments of the active fibres,
/// which is the length (in segments) of every per-segment buffer.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `count_out` NULL or a writable `size_t`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_segment_count(
    cloud: *const fiberfoam_cloud,
    count_out: *mut usize,
) -> fiberfoam_status {
    with_cloud(cloud, |h| {
        check_out(count_out, "count_out")?;
        // SAFETY: non-NULL and writable by the caller's contract.
        unsafe { count_out.write(h.cloud.active_segment_count()) };
        Ok(())
    })
}

/// `*active_out` receives 1 when fibre `fiber` is still stepped, 0 after
/// `fiberfoam_cloud_deactivate_fiber`.
///
/// Returns FIBERFOAM_FIBER_INDEX when `fiber` >= the fibre count.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `active_out` NULL or a writable `int32_t`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_fiber_active(
    cloud: *const fiberfoam_cloud,
    fiber: usize,
    active_out: *mut i32,
) -> fiberfoam_status {
    with_cloud(cloud, |h| {
        check_out(active_out, "active_out")?;
        check_fiber(&h.cloud, fiber)?;
        // SAFETY: non-NULL and writable by the caller's contract.
        unsafe { active_out.write(h.cloud.is_active(fiber).into()) };
        Ok(())
    })
}

/// Stops stepping and reporting fibre `fiber` (it left the domain): its segments leave every
/// per-segment buffer. Its index stays valid; deactivating twice is not an error.
///
/// Returns FIBERFOAM_FIBER_INDEX when `fiber` >= the fibre count.
///
/// # Safety
/// `cloud` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_deactivate_fiber(
    cloud: *mut fiberfoam_cloud,
    fiber: usize,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| Ok(cloud.deactivate(fiber)?))
}

/// `*time_out` receives the cloud time, s.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `time_out` NULL or a writable `double`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_time(
    cloud: *const fiberfoam_cloud,
    time_out: *mut f64,
) -> fiberfoam_status {
    with_cloud(cloud, |h| {
        check_out(time_out, "time_out")?;
        // SAFETY: non-NULL and writable by the caller's contract.
        unsafe { time_out.write(h.cloud.time()) };
        Ok(())
    })
}

/// Sets the cloud time, s (restart).
///
/// Returns FIBERFOAM_INVALID_PARAMETER when `time` is not finite.
///
/// # Safety
/// `cloud` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_set_time(
    cloud: *mut fiberfoam_cloud,
    time: f64,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        if !time.is_finite() {
            return Err(Failure::invalid("time", time, "a finite time in s"));
        }
        cloud.set_time(time);
        Ok(())
    })
}

/// Writes the active segment centres, 3 doubles each, into `centres` (owned by the caller);
/// `centres_len` must be 3 * segment count (NULL is accepted when it is 0).
///
/// Returns FIBERFOAM_NULL_POINTER or FIBERFOAM_BUFFER_LENGTH.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `centres` NULL or writable for `centres_len` doubles.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_segment_centres(
    cloud: *const fiberfoam_cloud,
    centres: *mut f64,
    centres_len: usize,
) -> fiberfoam_status {
    with_cloud(cloud, |h| {
        let n = h.cloud.active_segment_count();
        // SAFETY: forwarded from the caller's contract.
        let out = unsafe { output(centres, centres_len, "centres", 3 * n) }?;
        Ok(h.cloud.segment_centres(out)?)
    })
}

/// Advances every active fibre by `dt` s in the sampled flow, sub-stepping as the cloud
/// parameters say.
///
/// `velocity`: 3 doubles per active segment, m/s, at the segment centres. `grad_u`: 9 doubles
/// per active segment in OpenFOAM's convention `grad(U)_ij = dU_j/dx_i`, row-major (xx xy xz yx
/// yy yz zx zy zz: the component order of OpenFOAM's tensor). Both are only read (NULL is
/// accepted for a length of 0). `report_out` may be NULL; otherwise it receives the step report.
///
/// On any error the cloud keeps its state from before the call and `report_out` is not written.
/// Returns FIBERFOAM_NULL_POINTER, FIBERFOAM_BUFFER_LENGTH, FIBERFOAM_NON_FINITE (a non-finite
/// input, named with its segment, or a step that became non-finite or unstable),
/// FIBERFOAM_INVALID_PARAMETER (`dt` not a finite number > 0) or FIBERFOAM_TOO_MANY_SUBSTEPS.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `velocity` and `grad_u` NULL or readable for their
/// lengths; `report_out` NULL or a writable `fiberfoam_step_report`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_step(
    cloud: *mut fiberfoam_cloud,
    dt: f64,
    velocity: *const f64,
    velocity_len: usize,
    grad_u: *const f64,
    grad_u_len: usize,
    report_out: *mut fiberfoam_step_report,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, centres, gradient| {
        let n = cloud.active_segment_count();
        // SAFETY: forwarded from the caller's contract.
        let velocity = unsafe { input(velocity, velocity_len, "velocity", 3 * n) }?;
        // SAFETY: forwarded from the caller's contract.
        let grad_u = unsafe { input(grad_u, grad_u_len, "grad_u", 9 * n) }?;
        check_finite(velocity, 3, "velocity")?;
        check_finite(grad_u, 9, "grad_u")?;
        // `resize` keeps the capacity: no allocation once the buffers have their size.
        centres.resize(3 * n, 0.0);
        gradient.resize(9 * n, 0.0);
        cloud.segment_centres(centres)?;
        for (l, g) in gradient.chunks_exact_mut(9).zip(grad_u.chunks_exact(9)) {
            // L_ij = dv_i/dx_j = grad(U)_ji.
            for i in 0..3 {
                for j in 0..3 {
                    l[3 * i + j] = g[3 * j + i];
                }
            }
        }
        let flow = SampledFlow::new(centres, velocity, gradient)?;
        let report = cloud.step(dt, &flow)?;
        if !report_out.is_null() {
            let r = fiberfoam_step_report {
                time: report.time,
                max_substeps: report.max_substeps,
                total_substeps: report.total_substeps,
            };
            // SAFETY: non-NULL and writable by the caller's contract.
            unsafe { report_out.write(r) };
        }
        Ok(())
    })
}

fn to_c_state(
    fiber: usize,
    segment: usize,
    s: &SegmentState,
    length: f64,
    diameter: f64,
    joint: (f64, f64),
    (internal, stresslet): (SegmentInternalLoad, [f64; 6]),
) -> fiberfoam_segment_state {
    let mut frame = [0.0; 9];
    for i in 0..3 {
        for j in 0..3 {
            frame[3 * i + j] = s.frame[(i, j)];
        }
    }
    fiberfoam_segment_state {
        fiber,
        segment,
        position: [s.position.x, s.position.y, s.position.z],
        frame,
        velocity: [s.velocity.x, s.velocity.y, s.velocity.z],
        angular_velocity: [
            s.angular_velocity.x,
            s.angular_velocity.y,
            s.angular_velocity.z,
        ],
        length,
        diameter,
        bend_angle: joint.0,
        twist_angle: joint.1,
        tension: internal.tension,
        bending_moment: internal.bending_moment,
        stresslet,
    }
}

/// Writes the state of every active segment (fibre by fibre, segment by segment) into `states`,
/// owned by the caller; `states_len` must be the segment count (NULL is accepted when it is 0).
///
/// Returns FIBERFOAM_NULL_POINTER or FIBERFOAM_BUFFER_LENGTH; `states` is then not written.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `states` NULL or writable for `states_len` structs.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_segment_states(
    cloud: *const fiberfoam_cloud,
    states: *mut fiberfoam_segment_state,
    states_len: usize,
) -> fiberfoam_status {
    with_cloud(cloud, |h| {
        let c = &h.cloud;
        let n = c.active_segment_count();
        // SAFETY: forwarded from the caller's contract.
        let out = unsafe { output(states, states_len, "states", n) }?;
        let mut all = Vec::with_capacity(n);
        for f in c.active_fibers() {
            let segments = c.segments(f)?;
            let lengths = c.segment_lengths(f)?;
            let diameters = c.segment_diameters(f)?;
            let joints = c.joint_deviations(f)?;
            let internal = c.internal_loads(f)?;
            let shares = c.stresslet_shares(f)?;
            for (k, s) in segments.iter().enumerate() {
                let joint = if k == 0 { (0.0, 0.0) } else { joints[k - 1] };
                let (l, d) = (lengths[k], diameters[k]);
                let share = shares.get(k).copied().unwrap_or([0.0; 6]);
                all.push(to_c_state(f, k, s, l, d, joint, (internal[k], share)));
            }
        }
        out.copy_from_slice(&all);
        Ok(())
    })
}

/// Restart: overwrites position, frame, velocity and angular velocity of every segment of fibre
/// `fiber` from `states` (only read; `states_len` must be the fibre's segment count; entry k
/// must have `fiber` = `fiber` and `segment` = k). The output-only fields are ignored. The
/// chain must be closed within 1e-6 of the fibre length and the frames orthonormal within 1e-6.
///
/// On error the fibre is unchanged. Returns FIBERFOAM_NULL_POINTER, FIBERFOAM_FIBER_INDEX,
/// FIBERFOAM_BUFFER_LENGTH, FIBERFOAM_NON_FINITE or FIBERFOAM_INVALID_PARAMETER.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `states` NULL or readable for `states_len` structs.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_restore_fiber(
    cloud: *mut fiberfoam_cloud,
    fiber: usize,
    states: *const fiberfoam_segment_state,
    states_len: usize,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        if states.is_null() {
            return Err(Failure::null("states"));
        }
        check_fiber(cloud, fiber)?;
        let n = cloud.segments(fiber)?.len();
        // SAFETY: forwarded from the caller's contract.
        let states = unsafe { input(states, states_len, "states", n) }?;
        let mut core = Vec::with_capacity(n);
        for (k, s) in states.iter().enumerate() {
            if s.fiber != fiber {
                return Err(Failure::invalid(
                    &format!("states[{k}].fiber"),
                    s.fiber,
                    &format!("the fibre being restored ({fiber})"),
                ));
            }
            if s.segment != k {
                return Err(Failure::invalid(
                    &format!("states[{k}].segment"),
                    s.segment,
                    &format!("the entry's position in the buffer ({k})"),
                ));
            }
            let fields: [(&str, &[f64]); 4] = [
                ("position", &s.position),
                ("frame", &s.frame),
                ("velocity", &s.velocity),
                ("angular_velocity", &s.angular_velocity),
            ];
            for (name, values) in fields {
                if let Some(v) = values.iter().find(|v| !v.is_finite()) {
                    return Err(Failure::new(
                        fiberfoam_status::FIBERFOAM_NON_FINITE,
                        format!("states[{k}].{name} holds the non-finite value {v} (segment {k})"),
                    ));
                }
            }
            core.push(SegmentState {
                position: Vec3::from_column_slice(&s.position),
                frame: Mat3::from_row_slice(&s.frame),
                velocity: Vec3::from_column_slice(&s.velocity),
                angular_velocity: Vec3::from_column_slice(&s.angular_velocity),
            });
        }
        Ok(cloud.restore_fiber(fiber, &core)?)
    })
}

/// `*diagnostics_out` receives the diagnostics of fibre `fiber` (active or not).
///
/// Returns FIBERFOAM_NULL_POINTER or FIBERFOAM_FIBER_INDEX.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `diagnostics_out` NULL or a writable struct.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_fiber_diagnostics(
    cloud: *const fiberfoam_cloud,
    fiber: usize,
    diagnostics_out: *mut fiberfoam_fiber_diagnostics,
) -> fiberfoam_status {
    with_cloud(cloud, |h| {
        check_out(diagnostics_out, "diagnostics_out")?;
        let d = h.cloud.diagnostics(fiber)?;
        let out = fiberfoam_fiber_diagnostics {
            end_to_end: [d.end_to_end.x, d.end_to_end.y, d.end_to_end.z],
            length_error: d.length_error,
            max_bend_angle: d.max_bend_angle,
            max_twist_angle: d.max_twist_angle,
            substeps: d.substeps,
            extrapolated_drag_segments: d.extrapolated_drag_segments,
            min_segment_aspect_ratio: d.min_segment_aspect_ratio,
            centre: [d.centre.x, d.centre.y, d.centre.z],
            max_tension: d.max_tension,
            max_bending_moment: d.max_bending_moment,
            elastoviscous_number: d.elastoviscous_number,
            stresslet: d.stresslet,
        };
        // SAFETY: non-NULL and writable by the caller's contract.
        unsafe { diagnostics_out.write(out) };
        Ok(())
    })
}

/// `*limits_out` receives the time-step limits of fibre `fiber`, s.
///
/// Returns FIBERFOAM_NULL_POINTER or FIBERFOAM_FIBER_INDEX.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `limits_out` NULL or a writable struct.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_time_step_limits(
    cloud: *const fiberfoam_cloud,
    fiber: usize,
    limits_out: *mut fiberfoam_time_step_limits,
) -> fiberfoam_status {
    with_cloud(cloud, |h| {
        check_out(limits_out, "limits_out")?;
        let l = h.cloud.time_step_limits(fiber)?;
        let out = fiberfoam_time_step_limits {
            bending: l.bending,
            twisting: l.twisting,
            inertial_relaxation: l.inertial_relaxation,
            binding: l.binding(),
            explicit_bending: l.explicit_bending,
        };
        // SAFETY: non-NULL and writable by the caller's contract.
        unsafe { limits_out.write(out) };
        Ok(())
    })
}

/// The VTK writers' checks of the file name and the time.
fn check_vtk_name_and_time(name: &str, time: f64) -> Result<(), Failure> {
    if !time.is_finite() {
        return Err(Failure::invalid("time", time, "a finite time in s"));
    }
    if name.is_empty() || name.contains(['/', '\\']) {
        return Err(Failure::invalid(
            "name",
            format!("\"{name}\""),
            "a non-empty file name without a path separator",
        ));
    }
    Ok(())
}

/// Writes the active fibres as VTK PolyData (one polyline per fibre, per-point fields) to
/// `<directory>/<name>_<index>.vtp` and updates `<directory>/<name>.vtp.series` (entries at
/// times >= `time` replaced) so that ParaView plays the files as one time series. The directory
/// is created. Both strings are only read.
///
/// Returns FIBERFOAM_NULL_POINTER, FIBERFOAM_INVALID_UTF8, FIBERFOAM_INVALID_PARAMETER (`time`
/// not finite, `name` empty or holding a path separator) or FIBERFOAM_IO (the message names the
/// file).
///
/// # Safety
/// `cloud` must be NULL or a live handle; `directory` and `name` NULL or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_write_vtk(
    cloud: *const fiberfoam_cloud,
    directory: *const c_char,
    name: *const c_char,
    time: f64,
) -> fiberfoam_status {
    with_cloud(cloud, |h| {
        let directory = c_string(directory, "directory")?;
        let name = c_string(name, "name")?;
        check_vtk_name_and_time(name, time)?;
        fiberfoam_output::write_vtk(&h.cloud, Path::new(directory), name, time)?;
        Ok(())
    })
}

/// As `fiberfoam_cloud_write_vtk`, with the `fiber` field of each polyline (point and cell
/// data) the caller's label of the fibre, `labels[fiber]`, instead of its index in this cloud:
/// a host that rebuilds its fibres in a scratch cloud (a decomposed run's master) or builds new
/// fibres in the places of removed ones writes its own fibre numbers. `labels_len` must be the
/// fibre count (every fibre ever added, active or not); `labels` is only read.
///
/// Returns what `fiberfoam_cloud_write_vtk` returns, and FIBERFOAM_NULL_POINTER (`labels` NULL
/// with a length) or FIBERFOAM_BUFFER_LENGTH (`labels_len` not the fibre count).
///
/// # Safety
/// As `fiberfoam_cloud_write_vtk`; `labels` NULL or readable for `labels_len` values.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_write_vtk_labelled(
    cloud: *const fiberfoam_cloud,
    directory: *const c_char,
    name: *const c_char,
    time: f64,
    labels: *const usize,
    labels_len: usize,
) -> fiberfoam_status {
    with_cloud(cloud, |h| {
        let directory = c_string(directory, "directory")?;
        let name = c_string(name, "name")?;
        // SAFETY: forwarded from the caller's contract.
        let labels = unsafe { input(labels, labels_len, "labels", h.cloud.fiber_count()) }?;
        check_vtk_name_and_time(name, time)?;
        fiberfoam_output::write_vtk_labelled(
            &h.cloud,
            Some(labels),
            Path::new(directory),
            name,
            time,
        )?;
        Ok(())
    })
}

/// Copies the message of the last failure on this handle into `buf` (owned by the caller): at
/// most `buf_len - 1` bytes plus a NUL; `*written_out` receives the bytes copied, without the
/// NUL. The message stays until the next failure on the handle (an empty string before the
/// first). With a NULL `cloud` the status is FIBERFOAM_NULL_POINTER and the message goes to
/// `fiberfoam_last_error`. A failure of this function itself does not change the handle's
/// message.
///
/// Returns FIBERFOAM_NULL_POINTER (`buf` or `written_out` NULL) or FIBERFOAM_BUFFER_LENGTH
/// (`buf_len` 0).
///
/// # Safety
/// `cloud` must be NULL or a live handle; `buf` writable for `buf_len` bytes; `written_out` a
/// writable `size_t`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_last_error(
    cloud: *const fiberfoam_cloud,
    buf: *mut c_char,
    buf_len: usize,
    written_out: *mut usize,
) -> fiberfoam_status {
    if cloud.is_null() {
        set_thread_error("argument 'cloud' is NULL".to_string());
        return fiberfoam_status::FIBERFOAM_NULL_POINTER;
    }
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        // SAFETY: non-NULL live handle by the caller's contract.
        let message = unsafe { &*cloud }.last_error.get();
        // SAFETY: forwarded from the caller's contract.
        unsafe { copy_message(&message, buf, buf_len, written_out) }
    })) {
        Ok(status) => status,
        Err(_) => fiberfoam_status::FIBERFOAM_PANIC,
    }
}
