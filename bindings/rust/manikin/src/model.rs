//! Model files (manikin/model.h): open, describe, query the shape model's items.
use std::path::Path;
use std::ptr;

use crate::error::{borrowed, c_string, check, fill_string, Result};
use crate::synth::Gender;
use manikin_sys as sys;

/// An open model file. Immutable: share one among any number of threads.
pub struct Model {
    pub(crate) raw: *mut sys::mnk_model,
}

// The C API: "an mnk_model is immutable once opened. Any number of threads may use one model".
unsafe impl Send for Model {}
unsafe impl Sync for Model {}

/// A size item a request may give.
#[derive(Clone, Debug, PartialEq)]
pub struct ItemInfo {
    pub id: String,
    pub name: String,
    pub unit: String,
    /// ISO 20685 maximum allowable error; 0 when the item has none.
    pub iso_limit_mm: f64,
}

pub(crate) fn path_string(path: &Path) -> Result<std::ffi::CString> {
    c_string(&path.to_string_lossy())
}

impl Model {
    /// Opens and verifies a model file (every section checksum is checked).
    pub fn open<P: AsRef<Path>>(path: P) -> Result<Model> {
        let path = path_string(path.as_ref())?;
        let mut raw = ptr::null_mut();
        check(unsafe { sys::mnk_model_open(&mut raw, path.as_ptr(), ptr::null()) })?;
        Ok(Model { raw })
    }

    /// The file's format version (major, minor).
    pub fn format_version(&self) -> Result<(u32, u32)> {
        let (mut major, mut minor) = (0u32, 0u32);
        check(unsafe { sys::mnk_model_format_version(self.raw, &mut major, &mut minor) })?;
        Ok((major, minor))
    }

    /// Verifies every section not verified yet.
    pub fn verify(&self) -> Result<()> {
        check(unsafe { sys::mnk_model_verify(self.raw) })
    }

    /// The names of the file's sections, in file order.
    pub fn section_names(&self) -> Result<Vec<String>> {
        let n = unsafe { sys::mnk_model_section_count(self.raw) };
        (0..n)
            .map(|i| fill_string(|b, c, need| unsafe { sys::mnk_model_section_name(self.raw, i, b, c, need) }))
            .collect()
    }

    /// The provenance value of `key`.
    pub fn provenance(&self, key: &str) -> Result<String> {
        let key = c_string(key)?;
        fill_string(|b, c, need| unsafe { sys::mnk_model_provenance_value(self.raw, key.as_ptr(), b, c, need) })
    }

    /// True when the file holds a shape model (what a [`crate::Synthesizer`] needs).
    pub fn has_shape(&self) -> bool {
        unsafe { sys::mnk_model_has_shape(self.raw) != 0 }
    }

    /// The size items a request may give ("age" first, then the measured items).
    pub fn items(&self) -> Result<Vec<ItemInfo>> {
        let n = unsafe { sys::mnk_model_item_count(self.raw) };
        (0..n)
            .map(|i| {
                let mut info = sys::mnk_model_item_info {
                    version: sys::MNK_MODEL_ITEM_INFO_VERSION,
                    id: ptr::null(),
                    name: ptr::null(),
                    unit: ptr::null(),
                    iso_limit_mm: 0.0,
                };
                check(unsafe { sys::mnk_model_item_describe(self.raw, i, &mut info) })?;
                Ok(unsafe {
                    ItemInfo {
                        id: borrowed(info.id),
                        name: borrowed(info.name),
                        unit: borrowed(info.unit),
                        iso_limit_mm: info.iso_limit_mm,
                    }
                })
            })
            .collect()
    }

    /// The accepted (min, max) of item `id` for `gender`, in the item's unit.
    pub fn item_range(&self, gender: Gender, id: &str) -> Result<(f64, f64)> {
        let id = c_string(id)?;
        let (mut min, mut max) = (0.0, 0.0);
        check(unsafe { sys::mnk_model_item_range(self.raw, gender as i32, id.as_ptr(), &mut min, &mut max) })?;
        Ok((min, max))
    }

    /// The number of sample bodies the model learned `gender` from.
    pub fn sample_count(&self, gender: Gender) -> Result<usize> {
        let mut n = 0usize;
        check(unsafe { sys::mnk_model_sample_count(self.raw, gender as i32, &mut n) })?;
        Ok(n)
    }
}

impl Drop for Model {
    fn drop(&mut self) {
        unsafe { sys::mnk_model_free(self.raw) }
    }
}
