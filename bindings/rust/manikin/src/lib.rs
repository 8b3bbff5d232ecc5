//! manikin: statistically plausible 3-D human bodies from body measurements, a safe API over
//! libmanikin's C API (`manikin-sys`).
//!
//! Ownership follows the C handles: each type frees its handle on drop. Thread-safety is the
//! C API's: [`Model`], [`Body`], [`Mesh`], [`Template`], [`Tape`], [`IicTopology`] and
//! [`IicCoords`] are immutable and `Send + Sync`; a [`Synthesizer`] and an [`IicDecoder`] keep
//! working state, so they are `Send` but not `Sync` (make one per thread).
//!
//! ```no_run
//! let model = manikin::Model::open("models/default.mnk").unwrap();
//! let mut synth = manikin::Synthesizer::new(&model).unwrap();
//! let request = manikin::Request::new(manikin::Gender::Female).item("stature", 1640.0);
//! let body = synth.generate(&request).unwrap();
//! body.mesh().unwrap().write("body.stl").unwrap();
//! ```
mod error;
mod iic;
mod measure;
mod mesh;
mod model;
mod synth;

pub use error::{Error, Result};
pub use iic::{IicCoords, IicDecoder, IicStorage, IicTopology};
pub use measure::{ItemValue, Tape, Template};
pub use mesh::{Mesh, MeshReport};
pub use model::{ItemInfo, Model};
pub use synth::{Blend, Body, BodyItem, Completion, Gender, Landmark, Request, Synthesizer};
/// The raw C declarations, for what the safe API does not wrap.
pub use manikin_sys as sys;

/// The version of the library actually loaded ("MAJOR.MINOR.PATCH").
pub fn version() -> String {
    unsafe { error::borrowed(sys::mnk_version()) }
}

/// The loaded library's build configuration, e.g. "sparse=CHOLMOD".
pub fn build_info() -> String {
    unsafe { error::borrowed(sys::mnk_build_info()) }
}
