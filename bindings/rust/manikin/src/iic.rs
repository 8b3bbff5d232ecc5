//! Isometry-invariant intrinsic coordinates (manikin/iic.h).
use std::ptr;

use crate::error::{check, fill, Error, Result};
use crate::mesh::Mesh;
use manikin_sys as sys;

/// Storage of a coordinate set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IicStorage {
    Float64 = 0,
    Float32 = 1,
}

/// The decoding precomputation of one connectivity. Immutable.
pub struct IicTopology {
    raw: *mut sys::mnk_iic_topology,
}

unsafe impl Send for IicTopology {}
unsafe impl Sync for IicTopology {}

impl IicTopology {
    pub fn new(mesh: &Mesh) -> Result<IicTopology> {
        let mut raw = ptr::null_mut();
        check(unsafe { sys::mnk_iic_topology_new(&mut raw, mesh.raw) })?;
        Ok(IicTopology { raw })
    }

    pub fn edge_count(&self) -> usize {
        unsafe { sys::mnk_iic_topology_edge_count(self.raw) }
    }

    /// Encodes positions (3 doubles per vertex).
    pub fn encode(&self, vertices: &[f64], storage: IicStorage) -> Result<IicCoords> {
        let mut raw = ptr::null_mut();
        check(unsafe { sys::mnk_iic_encode(&mut raw, self.raw, vertices.as_ptr(), vertices.len() / 3, storage as i32) })?;
        Ok(IicCoords { raw })
    }
}

impl Drop for IicTopology {
    fn drop(&mut self) {
        unsafe { sys::mnk_iic_topology_free(self.raw) }
    }
}

/// A coordinate set (one row l, theta, phi per edge). Immutable.
pub struct IicCoords {
    raw: *mut sys::mnk_iic_coords,
}

unsafe impl Send for IicCoords {}
unsafe impl Sync for IicCoords {}

impl IicCoords {
    /// The rows (l, theta, phi) as doubles.
    pub fn values(&self) -> Result<Vec<f64>> {
        fill(|b, c, n| unsafe { sys::mnk_iic_coords_values(self.raw, b, c, n) })
    }

    /// Blends sets of one topology with weights that sum to 1.
    pub fn blend(sets: &[&IicCoords], weights: &[f64], storage: IicStorage) -> Result<IicCoords> {
        if sets.len() != weights.len() {
            return Err(Error::invalid(format!("{} sets but {} weights", sets.len(), weights.len())));
        }
        let raws: Vec<*const sys::mnk_iic_coords> = sets.iter().map(|s| s.raw as *const _).collect();
        let mut raw = ptr::null_mut();
        check(unsafe { sys::mnk_iic_blend(&mut raw, raws.as_ptr(), weights.as_ptr(), raws.len(), storage as i32) })?;
        Ok(IicCoords { raw })
    }
}

impl Drop for IicCoords {
    fn drop(&mut self) {
        unsafe { sys::mnk_iic_coords_free(self.raw) }
    }
}

/// Decodes coordinate sets of one topology. Keeps scratch state: one thread at a time.
pub struct IicDecoder {
    raw: *mut sys::mnk_iic_decoder,
    vertex_count: usize,
}

unsafe impl Send for IicDecoder {}

impl IicDecoder {
    pub fn new(topology: &IicTopology) -> Result<IicDecoder> {
        let mut raw = ptr::null_mut();
        check(unsafe { sys::mnk_iic_decoder_new(&mut raw, topology.raw) })?;
        Ok(IicDecoder { raw, vertex_count: unsafe { sys::mnk_iic_topology_vertex_count(topology.raw) } })
    }

    /// Decodes with the default options and no handles: 3 doubles per vertex.
    pub fn decode(&mut self, coords: &IicCoords) -> Result<Vec<f64>> {
        let mut vertices = vec![0.0; self.vertex_count * 3];
        let mut needed = 0usize;
        check(unsafe {
            sys::mnk_iic_decode(self.raw, coords.raw, ptr::null(), ptr::null(), vertices.as_mut_ptr(), vertices.len(),
                                &mut needed, ptr::null_mut())
        })?;
        Ok(vertices)
    }
}

impl Drop for IicDecoder {
    fn drop(&mut self) {
        unsafe { sys::mnk_iic_decoder_free(self.raw) }
    }
}
