//! Status codes, the detailed message of the last failure, and the panic boundary.

use std::cell::RefCell;
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Mutex;

/// The result of every fallible function. The numbers are part of the ABI: they are never
/// changed or reused, new codes get new numbers.
#[allow(non_camel_case_types)]
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fiberfoam_status {
    /// Success.
    FIBERFOAM_OK = 0,
    /// A required pointer argument was NULL.
    FIBERFOAM_NULL_POINTER = 1,
    /// A parameter is out of its allowed range (the message names it).
    FIBERFOAM_INVALID_PARAMETER = 2,
    /// A buffer length does not match what the cloud needs (the message names the buffer).
    FIBERFOAM_BUFFER_LENGTH = 3,
    /// A fibre index that does not exist.
    FIBERFOAM_FIBER_INDEX = 4,
    /// A non-finite input value, or a step that became non-finite, unstable or ran away (a
    /// segment beyond 1e100 m).
    FIBERFOAM_NON_FINITE = 5,
    /// A step needs more sub-steps than the configured maximum.
    FIBERFOAM_TOO_MANY_SUBSTEPS = 6,
    /// Reading or writing a file failed.
    FIBERFOAM_IO = 7,
    /// An internal error (a Rust panic) was caught at the ABI boundary.
    FIBERFOAM_PANIC = 8,
    /// A string argument is not valid UTF-8.
    FIBERFOAM_INVALID_UTF8 = 9,
    /// Memory could not be reserved (a fibre or cloud too large for the machine); nothing
    /// changed.
    FIBERFOAM_OUT_OF_MEMORY = 10,
}

use fiberfoam_status::*;

/// A failure: its status and the detailed message kept for `*_last_error`.
#[derive(Debug)]
pub(crate) struct Failure {
    pub(crate) status: fiberfoam_status,
    pub(crate) message: String,
}

impl Failure {
    pub(crate) fn new(status: fiberfoam_status, message: impl Into<String>) -> Failure {
        Failure {
            status,
            message: message.into(),
        }
    }

    pub(crate) fn null(name: &str) -> Failure {
        Failure::new(FIBERFOAM_NULL_POINTER, format!("argument '{name}' is NULL"))
    }

    pub(crate) fn buffer_length(name: &str, expected: usize, got: usize) -> Failure {
        Failure::new(
            FIBERFOAM_BUFFER_LENGTH,
            format!("buffer '{name}' has length {got}, expected {expected}"),
        )
    }

    /// An invalid parameter, worded as the core words its own.
    pub(crate) fn invalid(key: &str, value: impl std::fmt::Display, allowed: &str) -> Failure {
        fiberfoam_core::Error::InvalidParameter {
            key: key.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
        .into()
    }
}

impl From<fiberfoam_core::Error> for Failure {
    fn from(e: fiberfoam_core::Error) -> Failure {
        use fiberfoam_core::Error as E;
        let status = match e {
            E::InvalidParameter { .. } => FIBERFOAM_INVALID_PARAMETER,
            E::BufferLength { .. } => FIBERFOAM_BUFFER_LENGTH,
            E::FiberIndex { .. } => FIBERFOAM_FIBER_INDEX,
            // Contacts cannot be switched on through the C ABI yet; a contact failure is an
            // unstable step.
            E::NonFinite { .. } | E::Unstable { .. } | E::Runaway { .. } | E::Contacts { .. } => {
                FIBERFOAM_NON_FINITE
            }
            E::OutOfMemory { .. } => FIBERFOAM_OUT_OF_MEMORY,
            E::TooManySubsteps { .. } => FIBERFOAM_TOO_MANY_SUBSTEPS,
        };
        Failure::new(status, e.to_string())
    }
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Failure {
        Failure::new(FIBERFOAM_IO, e.to_string())
    }
}

/// Where the message of a failure goes: a handle's slot or this thread's.
pub(crate) enum Sink<'a> {
    Handle(&'a ErrorSlot),
    Thread,
}

/// The message of the last failure on a handle. A `Mutex` so that functions taking a
/// `const` handle can record their failure, also when called from several threads.
#[derive(Default)]
pub(crate) struct ErrorSlot(Mutex<String>);

impl ErrorSlot {
    pub(crate) fn set(&self, message: String) {
        *self.0.lock().unwrap_or_else(|p| p.into_inner()) = message;
    }

    pub(crate) fn get(&self) -> String {
        self.0.lock().unwrap_or_else(|p| p.into_inner()).clone()
    }
}

thread_local! {
    static THREAD_LAST_ERROR: RefCell<String> = const { RefCell::new(String::new()) };
}

pub(crate) fn set_thread_error(message: String) {
    THREAD_LAST_ERROR.with(|s| *s.borrow_mut() = message);
}

pub(crate) fn thread_error() -> String {
    THREAD_LAST_ERROR.with(|s| s.borrow().clone())
}

/// The text of a panic payload.
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    let text = if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".to_string()
    };
    format!("internal error (panic): {text}")
}

/// The host's floating-point environment, masked for the duration of a call: a host that traps
/// floating-point exceptions (OpenFOAM's FOAM_SIGFPE) would otherwise be killed by an overflow
/// inside the core, whose own checks turn any non-finite result into an error status. The
/// host's trap mask and flags are restored exactly when the call returns.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
mod host_fpe {
    use std::ffi::c_int;

    extern "C" {
        fn fegetenv(env: *mut FenvBuffer) -> c_int;
        fn fesetenv(env: *const FenvBuffer) -> c_int;
        fn fedisableexcept(excepts: c_int) -> c_int;
    }

