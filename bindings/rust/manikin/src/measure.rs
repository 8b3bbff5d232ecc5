//! The template body and the virtual tape measure (manikin/measure.h).
use std::ptr;

use crate::error::{borrowed, check, Result};
use crate::mesh::Mesh;
use manikin_sys as sys;

/// The template body loaded from the shared data folder. Immutable.
pub struct Template {
    raw: *mut sys::mnk_template,
}

unsafe impl Send for Template {}
unsafe impl Sync for Template {}

impl Template {
    /// Loads the template from `shared_dir` (the folder holding data/makehuman-hm08).
    pub fn load(shared_dir: &str) -> Result<Template> {
        let dir = crate::error::c_string(shared_dir)?;
        let mut raw = ptr::null_mut();
        check(unsafe { sys::mnk_template_load(&mut raw, dir.as_ptr()) })?;
        Ok(Template { raw })
    }

    /// A copy of the template mesh (Y up).
    pub fn mesh(&self) -> Result<Mesh> {
        let mut raw = ptr::null_mut();
        check(unsafe { sys::mnk_template_mesh(&mut raw, self.raw, 0) })?;
        Ok(Mesh { raw })
    }
}

impl Drop for Template {
    fn drop(&mut self) {
        unsafe { sys::mnk_template_free(self.raw) }
    }
}

/// One measured item.
#[derive(Clone, Debug, PartialEq)]
pub struct ItemValue {
    pub id: String,
    /// NaN unless `status` is MNK_ITEM_OK.
    pub value: f64,
    pub status: i32,
    pub message: String,
}

/// The tape measure for bodies of the template's topology. Immutable.
pub struct Tape {
    raw: *mut sys::mnk_tape,
}

unsafe impl Send for Tape {}
unsafe impl Sync for Tape {}

impl Tape {
    pub fn new(template: &Template) -> Result<Tape> {
        let mut raw = ptr::null_mut();
        check(unsafe { sys::mnk_tape_new(&mut raw, template.raw, ptr::null()) })?;
        Ok(Tape { raw })
    }

    /// Measures every item on `body`.
    pub fn measure(&self, body: &Mesh) -> Result<Vec<ItemValue>> {
        let n = unsafe { sys::mnk_tape_item_count(self.raw) };
        let empty = sys::mnk_item_value { value: 0.0, status: 0, message: [0; 200] };
        let mut values = vec![empty; n];
        check(unsafe { sys::mnk_tape_measure(self.raw, body.raw, ptr::null(), n, values.as_mut_ptr()) })?;
        let mut out = Vec::with_capacity(n);
        for (i, v) in values.iter().enumerate() {
            let mut info = std::mem::MaybeUninit::<sys::mnk_item_info>::uninit();
            check(unsafe { sys::mnk_tape_item_info(self.raw, i, info.as_mut_ptr()) })?;
            let info = unsafe { info.assume_init() };
            out.push(ItemValue {
                id: unsafe { borrowed(info.id) },
                value: v.value,
                status: v.status,
                message: unsafe { borrowed(v.message.as_ptr()) },
            });
        }
        Ok(out)
    }
}

impl Drop for Tape {
    fn drop(&mut self) {
        unsafe { sys::mnk_tape_free(self.raw) }
    }
}
