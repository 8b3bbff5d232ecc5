//! Errors: every failing C status becomes an [`Error`] with the code and mnk_error_last()'s message.
use std::ffi::{CStr, CString};
use std::fmt;
use std::os::raw::{c_char, c_int};

use manikin_sys as sys;

/// A failed call: the MNK_E* status code and the library's message for it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    pub code: i32,
    pub message: String,
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// The short static description of the code ("buffer too small").
    pub fn code_name(&self) -> String {
        unsafe { borrowed(sys::mnk_strerror(self.code)) }
    }

    pub(crate) fn invalid(message: String) -> Error {
        Error { code: sys::MNK_EINVAL, message }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} [{}]", self.message, self.code_name())
    }
}

impl std::error::Error for Error {}

/// Ok for MNK_OK, else the calling thread's last error (read right after the failing call).
pub(crate) fn check(status: c_int) -> Result<()> {
    if status == sys::MNK_OK {
        return Ok(());
    }
    let last = unsafe { &*sys::mnk_error_last() };
    let message = unsafe { borrowed(last.message) };
    Err(Error { code: status, message })
}

/// A copy of a borrowed NUL-terminated UTF-8 string ("" for NULL).
pub(crate) unsafe fn borrowed(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

/// A C string for the library; a NUL inside is refused like the C API refuses bad arguments.
pub(crate) fn c_string(s: &str) -> Result<CString> {
    CString::new(s).map_err(|_| Error::invalid(format!("string contains a NUL byte: {:?}", s)))
}

/// Runs a (buffer, capacity, *needed) call twice: once for the size, once into a Vec.
pub(crate) fn fill<T: Copy + Default>(call: impl Fn(*mut T, usize, *mut usize) -> c_int) -> Result<Vec<T>> {
    let mut needed = 0usize;
    let status = call(std::ptr::null_mut(), 0, &mut needed);
    if status != sys::MNK_EBUFS {
        check(status)?;
        return Ok(Vec::new());
    }
    let mut buffer = vec![T::default(); needed];
    check(call(buffer.as_mut_ptr(), buffer.len(), &mut needed))?;
    buffer.truncate(needed);
    Ok(buffer)
}

/// A (char buffer, capacity in bytes with the NUL, *needed) call as a String.
pub(crate) fn fill_string(call: impl Fn(*mut c_char, usize, *mut usize) -> c_int) -> Result<String> {
    let bytes = fill::<c_char>(call)?;
    let bytes: Vec<u8> = bytes.iter().take_while(|&&c| c != 0).map(|&c| c as u8).collect();
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}