    /// Room for glibc's `fenv_t` (32 bytes on x86_64, 8 on aarch64).
    #[repr(C, align(16))]
    pub(crate) struct FenvBuffer([u8; 64]);

    #[cfg(any(target_arch = "x86_64", target_arch = "x86"))]
    const FE_ALL_EXCEPT: c_int = 0x3d;
    #[cfg(not(any(target_arch = "x86_64", target_arch = "x86")))]
    const FE_ALL_EXCEPT: c_int = 0x1f;

    /// The saved environment, held by value: a guard runs around every call of the ABI, so it
    /// allocates nothing (fenv_t holds no pointer into itself and may be moved).
    pub(crate) struct Masked(Option<FenvBuffer>);

    impl Masked {
        pub(crate) fn new() -> Masked {
            let mut env = FenvBuffer([0; 64]);
            // SAFETY: `env` has room for a fenv_t; the calls change this thread's floating-point
            // environment only.
            unsafe {
                if fegetenv(&mut env) != 0 {
                    return Masked(None);
                }
                fedisableexcept(FE_ALL_EXCEPT);
            }
            Masked(Some(env))
        }
    }

    impl Drop for Masked {
        fn drop(&mut self) {
            if let Some(env) = &self.0 {
                // SAFETY: restores the environment saved by `new` on this thread.
                unsafe {
                    fesetenv(env);
                }
            }
        }
    }
}

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
mod host_fpe {
    pub(crate) struct Masked;

    impl Masked {
        pub(crate) fn new() -> Masked {
            Masked
        }
    }
}

/// Runs `body` inside the panic boundary, with the host's floating-point traps masked; records
/// a failure's message in `sink` and returns its status.
pub(crate) fn guard<F>(sink: Sink<'_>, body: F) -> fiberfoam_status
where
    F: FnOnce() -> Result<(), Failure>,
{
    let _fpe = host_fpe::Masked::new();
    let failure = match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => return FIBERFOAM_OK,
        Ok(Err(f)) => f,
        Err(payload) => Failure::new(FIBERFOAM_PANIC, panic_message(payload.as_ref())),
    };
    match sink {
        Sink::Handle(slot) => slot.set(failure.message),
        Sink::Thread => set_thread_error(failure.message),
    }
    failure.status
}

/// Copies `message` into the caller's buffer (at most `buf_len - 1` bytes, cut at a character
/// boundary, plus a NUL).
///
/// # Safety
/// `buf` must be valid for `buf_len` bytes of writing; `written_out` valid for one `size_t`.
pub(crate) unsafe fn copy_message(
    message: &str,
    buf: *mut c_char,
    buf_len: usize,
    written_out: *mut usize,
) -> fiberfoam_status {
    if buf.is_null() || written_out.is_null() || buf_len == 0 {
        return if buf_len == 0 && !buf.is_null() && !written_out.is_null() {
            FIBERFOAM_BUFFER_LENGTH
        } else {
            FIBERFOAM_NULL_POINTER
        };
    }
    let mut n = message.len().min(buf_len - 1);
    while !message.is_char_boundary(n) {
        n -= 1;
    }
    // SAFETY: the caller guarantees `buf` holds `buf_len` > n bytes; `message` does not
    // overlap the caller's buffer (it is a Rust-owned copy).
    unsafe {
        std::ptr::copy_nonoverlapping(message.as_ptr(), buf.cast::<u8>(), n);
        *buf.add(n) = 0;
        written_out.write(n);
    }
    FIBERFOAM_OK
}

/// A static, NUL-terminated English description of a status code; "unknown status code" for a
/// number that is not a status. The pointer stays valid for the life of the program; the caller
/// must not free it.
///
/// The argument is a plain `int` so that any number a C caller passes is well defined.
#[no_mangle]
pub extern "C" fn fiberfoam_status_description(status: c_int) -> *const c_char {
    let text: &'static CStr = match status {
        0 => c"success",
        1 => c"a required pointer argument was NULL",
        2 => c"a parameter is out of its allowed range",
        3 => c"a buffer has the wrong length",
        4 => c"no fibre with this index",
        5 => c"a value is not finite, or a step became non-finite, unstable or ran away",
        6 => c"a step needs more sub-steps than max_substeps allows",
        7 => c"reading or writing a file failed",
        8 => c"internal error (a panic was caught at the C boundary)",
        9 => c"a string argument is not valid UTF-8",
        10 => c"memory could not be reserved (a fibre or cloud too large); nothing changed",
        _ => c"unknown status code",
    };
    text.as_ptr()
}

/// Copies the message of the last failure of this thread into `buf`: failures of functions
/// that had no usable handle (`fiberfoam_cloud_new`, the `*_params_default` functions, calls
/// with a NULL cloud). Copies at most `buf_len - 1` bytes plus a NUL; `*written_out` receives
/// the bytes copied, without the NUL. The message stays until the next such failure (an empty
/// string before the first). A failure of this function itself does not change the message.
///
/// Returns FIBERFOAM_NULL_POINTER when `buf` or `written_out` is NULL, FIBERFOAM_BUFFER_LENGTH
/// when `buf_len` is 0.
///
/// # Safety
/// `buf` must point to `buf_len` writable bytes and `written_out` to a writable `size_t`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_last_error(
    buf: *mut c_char,
    buf_len: usize,
    written_out: *mut usize,
) -> fiberfoam_status {
    match catch_unwind(AssertUnwindSafe(|| {
        let message = thread_error();
        // SAFETY: forwarded from the caller's contract.
        unsafe { copy_message(&message, buf, buf_len, written_out) }
    })) {
        Ok(status) => status,
        Err(_) => FIBERFOAM_PANIC,
    }
}
