//! Raw declarations of manikin's C API: every function, struct and integer constant of
//! include/manikin/*.h, in the same order and with the same names and fields.
//!
//! This file is the one place where the Rust bindings declare the C API. To add a C function,
//! add one line to `c_functions!` (and its structs to `c_structs!`, its constants to
//! `c_constants!`); the drift test (`manikin/tests/drift.rs`) checks every declaration against
//! the C compiler's layouts and the symbols libmanikin.so exports. See docs/bindings.md.
#![allow(non_camel_case_types, non_snake_case, clippy::all)]

pub use std::os::raw::{c_char, c_int, c_void};

macro_rules! opaque {
    ($($name:ident),* $(,)?) => {
        $( #[repr(C)] pub struct $name { _private: [u8; 0] } )*
    };
}

macro_rules! c_structs {
    ($( pub struct $name:ident { $( pub $field:ident : $ty:ty ),* $(,)? } )*) => {
        $( #[repr(C)] #[derive(Copy, Clone, Debug)] pub struct $name { $( pub $field: $ty ),* } )*

        /// (struct, size, [(field, offset)]) of every struct declared here, for the drift test.
        pub fn struct_layouts() -> Vec<(&'static str, usize, Vec<(&'static str, usize)>)> {
            vec![ $( (stringify!($name), std::mem::size_of::<$name>(), vec![ $( (stringify!($field), {
                let probe = std::mem::MaybeUninit::<$name>::uninit();
                let base = probe.as_ptr();
                // Only the field's address is taken; nothing is read.
                unsafe { std::ptr::addr_of!((*base).$field) as usize - base as usize }
            }) ),* ]) ),* ]
        }
    };
}

macro_rules! c_functions {
    ($( pub fn $name:ident ( $( $arg:ident : $ty:ty ),* $(,)? ) $( -> $ret:ty )? ; )*) => {
        extern "C" { $( pub fn $name( $( $arg : $ty ),* ) $( -> $ret )? ; )* }

        /// Every function declared here with its address (taking it makes the linker resolve it
        /// in libmanikin.so), for the drift test.
        pub fn function_addresses() -> Vec<(&'static str, usize)> {
            vec![ $( (stringify!($name), $name as usize) ),* ]
        }
    };
}

macro_rules! c_constants {
    ($( $name:ident : $ty:ty = $value:expr ; )*) => {
        $( pub const $name: $ty = $value; )*

        /// Every constant declared here, for the drift test.
        pub const CONSTANTS: &[(&str, i64)] = &[ $( (stringify!($name), $name as i64) ),* ];
    };
}

/// Progress callback: `done` of `total` units of `stage`; return non-zero to cancel.
pub type mnk_progress_cb =
    Option<unsafe extern "C" fn(stage: *const c_char, done: u64, total: u64, payload: *mut c_void) -> c_int>;

opaque! {
    mnk_body,
    mnk_iic_coords,
    mnk_iic_decoder,
    mnk_iic_topology,
    mnk_manifold,
    mnk_mesh,
    mnk_model,
    mnk_reparam,
    mnk_synth,
    mnk_tape,
    mnk_template,
    mnk_adjuster,
    mnk_adjustment,
    mnk_scan_fit,
    mnk_scan_fitter,
    mnk_table,
    mnk_tetmesh,
    mnk_posed_body,
    mnk_poser,
}

c_constants! {
    MNK_BODY_ITEM_INFO_VERSION: u32 = 1;
    MNK_BODY_LANDMARK_INFO_VERSION: u32 = 1;
    MNK_EBUFS: c_int = -4;
    MNK_ECANCELLED: c_int = -16;
    MNK_ECORRUPT: c_int = -14;
    MNK_EFORMAT: c_int = -7;
    MNK_EINTERNAL: c_int = -17;
    MNK_EINVAL: c_int = -2;
    MNK_EIO: c_int = -5;
    MNK_EMESH: c_int = -8;
    MNK_ENOCONV: c_int = -11;
    MNK_ENOMEM: c_int = -3;
    MNK_ENOTFOUND: c_int = -15;
    MNK_EPARSE: c_int = -6;
    MNK_ERANGE: c_int = -12;
    MNK_ERROR: c_int = -1;
    MNK_ESOLVER: c_int = -10;
    MNK_ETOPOLOGY: c_int = -9;
    MNK_EVAL_GENDERS_BOTH: c_int = 0;
    MNK_EVAL_GENDERS_FEMALE: c_int = 1;
    MNK_EVAL_GENDERS_MALE: c_int = 2;
    MNK_EVAL_OPTIONS_VERSION: u32 = 2;
    MNK_EVAL_SCENARIOS_ALL: u32 = 15;
    MNK_EVAL_SCENARIO_A: u32 = 1;
    MNK_EVAL_SCENARIO_B: u32 = 2;
    MNK_EVAL_SCENARIO_C: u32 = 4;
    MNK_EVAL_SCENARIO_D: u32 = 8;
    MNK_EVERSION: c_int = -13;
    MNK_IIC_DECODE_OPTIONS_VERSION: u32 = 1;
    MNK_IIC_DECODE_REPORT_VERSION: u32 = 1;
    MNK_IIC_HANDLES_VERSION: u32 = 1;
    MNK_ITEM_DEGENERATE_LANDMARK: c_int = 6;
    MNK_ITEM_EMPTY_REGION: c_int = 8;
    MNK_ITEM_INVALID_BODY: c_int = 9;
    MNK_ITEM_LOOP_OPEN: c_int = 5;
    MNK_ITEM_LOOP_OUTSIDE_REGION: c_int = 10;
    MNK_ITEM_NOT_MEASURED: c_int = 1;
    MNK_ITEM_OK: c_int = 0;
    MNK_ITEM_OPEN_MESH: c_int = 2;
    MNK_ITEM_PATH_NOT_FOUND: c_int = 7;
    MNK_ITEM_PLANE_MISSES: c_int = 3;
    MNK_ITEM_POSE_FAILED: c_int = 11;
    MNK_ITEM_SEVERAL_LOOPS: c_int = 4;
    MNK_MANIFOLD_INFO_VERSION: u32 = 1;
    MNK_MANIFOLD_OPTIONS_VERSION: u32 = 1;
    MNK_MESH_REPORT_VERSION: u32 = 1;
    MNK_MODEL_BUILD_OPTIONS_VERSION: u32 = 1;
    MNK_MODEL_ITEM_INFO_VERSION: u32 = 1;
    MNK_MODEL_OPTIONS_VERSION: u32 = 1;
    MNK_MODEL_SECTION_INFO_VERSION: u32 = 1;
    MNK_OK: c_int = 0;
    MNK_POPULATION_OPTIONS_VERSION: u32 = 2;
    MNK_READ_OPTIONS_VERSION: u32 = 1;
    MNK_RENDER_OPTIONS_VERSION: u32 = 1;
    MNK_REPARAM_OPTIONS_VERSION: u32 = 1;
    MNK_REPARAM_REPORT_VERSION: u32 = 1;
    MNK_SPECTRUM_OPTIONS_VERSION: u32 = 1;
    MNK_SPLIT_ALL: c_int = 0;
    MNK_SPLIT_TEST: c_int = 2;
    MNK_SPLIT_TRAIN: c_int = 1;
    MNK_SYNTH_REQUEST_VERSION: u32 = 1;
    MNK_TAPE_OPTIONS_VERSION: u32 = 2;
    MNK_WRITE_OPTIONS_VERSION: u32 = 1;
    MNK_ADJUSTER_OPTIONS_VERSION: u32 = 1;
    MNK_ADJUST_REQUEST_VERSION: u32 = 1;
    MNK_ADJUST_SUMMARY_VERSION: u32 = 1;
    MNK_ADJUST_ITEM_REPORT_VERSION: u32 = 1;
    MNK_TAPE_TABLE_THESIS: c_int = 0;
    MNK_TAPE_TABLE_PROTOCOL: c_int = 1;
    MNK_ITEM_PROTOCOL_VERSION: u32 = 1;
    MNK_SCAN_UNITS_AUTO: c_int = 0;
    MNK_SCAN_UNITS_MM: c_int = 1;
    MNK_SCAN_UNITS_M: c_int = 2;
    MNK_SCAN_FITTER_OPTIONS_VERSION: u32 = 1;
    MNK_SCAN_FRAME_BODY: c_int = 0;
    MNK_SCAN_FRAME_SCAN: c_int = 1;
    MNK_SCAN_FIT_SUMMARY_VERSION: u32 = 1;
    MNK_TETRA_MIN_QUALITY: c_int = 1;
    MNK_TETRA_DEFAULT_QUALITY: c_int = 2;
    MNK_TETRA_OPTIONS_VERSION: u32 = 1;
    MNK_BOUNDARY_OPTIONS_VERSION: u32 = 1;
    MNK_SAMPLE_OPTIONS_VERSION: u32 = 1;
    MNK_POSE_OPTIONS_VERSION: u32 = 2;
    MNK_GLTF_OPTIONS_VERSION: u32 = 1;
    MNK_SEAT_REPORT_VERSION: u32 = 1;
}

c_structs! {
    pub struct mnk_error {
        pub code: c_int,
        pub message: *const c_char,
    }
    pub struct mnk_read_options {
        pub version: u32,
        pub format: c_int,
        pub group: *const c_char,
    }
    pub struct mnk_write_options {
        pub version: u32,
        pub format: c_int,
        pub encoding: c_int,
    }
    pub struct mnk_mesh_report {
        pub version: u32,
        pub vertex_count: u64,
        pub face_count: u64,
        pub edge_count: u64,
        pub boundary_edge_count: u64,
        pub boundary_loop_count: u64,
        pub nonmanifold_edge_count: u64,
        pub nonmanifold_vertex_count: u64,
        pub inconsistent_edge_count: u64,
        pub degenerate_face_count: u64,
        pub nonfinite_vertex_count: u64,
        pub isolated_vertex_count: u64,
        pub component_count: u64,
        pub euler_characteristic: i64,
        pub genus: i64,
        pub is_manifold: c_int,
        pub is_oriented: c_int,
        pub is_watertight: c_int,
        pub bbox_min: [f64; 3],
        pub bbox_max: [f64; 3],
    }
    pub struct mnk_landmark_info {
        pub id: *const c_char,
        pub rule: *const c_char,
        pub face: i32,
        pub bary: [f64; 3],
        pub position: [f64; 3],
    }
    pub struct mnk_tape_options {
        pub version: u32,
        pub density_kg_per_l: f64,
        pub table: u32,
    }
    pub struct mnk_item_info {
        pub id: *const c_char,
        pub name: *const c_char,
        pub unit: *const c_char,
        pub ansur_column: *const c_char,
        pub iso_class: *const c_char,
        pub iso_limit_mm: f64,
        pub how: *const c_char,
    }
    pub struct mnk_item_value {
        pub value: f64,
        pub status: c_int,
        pub message: [c_char; 200],
    }
    pub struct mnk_render_options {
        pub version: u32,
        pub view: c_int,
        pub height: c_int,
        pub points: *const f64,
        pub n_points: usize,
    }
    pub struct mnk_model_options {
        pub version: u32,
        pub verify: c_int,
        pub load: c_int,
    }
    pub struct mnk_model_section_info {
        pub version: u32,
        pub r#type: u32,
        pub rank: u32,
        pub flags: u32,
        pub dims: [u64; 4],
        pub offset: u64,
        pub size: u64,
    }
    pub struct mnk_model_item_info {
        pub version: u32,
        pub id: *const c_char,
        pub name: *const c_char,
        pub unit: *const c_char,
        pub iso_limit_mm: f64,
    }
    pub struct mnk_model_build_options {
        pub version: u32,
        pub spectrum_k: u32,
        pub neighbors: u32,
        pub dimension: u32,
        pub max_samples_per_gender: u32,
        pub threads: u32,
        pub progress: mnk_progress_cb,
        pub payload: *mut c_void,
    }
    pub struct mnk_manifold_options {
        pub version: u32,
        pub neighbors: i32,
        pub dimension: i32,
        pub explained_variance: f64,
        pub centering: i32,
        pub precompute: i32,
        pub eigensolver: i32,
    }
    pub struct mnk_manifold_info {
        pub version: u32,
        pub sample_count: u64,
        pub descriptor_dimension: u64,
        pub neighbors: u32,
        pub dimension: u32,
        pub estimated_dimension: u32,
        pub explained_variance: f64,
        pub explained_at_dimension: f64,
        pub smallest_eigenvalue: f64,
        pub largest_eigenvalue: f64,
        pub eigensolver: i32,
    }
    pub struct mnk_reparam_options {
        pub version: u32,
        pub kernel: i32,
        pub sigma: f64,
        pub sigma_min: f64,
        pub sigma_max: f64,
        pub per_decade: i32,
        pub condition_limit: f64,
    }
    pub struct mnk_reparam_report {
        pub version: u32,
        pub kernel: i32,
        pub sigma: f64,
        pub mean_loocv: f64,
        pub max_condition: f64,
        pub condition_limit: f64,
        pub sweep_rows: u64,
    }
    pub struct mnk_reparam_sweep_row {
        pub kernel: i32,
        pub ill_conditioned: u32,
        pub spaces: u32,
        pub chosen: u32,
        pub sigma: f64,
        pub mean_loocv: f64,
        pub median_loocv: f64,
        pub median_condition: f64,
        pub max_condition: f64,
    }
    pub struct mnk_iic_decode_options {
        pub version: u32,
        pub orthonormalization: c_int,
        pub frame_solver: c_int,
        pub cg_tolerance: f64,
        pub cg_max_iterations: c_int,
        pub gauge_steps: c_int,
        pub direct_fallback: c_int,
        pub refine_max_iterations: c_int,
        pub refine_epsilon: f64,
        pub refine_weight: f64,
    }
    pub struct mnk_iic_frame_handle {
        pub face: i32,
        pub hard: c_int,
        pub weight: f64,
        pub frame: [f64; 9],
    }
    pub struct mnk_iic_position_handle {
        pub vertex: i32,
        pub hard: c_int,
        pub weight: f64,
        pub position: [f64; 3],
    }
    pub struct mnk_iic_handles {
        pub version: u32,
        pub frames: *const mnk_iic_frame_handle,
        pub n_frames: usize,
        pub positions: *const mnk_iic_position_handle,
        pub n_positions: usize,
    }
    pub struct mnk_iic_decode_report {
        pub version: u32,
        pub cg_iterations: c_int,
        pub gauge_steps: c_int,
        pub cg_relative_residual: f64,
        pub used_direct: c_int,
        pub refine_iterations: c_int,
        pub length_error: f64,
        pub flat_triangles: usize,
    }
    pub struct mnk_population_options {
        pub version: u32,
        pub split: c_int,
        pub limit: u32,
        pub threads: u32,
        pub resume: c_int,
        pub density_kg_per_litre: f64,
        pub progress: mnk_progress_cb,
        pub payload: *mut c_void,
        pub adjust: c_int,
    }
    pub struct mnk_population_summary {
        pub total: u64,
        pub skipped: u64,
        pub fitted: u64,
        pub seconds: f64,
    }
    pub struct mnk_eval_options {
        pub version: u32,
        pub ansur_dir: *const c_char,
        pub shared_dir: *const c_char,
        pub population_path: *const c_char,
        pub out_dir: *const c_char,
        pub subjects: u32,
        pub genders: c_int,
        pub seed: u64,
        pub scenarios: u32,
        pub pca_rank: u32,
        pub pca_max_bodies: u32,
        pub progress: mnk_progress_cb,
        pub payload: *mut c_void,
        pub model_path: *const c_char,
        pub synth_ablations: c_int,
    }
    pub struct mnk_eval_summary {
        pub subjects: u32,
        pub methods: u32,
        pub rows: u64,
        pub seconds: f64,
    }
    pub struct mnk_spectrum_options {
        pub version: u32,
        pub kind: c_int,
        pub k: u32,
        pub raw: c_int,
        pub slice_size: u32,
        pub tol: f64,
    }
    pub struct mnk_synth_item {
        pub id: *const c_char,
        pub value: f64,
    }
    pub struct mnk_synth_request {
        pub version: u32,
        pub gender: c_int,
        pub items: *const mnk_synth_item,
        pub item_count: usize,
        pub completion: c_int,
        pub extrapolation: f64,
        pub refine_iterations: c_int,
        pub refine_tolerance: f64,
        pub blend: c_int,
    }
    pub struct mnk_body_item_info {
        pub version: u32,
        pub id: *const c_char,
        pub unit: *const c_char,
        pub requested: c_int,
        pub requested_value: f64,
        pub target: f64,
        pub achieved: f64,
        pub status: c_int,
        pub message: *const c_char,
    }
    pub struct mnk_body_landmark_info {
        pub version: u32,
        pub id: *const c_char,
        pub position: [f64; 3],
    }
    pub struct mnk_item_protocol {
        pub version: u32,
        pub posture: *const c_char,
        pub instrument: *const c_char,
        pub aliases: *const c_char,
        pub grade: *const c_char,
        pub ansur_scale: f64,
    }
    pub struct mnk_tetra_options {
        pub version: u32,
        pub quality: f64,
        pub max_volume: f64,
        pub keep_surface: c_int,
        pub timeout_seconds: f64,
        pub program: *const c_char,
    }
    pub struct mnk_adjuster_options {
        pub version: u32,
        pub eigenfunctions: c_int,
        pub symmetric: c_int,
        pub energy_order: c_int,
        pub max_energy: f64,
    }
    pub struct mnk_adjust_item {
        pub id: *const c_char,
        pub mode: c_int,
        pub value: f64,
        pub weight: f64,
        pub tolerance: f64,
    }
    pub struct mnk_adjust_request {
        pub version: u32,
        pub items: *const mnk_adjust_item,
        pub item_count: usize,
        pub unnamed: c_int,
        pub tolerance_fraction: f64,
        pub max_iterations: c_int,
        pub check_intersections: c_int,
        pub allow_partial: c_int,
        pub keep_tolerance_fraction: f64,
    }
    pub struct mnk_adjust_summary {
        pub version: u32,
        pub reached: c_int,
        pub iterations: c_int,
        pub energy: f64,
        pub energy_bounded: c_int,
        pub max_displacement_mm: f64,
        pub rms_displacement_mm: f64,
        pub intersections_introduced: c_int,
        pub problem_count: usize,
    }
    pub struct mnk_adjust_item_report {
        pub version: u32,
        pub id: *const c_char,
        pub mode: c_int,
        pub target: f64,
        pub before: f64,
        pub after: f64,
        pub tolerance: f64,
        pub weight: f64,
        pub reached: c_int,
        pub note: *const c_char,
    }
    pub struct mnk_scan_fitter_options {
        pub version: u32,
        pub units: c_int,
        pub shape_prior: c_int,
        pub prior_components: u32,
        pub rough_registration: c_int,
        pub tetgen_program: *const c_char,
        pub max_median_mm: f64,
        pub max_unsupported: f64,
        pub threads: u32,
        pub progress: mnk_progress_cb,
        pub payload: *mut c_void,
    }
    pub struct mnk_scan_landmark {
        pub landmark: usize,
        pub position: [f64; 3],
    }
    pub struct mnk_scan_fit_summary {
        pub version: u32,
        pub ok: c_int,
        pub units: c_int,
        pub units_detected: c_int,
        pub mean_distance_mm: f64,
        pub median_distance_mm: f64,
        pub p95_distance_mm: f64,
        pub unsupported_share: f64,
        pub alignment_distance_mm: f64,
        pub scan_to_body: [f64; 16],
        pub seconds: f64,
        pub failure: [c_char; 240],
    }
    pub struct mnk_bone_info {
        pub name: *const c_char,
        pub parent: i32,
        pub head: i32,
        pub tail: i32,
    }
    pub struct mnk_joint_rotation {
        pub bone: *const c_char,
        pub degrees: [f64; 3],
    }
    pub struct mnk_pose_options {
        pub version: u32,
        pub posture: *const c_char,
        pub rotations: *const mnk_joint_rotation,
        pub n_rotations: usize,
        pub skinning: c_int,
        pub keep_floor: c_int,
        pub seat: *const mnk_seat_angles,
        pub h_point: *const f64,
    }
    pub struct mnk_boundary_options {
        pub version: u32,
        pub gender: c_int,
        pub items: *const *const c_char,
        pub item_count: usize,
        pub accommodation: f64,
        pub diagonals: c_int,
    }
    pub struct mnk_marginal_target {
        pub id: *const c_char,
        pub mean: f64,
        pub sd: f64,
    }
    pub struct mnk_sample_options {
        pub version: u32,
        pub gender: c_int,
        pub count: usize,
        pub seed: u64,
        pub given: *const mnk_synth_item,
        pub given_count: usize,
        pub targets: *const mnk_marginal_target,
        pub target_count: usize,
        pub within_range: c_int,
        pub extrapolation: f64,
    }
    pub struct mnk_seat_angles {
        pub thigh: f64,
        pub knee: f64,
        pub trunk: f64,
    }
    pub struct mnk_seat_report {
        pub version: u32,
        pub h_point: [f64; 3],
        pub eye_point: [f64; 3],
        pub seat_height: f64,
        pub thigh_angle: [f64; 2],
        pub knee_angle: [f64; 2],
        pub trunk_angle: f64,
    }
    pub struct mnk_gltf_options {
        pub version: u32,
        pub name: *const c_char,
        pub poser: *const mnk_poser,
        pub posed: *const mnk_posed_body,
        pub tmpl: *const mnk_template,
        pub body: *const mnk_body,
        pub extras_json: *const c_char,
    }
}

c_functions! {
    pub fn mnk_error_last() -> *const mnk_error;
    pub fn mnk_error_clear();
    pub fn mnk_strerror(code: c_int) -> *const c_char;
    pub fn mnk_read_options_init(opts: *mut mnk_read_options, version: u32) -> c_int;
    pub fn mnk_write_options_init(opts: *mut mnk_write_options, version: u32) -> c_int;
    pub fn mnk_mesh_new(out: *mut *mut mnk_mesh, vertices: *const f64, n_vertices: usize, faces: *const i32, n_faces: usize) -> c_int;
    pub fn mnk_mesh_read(out: *mut *mut mnk_mesh, path: *const c_char, opts: *const mnk_read_options) -> c_int;
    pub fn mnk_mesh_write(mesh: *const mnk_mesh, path: *const c_char, opts: *const mnk_write_options) -> c_int;
    pub fn mnk_mesh_copy(out: *mut *mut mnk_mesh, mesh: *const mnk_mesh) -> c_int;
    pub fn mnk_mesh_free(mesh: *mut mnk_mesh);
    pub fn mnk_mesh_vertex_count(mesh: *const mnk_mesh) -> usize;
    pub fn mnk_mesh_face_count(mesh: *const mnk_mesh) -> usize;
    pub fn mnk_mesh_vertices(mesh: *const mnk_mesh, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_mesh_faces(mesh: *const mnk_mesh, buffer: *mut i32, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_mesh_face_labels(mesh: *const mnk_mesh, buffer: *mut i32, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_mesh_label_count(mesh: *const mnk_mesh) -> usize;
    pub fn mnk_mesh_label_name(mesh: *const mnk_mesh, index: usize, buffer: *mut c_char, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_mesh_report_init(report: *mut mnk_mesh_report, version: u32) -> c_int;
    pub fn mnk_mesh_validate(mesh: *const mnk_mesh, report: *mut mnk_mesh_report) -> c_int;
    pub fn mnk_template_load(out: *mut *mut mnk_template, shared_dir: *const c_char) -> c_int;
    pub fn mnk_template_free(tmpl: *mut mnk_template);
    pub fn mnk_template_mesh(out: *mut *mut mnk_mesh, tmpl: *const mnk_template, up_axis: c_int) -> c_int;
    pub fn mnk_template_landmark_count(tmpl: *const mnk_template) -> usize;
    pub fn mnk_template_landmark(tmpl: *const mnk_template, index: usize, out: *mut mnk_landmark_info) -> c_int;
    pub fn mnk_tape_options_init(opts: *mut mnk_tape_options, version: u32) -> c_int;
    pub fn mnk_tape_new(out: *mut *mut mnk_tape, tmpl: *const mnk_template, opts: *const mnk_tape_options) -> c_int;
    pub fn mnk_tape_free(tape: *mut mnk_tape);
    pub fn mnk_tape_item_count(tape: *const mnk_tape) -> usize;
    pub fn mnk_tape_item_info(tape: *const mnk_tape, index: usize, out: *mut mnk_item_info) -> c_int;
    pub fn mnk_tape_find_item(tape: *const mnk_tape, id: *const c_char, out_index: *mut usize) -> c_int;
    pub fn mnk_item_status_string(status: c_int) -> *const c_char;
    pub fn mnk_tape_measure(tape: *const mnk_tape, body: *const mnk_mesh, items: *const usize, n_items: usize, out: *mut mnk_item_value) -> c_int;
    pub fn mnk_tape_landmark_positions(tape: *const mnk_tape, body: *const mnk_mesh, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_render_options_init(opts: *mut mnk_render_options, version: u32) -> c_int;
    pub fn mnk_render_png(mesh: *const mnk_mesh, path: *const c_char, opts: *const mnk_render_options) -> c_int;
    pub fn mnk_model_options_init(opts: *mut mnk_model_options, version: u32) -> c_int;
    pub fn mnk_model_open(out: *mut *mut mnk_model, path: *const c_char, opts: *const mnk_model_options) -> c_int;
    pub fn mnk_model_free(model: *mut mnk_model);
    pub fn mnk_model_format_version(model: *const mnk_model, major: *mut u32, minor: *mut u32) -> c_int;
    pub fn mnk_model_format_supported(major: *mut u32, minor: *mut u32);
    pub fn mnk_model_verify(model: *const mnk_model) -> c_int;
    pub fn mnk_model_section_count(model: *const mnk_model) -> usize;
    pub fn mnk_model_section_name(model: *const mnk_model, index: usize, buffer: *mut c_char, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_model_section_info_init(info: *mut mnk_model_section_info, version: u32) -> c_int;
    pub fn mnk_model_type_name(r#type: u32) -> *const c_char;
    pub fn mnk_model_section_describe(model: *const mnk_model, index: usize, info: *mut mnk_model_section_info) -> c_int;
    pub fn mnk_model_provenance_count(model: *const mnk_model) -> usize;
    pub fn mnk_model_provenance_key(model: *const mnk_model, index: usize, buffer: *mut c_char, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_model_provenance_value(model: *const mnk_model, key: *const c_char, buffer: *mut c_char, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_model_has_shape(model: *const mnk_model) -> c_int;
    pub fn mnk_model_item_count(model: *const mnk_model) -> usize;
    pub fn mnk_model_item_id(model: *const mnk_model, index: usize, buffer: *mut c_char, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_model_item_info_init(info: *mut mnk_model_item_info, version: u32) -> c_int;
    pub fn mnk_model_item_describe(model: *const mnk_model, index: usize, info: *mut mnk_model_item_info) -> c_int;
    pub fn mnk_model_item_range(model: *const mnk_model, gender: c_int, id: *const c_char, min: *mut f64, max: *mut f64) -> c_int;
    pub fn mnk_model_sample_count(model: *const mnk_model, gender: c_int, out: *mut usize) -> c_int;
    pub fn mnk_model_build_options_init(opts: *mut mnk_model_build_options, version: u32) -> c_int;
    pub fn mnk_model_build(population_path: *const c_char, shared_dir: *const c_char, output_path: *const c_char, opts: *const mnk_model_build_options) -> c_int;
    pub fn mnk_manifold_options_init(opts: *mut mnk_manifold_options, version: u32) -> c_int;
    pub fn mnk_manifold_learn(out: *mut *mut mnk_manifold, samples: *const f64, n_samples: usize, dimension: usize, opts: *const mnk_manifold_options) -> c_int;
    pub fn mnk_manifold_free(manifold: *mut mnk_manifold);
    pub fn mnk_manifold_info_init(info: *mut mnk_manifold_info, version: u32) -> c_int;
    pub fn mnk_manifold_get_info(manifold: *const mnk_manifold, info: *mut mnk_manifold_info) -> c_int;
    pub fn mnk_manifold_explained_variance(manifold: *const mnk_manifold, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_manifold_parameters(manifold: *const mnk_manifold, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_manifold_neighbors(manifold: *const mnk_manifold, buffer: *mut i32, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_manifold_reconstruct(manifold: *const mnk_manifold, parameter: *const f64, m: usize, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_manifold_weights(manifold: *const mnk_manifold, parameter: *const f64, m: usize, indices: *mut i32, weights: *mut f64, capacity: usize, needed: *mut usize, local_space: *mut i32) -> c_int;
    pub fn mnk_manifold_project(manifold: *const mnk_manifold, descriptor: *const f64, n: usize, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_reparam_options_init(opts: *mut mnk_reparam_options, version: u32) -> c_int;
    pub fn mnk_reparam_fit(out: *mut *mut mnk_reparam, manifold: *const mnk_manifold, body_sizes: *const f64, n_samples: usize, n_items: usize, opts: *const mnk_reparam_options) -> c_int;
    pub fn mnk_reparam_fit_local(out: *mut *mut mnk_reparam, body_sizes: *const f64, n_samples: usize, n_items: usize, parameters: *const f64, m: usize, local_spaces: *const i32, k: usize, opts: *const mnk_reparam_options) -> c_int;
    pub fn mnk_reparam_free(reparam: *mut mnk_reparam);
    pub fn mnk_reparam_evaluate(reparam: *const mnk_reparam, body_sizes: *const f64, n_items: usize, buffer: *mut f64, capacity: usize, needed: *mut usize, local_space: *mut i32) -> c_int;
    pub fn mnk_reparam_report_init(report: *mut mnk_reparam_report, version: u32) -> c_int;
    pub fn mnk_reparam_get_report(reparam: *const mnk_reparam, report: *mut mnk_reparam_report) -> c_int;
    pub fn mnk_reparam_sweep(reparam: *const mnk_reparam, buffer: *mut mnk_reparam_sweep_row, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_reparam_write_sweep_csv(reparam: *const mnk_reparam, path: *const c_char) -> c_int;
    pub fn mnk_iic_topology_new(out: *mut *mut mnk_iic_topology, mesh: *const mnk_mesh) -> c_int;
    pub fn mnk_iic_topology_free(topology: *mut mnk_iic_topology);
    pub fn mnk_iic_topology_vertex_count(topology: *const mnk_iic_topology) -> usize;
    pub fn mnk_iic_topology_face_count(topology: *const mnk_iic_topology) -> usize;
    pub fn mnk_iic_topology_edge_count(topology: *const mnk_iic_topology) -> usize;
    pub fn mnk_iic_topology_edges(topology: *const mnk_iic_topology, buffer: *mut i32, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_iic_topology_edge_faces(topology: *const mnk_iic_topology, buffer: *mut i32, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_iic_face_frame(out: *mut f64, topology: *const mnk_iic_topology, vertices: *const f64, n_vertices: usize, face: i32) -> c_int;
    pub fn mnk_iic_encode(out: *mut *mut mnk_iic_coords, topology: *const mnk_iic_topology, vertices: *const f64, n_vertices: usize, storage: c_int) -> c_int;
    pub fn mnk_iic_coords_new(out: *mut *mut mnk_iic_coords, topology: *const mnk_iic_topology, values: *const f64, n_edges: usize, storage: c_int) -> c_int;
    pub fn mnk_iic_coords_free(coords: *mut mnk_iic_coords);
    pub fn mnk_iic_coords_edge_count(coords: *const mnk_iic_coords) -> usize;
    pub fn mnk_iic_coords_storage(coords: *const mnk_iic_coords) -> c_int;
    pub fn mnk_iic_coords_values(coords: *const mnk_iic_coords, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_iic_blend(out: *mut *mut mnk_iic_coords, sets: *const *const mnk_iic_coords, weights: *const f64, n: usize, storage: c_int) -> c_int;
    pub fn mnk_iic_decode_options_init(opts: *mut mnk_iic_decode_options, version: u32) -> c_int;
    pub fn mnk_iic_handles_init(handles: *mut mnk_iic_handles, version: u32) -> c_int;
    pub fn mnk_iic_decode_report_init(report: *mut mnk_iic_decode_report, version: u32) -> c_int;
    pub fn mnk_iic_decoder_new(out: *mut *mut mnk_iic_decoder, topology: *const mnk_iic_topology) -> c_int;
    pub fn mnk_iic_decoder_free(decoder: *mut mnk_iic_decoder);
    pub fn mnk_iic_decode(decoder: *mut mnk_iic_decoder, coords: *const mnk_iic_coords, opts: *const mnk_iic_decode_options, handles: *const mnk_iic_handles, vertices: *mut f64, capacity: usize, needed: *mut usize, report: *mut mnk_iic_decode_report) -> c_int;
    pub fn mnk_population_options_init(opts: *mut mnk_population_options, version: u32) -> c_int;
    pub fn mnk_population_default_density(male: c_int) -> f64;
    pub fn mnk_population_build(out: *mut mnk_population_summary, shared_dir: *const c_char, output_path: *const c_char, options: *const mnk_population_options) -> c_int;
    pub fn mnk_population_report(population_path: *const c_char, csv_path: *const c_char, markdown_path: *const c_char) -> c_int;
    pub fn mnk_eval_options_init(opts: *mut mnk_eval_options, version: u32) -> c_int;
    pub fn mnk_eval_run(out: *mut mnk_eval_summary, options: *const mnk_eval_options) -> c_int;
    pub fn mnk_spectrum_options_init(opts: *mut mnk_spectrum_options, version: u32) -> c_int;
    pub fn mnk_mesh_spectrum(mesh: *const mnk_mesh, opts: *const mnk_spectrum_options, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_synth_new(out: *mut *mut mnk_synth, model: *const mnk_model) -> c_int;
    pub fn mnk_synth_free(synth: *mut mnk_synth);
    pub fn mnk_synth_request_init(req: *mut mnk_synth_request, version: u32) -> c_int;
    pub fn mnk_synth_generate(out: *mut *mut mnk_body, synth: *mut mnk_synth, req: *const mnk_synth_request) -> c_int;
    pub fn mnk_body_free(body: *mut mnk_body);
    pub fn mnk_body_gender(body: *const mnk_body) -> c_int;
    pub fn mnk_body_mesh(out: *mut *mut mnk_mesh, body: *const mnk_body) -> c_int;
    pub fn mnk_body_item_count(body: *const mnk_body) -> usize;
    pub fn mnk_body_item_info_init(info: *mut mnk_body_item_info, version: u32) -> c_int;
    pub fn mnk_body_item(body: *const mnk_body, index: usize, info: *mut mnk_body_item_info) -> c_int;
    pub fn mnk_body_landmark_count(body: *const mnk_body) -> usize;
    pub fn mnk_body_landmark_info_init(info: *mut mnk_body_landmark_info, version: u32) -> c_int;
    pub fn mnk_body_landmark(body: *const mnk_body, index: usize, info: *mut mnk_body_landmark_info) -> c_int;
    pub fn mnk_version() -> *const c_char;
    pub fn mnk_version_number() -> c_int;
    pub fn mnk_build_info() -> *const c_char;
    pub fn mnk_mesh_warning_count(mesh: *const mnk_mesh) -> usize;
    pub fn mnk_mesh_warning(mesh: *const mnk_mesh, index: usize, buffer: *mut c_char, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_tape_item_protocol(tape: *const mnk_tape, index: usize, out: *mut mnk_item_protocol) -> c_int;
    pub fn mnk_population_from_scans(out: *mut mnk_population_summary, shared_dir: *const c_char, scans_dir: *const c_char, people_csv: *const c_char, output_path: *const c_char, options: *const mnk_population_options) -> c_int;
    pub fn mnk_table_read(out: *mut *mut mnk_table, path: *const c_char) -> c_int;
    pub fn mnk_table_parse(out: *mut *mut mnk_table, bytes: *const c_char, size: usize, name: *const c_char) -> c_int;
    pub fn mnk_table_free(table: *mut mnk_table);
    pub fn mnk_table_record_count(table: *const mnk_table) -> usize;
    pub fn mnk_table_field_count(table: *const mnk_table, record: usize) -> usize;
    pub fn mnk_table_field(table: *const mnk_table, record: usize, field: usize) -> *const c_char;
    pub fn mnk_table_line(table: *const mnk_table, record: usize) -> u64;
    pub fn mnk_table_column(table: *const mnk_table, record: usize, field: usize) -> u64;
    pub fn mnk_tetra_options_init(opts: *mut mnk_tetra_options, version: u32) -> c_int;
    pub fn mnk_tetrahedralize(out: *mut *mut mnk_tetmesh, surface: *const mnk_mesh, opts: *const mnk_tetra_options) -> c_int;
    pub fn mnk_tetmesh_free(mesh: *mut mnk_tetmesh);
    pub fn mnk_tetmesh_vertex_count(mesh: *const mnk_tetmesh) -> usize;
    pub fn mnk_tetmesh_tet_count(mesh: *const mnk_tetmesh) -> usize;
    pub fn mnk_tetmesh_boundary_face_count(mesh: *const mnk_tetmesh) -> usize;
    pub fn mnk_tetmesh_vertices(mesh: *const mnk_tetmesh, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_tetmesh_tets(mesh: *const mnk_tetmesh, buffer: *mut i32, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_tetmesh_boundary_faces(mesh: *const mnk_tetmesh, buffer: *mut i32, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_tetmesh_volume(mesh: *const mnk_tetmesh) -> f64;
    pub fn mnk_tetmesh_write(mesh: *const mnk_tetmesh, path: *const c_char) -> c_int;
    pub fn mnk_adjuster_options_init(opts: *mut mnk_adjuster_options, version: u32) -> c_int;
    pub fn mnk_adjuster_new(out: *mut *mut mnk_adjuster, tmpl: *const mnk_template, tape: *const mnk_tape, opts: *const mnk_adjuster_options) -> c_int;
    pub fn mnk_adjuster_free(adjuster: *mut mnk_adjuster);
    pub fn mnk_adjust_request_init(req: *mut mnk_adjust_request, version: u32) -> c_int;
    pub fn mnk_adjust_mesh(out: *mut *mut mnk_adjustment, adjuster: *const mnk_adjuster, body: *const mnk_mesh, req: *const mnk_adjust_request) -> c_int;
    pub fn mnk_adjustment_free(adjustment: *mut mnk_adjustment);
    pub fn mnk_adjustment_reached(adjustment: *const mnk_adjustment) -> c_int;
    pub fn mnk_adjustment_mesh(out: *mut *mut mnk_mesh, adjustment: *const mnk_adjustment) -> c_int;
    pub fn mnk_adjust_summary_init(summary: *mut mnk_adjust_summary, version: u32) -> c_int;
    pub fn mnk_adjustment_summary(adjustment: *const mnk_adjustment, out: *mut mnk_adjust_summary) -> c_int;
    pub fn mnk_adjustment_problem(adjustment: *const mnk_adjustment, index: usize) -> *const c_char;
    pub fn mnk_adjustment_item_count(adjustment: *const mnk_adjustment) -> usize;
    pub fn mnk_adjust_item_report_init(report: *mut mnk_adjust_item_report, version: u32) -> c_int;
    pub fn mnk_adjustment_item(adjustment: *const mnk_adjustment, index: usize, out: *mut mnk_adjust_item_report) -> c_int;
    pub fn mnk_scan_fitter_options_init(opts: *mut mnk_scan_fitter_options, version: u32) -> c_int;
    pub fn mnk_scan_fitter_new(out: *mut *mut mnk_scan_fitter, shared_dir: *const c_char, opts: *const mnk_scan_fitter_options) -> c_int;
    pub fn mnk_scan_fitter_free(fitter: *mut mnk_scan_fitter);
    pub fn mnk_scan_landmarks_read(fitter: *const mnk_scan_fitter, path: *const c_char, buffer: *mut mnk_scan_landmark, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_scan_fitter_fit(fitter: *const mnk_scan_fitter, scan: *const mnk_mesh, landmarks: *const mnk_scan_landmark, n_landmarks: usize, out: *mut *mut mnk_scan_fit) -> c_int;
    pub fn mnk_scan_fit_free(fit: *mut mnk_scan_fit);
    pub fn mnk_scan_fit_body(fit: *const mnk_scan_fit, frame: c_int, out: *mut *mut mnk_mesh) -> c_int;
    pub fn mnk_scan_fit_summary_init(summary: *mut mnk_scan_fit_summary, version: u32) -> c_int;
    pub fn mnk_scan_fit_get_summary(fit: *const mnk_scan_fit, summary: *mut mnk_scan_fit_summary) -> c_int;
    pub fn mnk_scan_fit_distances(fit: *const mnk_scan_fit, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_scan_fit_support(fit: *const mnk_scan_fit, buffer: *mut u8, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_poser_new(out: *mut *mut mnk_poser, shared_dir: *const c_char) -> c_int;
    pub fn mnk_poser_free(poser: *mut mnk_poser);
    pub fn mnk_poser_posture_count(poser: *const mnk_poser) -> usize;
    pub fn mnk_poser_posture_name(poser: *const mnk_poser, index: usize) -> *const c_char;
    pub fn mnk_poser_bone_count(poser: *const mnk_poser) -> usize;
    pub fn mnk_poser_joint_count(poser: *const mnk_poser) -> usize;
    pub fn mnk_poser_bone(poser: *const mnk_poser, index: usize, out: *mut mnk_bone_info) -> c_int;
    pub fn mnk_poser_joint_name(poser: *const mnk_poser, index: usize) -> *const c_char;
    pub fn mnk_pose_options_init(opts: *mut mnk_pose_options, version: u32) -> c_int;
    pub fn mnk_body_pose(out: *mut *mut mnk_posed_body, poser: *const mnk_poser, body: *const mnk_mesh, opts: *const mnk_pose_options) -> c_int;
    pub fn mnk_posed_body_free(posed: *mut mnk_posed_body);
    pub fn mnk_posed_body_mesh(out: *mut *mut mnk_mesh, posed: *const mnk_posed_body) -> c_int;
    pub fn mnk_posed_body_joints(posed: *const mnk_posed_body, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_posed_body_rest_joints(posed: *const mnk_posed_body, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_posed_body_vertex_transforms(posed: *const mnk_posed_body, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_posed_body_landmarks(posed: *const mnk_posed_body, tmpl: *const mnk_template, buffer: *mut f64, capacity: usize, needed: *mut usize) -> c_int;
    pub fn mnk_posed_body_seat_height(posed: *const mnk_posed_body) -> f64;
    pub fn mnk_model_size_gaussian(model: *const mnk_model, gender: c_int, mean: *mut f64, mean_capacity: usize, covariance: *mut f64, covariance_capacity: usize, p: *mut usize) -> c_int;
    pub fn mnk_percentile_value(model: *const mnk_model, gender: c_int, id: *const c_char, percent: f64, value: *mut f64) -> c_int;
    pub fn mnk_boundary_options_init(opts: *mut mnk_boundary_options, version: u32) -> c_int;
    pub fn mnk_boundary_family(model: *const mnk_model, opts: *const mnk_boundary_options, points: *mut f64, capacity: usize, needed: *mut usize, radius: *mut f64) -> c_int;
    pub fn mnk_sample_options_init(opts: *mut mnk_sample_options, version: u32) -> c_int;
    pub fn mnk_sample_sizes(model: *const mnk_model, opts: *const mnk_sample_options, sizes: *mut f64, capacity: usize, needed: *mut usize, rejected: *mut usize) -> c_int;
    pub fn mnk_seat_report_init(report: *mut mnk_seat_report, version: u32) -> c_int;
    pub fn mnk_posed_body_seat_report(posed: *const mnk_posed_body, tmpl: *const mnk_template, out: *mut mnk_seat_report) -> c_int;
    pub fn mnk_gltf_options_init(opts: *mut mnk_gltf_options, version: u32) -> c_int;
    pub fn mnk_gltf_write(mesh: *const mnk_mesh, path: *const c_char, opts: *const mnk_gltf_options) -> c_int;
}
