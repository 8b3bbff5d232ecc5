//! Triangle meshes and mesh files (manikin/mesh.h).
use std::path::Path;
use std::ptr;

use crate::error::{check, fill, Error, Result};
use crate::model::path_string;
use manikin_sys as sys;

/// An indexed triangle mesh. The C API has no call that changes a mesh, so one may be read
/// from any number of threads.
pub struct Mesh {
    pub(crate) raw: *mut sys::mnk_mesh,
}

unsafe impl Send for Mesh {}
unsafe impl Sync for Mesh {}

/// What [`Mesh::validate`] found (the C struct itself).
pub type MeshReport = sys::mnk_mesh_report;

impl Mesh {
    /// A mesh from row-major arrays: 3 doubles per vertex, 3 vertex indices per face.
    pub fn new(vertices: &[f64], faces: &[i32]) -> Result<Mesh> {
        if vertices.len() % 3 != 0 || faces.len() % 3 != 0 {
            return Err(Error::invalid(format!(
                "mesh arrays must hold 3 values per vertex and face (got {} and {})",
                vertices.len(),
                faces.len()
            )));
        }
        let mut raw = ptr::null_mut();
        check(unsafe {
            sys::mnk_mesh_new(&mut raw, vertices.as_ptr(), vertices.len() / 3, faces.as_ptr(), faces.len() / 3)
        })?;
        Ok(Mesh { raw })
    }

    /// Reads a mesh file (format from the extension).
    pub fn read<P: AsRef<Path>>(path: P) -> Result<Mesh> {
        let path = path_string(path.as_ref())?;
        let mut raw = ptr::null_mut();
        check(unsafe { sys::mnk_mesh_read(&mut raw, path.as_ptr(), ptr::null()) })?;
        Ok(Mesh { raw })
    }

    /// Writes a mesh file (format from the extension: .stl .ply .obj .off).
    pub fn write<P: AsRef<Path>>(&self, path: P) -> Result<()> {
        let path = path_string(path.as_ref())?;
        check(unsafe { sys::mnk_mesh_write(self.raw, path.as_ptr(), ptr::null()) })
    }

    pub fn vertex_count(&self) -> usize {
        unsafe { sys::mnk_mesh_vertex_count(self.raw) }
    }

    pub fn face_count(&self) -> usize {
        unsafe { sys::mnk_mesh_face_count(self.raw) }
    }

    /// Vertex positions, 3 doubles per vertex, in one copy.
    pub fn vertices(&self) -> Result<Vec<f64>> {
        fill(|b, c, n| unsafe { sys::mnk_mesh_vertices(self.raw, b, c, n) })
    }

    /// Faces, 3 vertex indices per face.
    pub fn faces(&self) -> Result<Vec<i32>> {
        fill(|b, c, n| unsafe { sys::mnk_mesh_faces(self.raw, b, c, n) })
    }

    /// Checks the mesh (manifold, oriented, watertight, ...).
    pub fn validate(&self) -> Result<MeshReport> {
        let mut report = std::mem::MaybeUninit::<MeshReport>::uninit();
        check(unsafe { sys::mnk_mesh_report_init(report.as_mut_ptr(), sys::MNK_MESH_REPORT_VERSION) })?;
        let mut report = unsafe { report.assume_init() };
        check(unsafe { sys::mnk_mesh_validate(self.raw, &mut report) })?;
        Ok(report)
    }
}

impl Clone for Mesh {
    fn clone(&self) -> Mesh {
        let mut raw = ptr::null_mut();
        let status = unsafe { sys::mnk_mesh_copy(&mut raw, self.raw) };
        if status != sys::MNK_OK {
            panic!("mnk_mesh_copy failed: {}", check(status).unwrap_err());
        }
        Mesh { raw }
    }
}

impl Drop for Mesh {
    fn drop(&mut self) {
        unsafe { sys::mnk_mesh_free(self.raw) }
    }
}
