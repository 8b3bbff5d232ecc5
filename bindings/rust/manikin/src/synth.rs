//! Bodies from body sizes (manikin/synth.h).
use std::ptr;

use crate::error::{borrowed, c_string, check, Result};
use crate::mesh::Mesh;
use crate::model::Model;
use manikin_sys as sys;

/// The gender of a body (values are the C API's).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gender {
    Female = 0,
    Male = 1,
}

/// How the items a request leaves out are completed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Completion {
    Gaussian = 0,
    LocalAverage = 1,
}

/// How the chosen sample bodies are blended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Blend {
    Iic = 0,
    Linear = 1,
}

/// A body request: the gender and any subset of the model's size items. The knobs start at the
/// C defaults (mnk_synth_request_init).
#[derive(Clone, Debug)]
pub struct Request {
    pub gender: Gender,
    pub items: Vec<(String, f64)>,
    pub completion: Completion,
    pub extrapolation: f64,
    pub refine_iterations: i32,
    pub refine_tolerance: f64,
    pub blend: Blend,
}

impl Request {
    pub fn new(gender: Gender) -> Request {
        let mut raw = std::mem::MaybeUninit::<sys::mnk_synth_request>::uninit();
        // The C library owns the defaults: read them instead of repeating them here.
        let status = unsafe { sys::mnk_synth_request_init(raw.as_mut_ptr(), sys::MNK_SYNTH_REQUEST_VERSION) };
        assert_eq!(status, sys::MNK_OK, "mnk_synth_request_init refused its own version");
        let raw = unsafe { raw.assume_init() };
        Request {
            gender,
            items: Vec::new(),
            completion: if raw.completion == 1 { Completion::LocalAverage } else { Completion::Gaussian },
            extrapolation: raw.extrapolation,
            refine_iterations: raw.refine_iterations,
            refine_tolerance: raw.refine_tolerance,
            blend: if raw.blend == 1 { Blend::Linear } else { Blend::Iic },
        }
    }

    /// Adds one requested size (item id, value in the item's unit).
    pub fn item(mut self, id: &str, value: f64) -> Request {
        self.items.push((id.to_string(), value));
        self
    }
}

/// Makes bodies from a model. Keeps working state: one thread at a time (`Send`, not `Sync`).
pub struct Synthesizer {
    raw: *mut sys::mnk_synth,
}

// The C API: "an mnk_synth ... is used by one thread at a time"; moving it between threads is fine.
unsafe impl Send for Synthesizer {}

impl Synthesizer {
    /// A synthesizer for `model` (it keeps the shape model alive: the model may be dropped first).
    pub fn new(model: &Model) -> Result<Synthesizer> {
        let mut raw = ptr::null_mut();
        check(unsafe { sys::mnk_synth_new(&mut raw, model.raw) })?;
        Ok(Synthesizer { raw })
    }

    /// Makes a body.
    pub fn generate(&mut self, request: &Request) -> Result<Body> {
        let ids = request.items.iter().map(|(id, _)| c_string(id)).collect::<Result<Vec<_>>>()?;
        let items: Vec<sys::mnk_synth_item> = ids
            .iter()
            .zip(&request.items)
            .map(|(id, (_, value))| sys::mnk_synth_item { id: id.as_ptr(), value: *value })
            .collect();
        let raw_request = sys::mnk_synth_request {
            version: sys::MNK_SYNTH_REQUEST_VERSION,
            gender: request.gender as i32,
            items: if items.is_empty() { ptr::null() } else { items.as_ptr() },
            item_count: items.len(),
            completion: request.completion as i32,
            extrapolation: request.extrapolation,
            refine_iterations: request.refine_iterations,
            refine_tolerance: request.refine_tolerance,
            blend: request.blend as i32,
        };
        let mut body = ptr::null_mut();
        check(unsafe { sys::mnk_synth_generate(&mut body, self.raw, &raw_request) })?;
        Ok(Body { raw: body })
    }
}

impl Drop for Synthesizer {
    fn drop(&mut self) {
        unsafe { sys::mnk_synth_free(self.raw) }
    }
}

/// One item of a body: requested, target and achieved values.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyItem {
    pub id: String,
    pub unit: String,
    pub requested: bool,
    /// NaN when not requested.
    pub requested_value: f64,
    pub target: f64,
    /// NaN unless `status` is MNK_ITEM_OK.
    pub achieved: f64,
    pub status: i32,
    pub message: String,
}

/// A landmark placed on a body.
#[derive(Clone, Debug, PartialEq)]
pub struct Landmark {
    pub id: String,
    pub position: [f64; 3],
}

/// A made body. Immutable: any number of threads may read one.
pub struct Body {
    raw: *mut sys::mnk_body,
}

unsafe impl Send for Body {}
unsafe impl Sync for Body {}

impl Body {
    pub fn gender(&self) -> Gender {
        if unsafe { sys::mnk_body_gender(self.raw) } == 1 { Gender::Male } else { Gender::Female }
    }

    /// A copy of the body's mesh (template topology, mm, Y up, floor at y = 0).
    pub fn mesh(&self) -> Result<Mesh> {
        let mut raw = ptr::null_mut();
        check(unsafe { sys::mnk_body_mesh(&mut raw, self.raw) })?;
        Ok(Mesh { raw })
    }

    pub fn item_count(&self) -> usize {
        unsafe { sys::mnk_body_item_count(self.raw) }
    }

    /// Item `index` of the model's measurement table.
    pub fn item(&self, index: usize) -> Result<BodyItem> {
        let mut info = sys::mnk_body_item_info {
            version: sys::MNK_BODY_ITEM_INFO_VERSION,
            id: ptr::null(),
            unit: ptr::null(),
            requested: 0,
            requested_value: 0.0,
            target: 0.0,
            achieved: 0.0,
            status: 0,
            message: ptr::null(),
        };
        check(unsafe { sys::mnk_body_item(self.raw, index, &mut info) })?;
        Ok(unsafe {
            BodyItem {
                id: borrowed(info.id),
                unit: borrowed(info.unit),
                requested: info.requested != 0,
                requested_value: info.requested_value,
                target: info.target,
                achieved: info.achieved,
                status: info.status,
                message: borrowed(info.message),
            }
        })
    }

    /// Every item, in the table's order.
    pub fn items(&self) -> Result<Vec<BodyItem>> {
        (0..self.item_count()).map(|i| self.item(i)).collect()
    }

    /// The template's landmarks placed on this body.
    pub fn landmarks(&self) -> Result<Vec<Landmark>> {
        let n = unsafe { sys::mnk_body_landmark_count(self.raw) };
        (0..n)
            .map(|i| {
                let mut info = sys::mnk_body_landmark_info {
                    version: sys::MNK_BODY_LANDMARK_INFO_VERSION,
                    id: ptr::null(),
                    position: [0.0; 3],
                };
                check(unsafe { sys::mnk_body_landmark(self.raw, i, &mut info) })?;
                Ok(Landmark { id: unsafe { borrowed(info.id) }, position: info.position })
            })
            .collect()
    }
}

impl Drop for Body {
    fn drop(&mut self) {
        unsafe { sys::mnk_body_free(self.raw) }
    }
}
