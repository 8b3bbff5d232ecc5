// Raw declarations of manikin's C API: every function, struct and integer constant of
// include/manikin/*.h with the C names and fields, and one SafeHandle per opaque handle.
//
// This file is the one place where the C# binding declares the C API. To add a C function, add
// its [DllImport] line below (structs beside the others, constants in Native's constant list,
// a SafeHandle for a new handle type); the drift test (tests/DriftTest.cs) checks every
// declaration against the C compiler's layouts and libmanikin.so's exports. See docs/bindings.md.
//
// Conventions: size_t is UIntPtr, strings passed in are NUL-terminated UTF-8 byte arrays
// (Utf8.Z), strings returned are IntPtr (Utf8.Read), handles are SafeHandles (free functions
// take IntPtr), caller buffers are managed arrays (pinned, never copied element by element).
using System;
using System.Runtime.InteropServices;

namespace Manikin.Interop {
  internal static class Native {
    internal const string Lib = "manikin";

    internal const uint MNK_BODY_ITEM_INFO_VERSION = 1;
    internal const uint MNK_BODY_LANDMARK_INFO_VERSION = 1;
    internal const int MNK_EBUFS = -4;
    internal const int MNK_ECANCELLED = -16;
    internal const int MNK_ECORRUPT = -14;
    internal const int MNK_EFORMAT = -7;
    internal const int MNK_EINTERNAL = -17;
    internal const int MNK_EINVAL = -2;
    internal const int MNK_EIO = -5;
    internal const int MNK_EMESH = -8;
    internal const int MNK_ENOCONV = -11;
    internal const int MNK_ENOMEM = -3;
    internal const int MNK_ENOTFOUND = -15;
    internal const int MNK_EPARSE = -6;
    internal const int MNK_ERANGE = -12;
    internal const int MNK_ERROR = -1;
    internal const int MNK_ESOLVER = -10;
    internal const int MNK_ETOPOLOGY = -9;
    internal const int MNK_EVAL_GENDERS_BOTH = 0;
    internal const int MNK_EVAL_GENDERS_FEMALE = 1;
    internal const int MNK_EVAL_GENDERS_MALE = 2;
    internal const uint MNK_EVAL_OPTIONS_VERSION = 2;
    internal const uint MNK_EVAL_SCENARIOS_ALL = 15;
    internal const uint MNK_EVAL_SCENARIO_A = 1;
    internal const uint MNK_EVAL_SCENARIO_B = 2;
    internal const uint MNK_EVAL_SCENARIO_C = 4;
    internal const uint MNK_EVAL_SCENARIO_D = 8;
    internal const int MNK_EVERSION = -13;
    internal const uint MNK_IIC_DECODE_OPTIONS_VERSION = 1;
    internal const uint MNK_IIC_DECODE_REPORT_VERSION = 1;
    internal const uint MNK_IIC_HANDLES_VERSION = 1;
    internal const int MNK_ITEM_DEGENERATE_LANDMARK = 6;
    internal const int MNK_ITEM_EMPTY_REGION = 8;
    internal const int MNK_ITEM_INVALID_BODY = 9;
    internal const int MNK_ITEM_LOOP_OPEN = 5;
    internal const int MNK_ITEM_LOOP_OUTSIDE_REGION = 10;
    internal const int MNK_ITEM_POSE_FAILED = 11;
    internal const int MNK_ITEM_NOT_MEASURED = 1;
    internal const int MNK_ITEM_OK = 0;
    internal const int MNK_ITEM_OPEN_MESH = 2;
    internal const int MNK_ITEM_PATH_NOT_FOUND = 7;
    internal const int MNK_ITEM_PLANE_MISSES = 3;
    internal const int MNK_ITEM_SEVERAL_LOOPS = 4;
    internal const uint MNK_MANIFOLD_INFO_VERSION = 1;
    internal const uint MNK_MANIFOLD_OPTIONS_VERSION = 1;
    internal const uint MNK_MESH_REPORT_VERSION = 1;
    internal const uint MNK_MODEL_BUILD_OPTIONS_VERSION = 1;
    internal const uint MNK_MODEL_ITEM_INFO_VERSION = 1;
    internal const uint MNK_MODEL_OPTIONS_VERSION = 1;
    internal const uint MNK_MODEL_SECTION_INFO_VERSION = 1;
    internal const int MNK_OK = 0;
    internal const uint MNK_POPULATION_OPTIONS_VERSION = 2;
    internal const uint MNK_READ_OPTIONS_VERSION = 1;
    internal const uint MNK_RENDER_OPTIONS_VERSION = 1;
    internal const uint MNK_REPARAM_OPTIONS_VERSION = 1;
    internal const uint MNK_REPARAM_REPORT_VERSION = 1;
    internal const uint MNK_SPECTRUM_OPTIONS_VERSION = 1;
    internal const int MNK_SPLIT_ALL = 0;
    internal const int MNK_SPLIT_TEST = 2;
    internal const int MNK_SPLIT_TRAIN = 1;
    internal const uint MNK_SYNTH_REQUEST_VERSION = 1;
    internal const uint MNK_TAPE_OPTIONS_VERSION = 2;
    internal const uint MNK_WRITE_OPTIONS_VERSION = 1;
    internal const uint MNK_ADJUSTER_OPTIONS_VERSION = 1;
    internal const uint MNK_ADJUST_REQUEST_VERSION = 1;
    internal const uint MNK_ADJUST_SUMMARY_VERSION = 1;
    internal const uint MNK_ADJUST_ITEM_REPORT_VERSION = 1;
    internal const int MNK_TAPE_TABLE_THESIS = 0;
    internal const int MNK_TAPE_TABLE_PROTOCOL = 1;
    internal const uint MNK_ITEM_PROTOCOL_VERSION = 1;
    internal const int MNK_SCAN_UNITS_AUTO = 0;
    internal const int MNK_SCAN_UNITS_MM = 1;
    internal const int MNK_SCAN_UNITS_M = 2;
    internal const uint MNK_SCAN_FITTER_OPTIONS_VERSION = 1;
    internal const int MNK_SCAN_FRAME_BODY = 0;
    internal const int MNK_SCAN_FRAME_SCAN = 1;
    internal const uint MNK_SCAN_FIT_SUMMARY_VERSION = 1;
    internal const int MNK_TETRA_MIN_QUALITY = 1;
    internal const int MNK_TETRA_DEFAULT_QUALITY = 2;
    internal const uint MNK_TETRA_OPTIONS_VERSION = 1;
    internal const uint MNK_BOUNDARY_OPTIONS_VERSION = 1;
    internal const uint MNK_SAMPLE_OPTIONS_VERSION = 1;
    internal const uint MNK_POSE_OPTIONS_VERSION = 2;
    internal const uint MNK_GLTF_OPTIONS_VERSION = 1;
    internal const uint MNK_SEAT_REPORT_VERSION = 1;

    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern IntPtr mnk_error_last();
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_error_clear();
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern IntPtr mnk_strerror(int code);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_read_options_init(ref mnk_read_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_write_options_init(ref mnk_write_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_new(out MeshHandle @out, double[] vertices, UIntPtr n_vertices, int[] faces, UIntPtr n_faces);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_read(out MeshHandle @out, byte[] path, ref mnk_read_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_write(MeshHandle mesh, byte[] path, ref mnk_write_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_copy(out MeshHandle @out, MeshHandle mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_mesh_free(IntPtr mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_mesh_vertex_count(MeshHandle mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_mesh_face_count(MeshHandle mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_vertices(MeshHandle mesh, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_faces(MeshHandle mesh, [Out] int[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_face_labels(MeshHandle mesh, [Out] int[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_mesh_label_count(MeshHandle mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_label_name(MeshHandle mesh, UIntPtr index, byte[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_report_init(ref mnk_mesh_report report, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_validate(MeshHandle mesh, ref mnk_mesh_report report);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_template_load(out TemplateHandle @out, byte[] shared_dir);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_template_free(IntPtr tmpl);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_template_mesh(out MeshHandle @out, TemplateHandle tmpl, int up_axis);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_template_landmark_count(TemplateHandle tmpl);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_template_landmark(TemplateHandle tmpl, UIntPtr index, out mnk_landmark_info @out);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tape_options_init(ref mnk_tape_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tape_new(out TapeHandle @out, TemplateHandle tmpl, ref mnk_tape_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_tape_free(IntPtr tape);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_tape_item_count(TapeHandle tape);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tape_item_info(TapeHandle tape, UIntPtr index, out mnk_item_info @out);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tape_find_item(TapeHandle tape, byte[] id, out UIntPtr out_index);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern IntPtr mnk_item_status_string(int status);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tape_measure(TapeHandle tape, MeshHandle body, UIntPtr[] items, UIntPtr n_items, [Out] mnk_item_value[] @out);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tape_landmark_positions(TapeHandle tape, MeshHandle body, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_render_options_init(ref mnk_render_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_render_png(MeshHandle mesh, byte[] path, ref mnk_render_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_options_init(ref mnk_model_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_open(out ModelHandle @out, byte[] path, ref mnk_model_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_model_free(IntPtr model);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_format_version(ModelHandle model, out uint major, out uint minor);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_model_format_supported(out uint major, out uint minor);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_verify(ModelHandle model);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_model_section_count(ModelHandle model);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_section_name(ModelHandle model, UIntPtr index, byte[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_section_info_init(ref mnk_model_section_info info, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern IntPtr mnk_model_type_name(uint type);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_section_describe(ModelHandle model, UIntPtr index, ref mnk_model_section_info info);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_model_provenance_count(ModelHandle model);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_provenance_key(ModelHandle model, UIntPtr index, byte[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_provenance_value(ModelHandle model, byte[] key, byte[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_has_shape(ModelHandle model);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_model_item_count(ModelHandle model);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_item_id(ModelHandle model, UIntPtr index, byte[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_item_info_init(ref mnk_model_item_info info, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_item_describe(ModelHandle model, UIntPtr index, ref mnk_model_item_info info);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_item_range(ModelHandle model, int gender, byte[] id, out double min, out double max);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_sample_count(ModelHandle model, int gender, out UIntPtr @out);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_build_options_init(ref mnk_model_build_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_build(byte[] population_path, byte[] shared_dir, byte[] output_path, ref mnk_model_build_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_manifold_options_init(ref mnk_manifold_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_manifold_learn(out ManifoldHandle @out, double[] samples, UIntPtr n_samples, UIntPtr dimension, ref mnk_manifold_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_manifold_free(IntPtr manifold);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_manifold_info_init(ref mnk_manifold_info info, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_manifold_get_info(ManifoldHandle manifold, ref mnk_manifold_info info);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_manifold_explained_variance(ManifoldHandle manifold, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_manifold_parameters(ManifoldHandle manifold, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_manifold_neighbors(ManifoldHandle manifold, [Out] int[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_manifold_reconstruct(ManifoldHandle manifold, double[] parameter, UIntPtr m, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_manifold_weights(ManifoldHandle manifold, double[] parameter, UIntPtr m, [Out] int[] indices, [Out] double[] weights, UIntPtr capacity, out UIntPtr needed, out int local_space);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_manifold_project(ManifoldHandle manifold, double[] descriptor, UIntPtr n, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_reparam_options_init(ref mnk_reparam_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_reparam_fit(out ReparamHandle @out, ManifoldHandle manifold, double[] body_sizes, UIntPtr n_samples, UIntPtr n_items, ref mnk_reparam_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_reparam_fit_local(out ReparamHandle @out, double[] body_sizes, UIntPtr n_samples, UIntPtr n_items, double[] parameters, UIntPtr m, int[] local_spaces, UIntPtr k, ref mnk_reparam_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_reparam_free(IntPtr reparam);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_reparam_evaluate(ReparamHandle reparam, double[] body_sizes, UIntPtr n_items, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed, out int local_space);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_reparam_report_init(ref mnk_reparam_report report, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_reparam_get_report(ReparamHandle reparam, ref mnk_reparam_report report);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_reparam_sweep(ReparamHandle reparam, [Out] mnk_reparam_sweep_row[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_reparam_write_sweep_csv(ReparamHandle reparam, byte[] path);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_topology_new(out IicTopologyHandle @out, MeshHandle mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_iic_topology_free(IntPtr topology);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_iic_topology_vertex_count(IicTopologyHandle topology);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_iic_topology_face_count(IicTopologyHandle topology);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_iic_topology_edge_count(IicTopologyHandle topology);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_topology_edges(IicTopologyHandle topology, [Out] int[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_topology_edge_faces(IicTopologyHandle topology, [Out] int[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_face_frame([Out] double[] @out, IicTopologyHandle topology, double[] vertices, UIntPtr n_vertices, int face);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_encode(out IicCoordsHandle @out, IicTopologyHandle topology, double[] vertices, UIntPtr n_vertices, int storage);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_coords_new(out IicCoordsHandle @out, IicTopologyHandle topology, double[] values, UIntPtr n_edges, int storage);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_iic_coords_free(IntPtr coords);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_iic_coords_edge_count(IicCoordsHandle coords);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_coords_storage(IicCoordsHandle coords);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_coords_values(IicCoordsHandle coords, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_blend(out IicCoordsHandle @out, IntPtr[] sets, double[] weights, UIntPtr n, int storage);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_decode_options_init(ref mnk_iic_decode_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_handles_init(ref mnk_iic_handles handles, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_decode_report_init(ref mnk_iic_decode_report report, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_decoder_new(out IicDecoderHandle @out, IicTopologyHandle topology);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_iic_decoder_free(IntPtr decoder);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_iic_decode(IicDecoderHandle decoder, IicCoordsHandle coords, ref mnk_iic_decode_options opts, ref mnk_iic_handles handles, [Out] double[] vertices, UIntPtr capacity, out UIntPtr needed, ref mnk_iic_decode_report report);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_population_options_init(ref mnk_population_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern double mnk_population_default_density(int male);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_population_build(out mnk_population_summary @out, byte[] shared_dir, byte[] output_path, ref mnk_population_options options);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_population_report(byte[] population_path, byte[] csv_path, byte[] markdown_path);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_eval_options_init(ref mnk_eval_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_eval_run(out mnk_eval_summary @out, ref mnk_eval_options options);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_spectrum_options_init(ref mnk_spectrum_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_spectrum(MeshHandle mesh, ref mnk_spectrum_options opts, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_synth_new(out SynthHandle @out, ModelHandle model);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_synth_free(IntPtr synth);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_synth_request_init(ref mnk_synth_request req, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_synth_generate(out BodyHandle @out, SynthHandle synth, ref mnk_synth_request req);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_body_free(IntPtr body);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_body_gender(BodyHandle body);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_body_mesh(out MeshHandle @out, BodyHandle body);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_body_item_count(BodyHandle body);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_body_item_info_init(ref mnk_body_item_info info, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_body_item(BodyHandle body, UIntPtr index, ref mnk_body_item_info info);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_body_landmark_count(BodyHandle body);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_body_landmark_info_init(ref mnk_body_landmark_info info, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_body_landmark(BodyHandle body, UIntPtr index, ref mnk_body_landmark_info info);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern IntPtr mnk_version();
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_version_number();
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern IntPtr mnk_build_info();
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_mesh_warning_count(MeshHandle mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_mesh_warning(MeshHandle mesh, UIntPtr index, byte[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tape_item_protocol(TapeHandle tape, UIntPtr index, ref mnk_item_protocol @out);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_population_from_scans(out mnk_population_summary @out, byte[] shared_dir, byte[] scans_dir, byte[] people_csv, byte[] output_path, ref mnk_population_options options);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_table_read(out TableHandle @out, byte[] path);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_table_parse(out TableHandle @out, byte[] bytes, UIntPtr size, byte[] name);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_table_free(IntPtr table);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_table_record_count(TableHandle table);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_table_field_count(TableHandle table, UIntPtr record);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern IntPtr mnk_table_field(TableHandle table, UIntPtr record, UIntPtr field);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern ulong mnk_table_line(TableHandle table, UIntPtr record);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern ulong mnk_table_column(TableHandle table, UIntPtr record, UIntPtr field);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tetra_options_init(ref mnk_tetra_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tetrahedralize(out TetmeshHandle @out, MeshHandle surface, ref mnk_tetra_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_tetmesh_free(IntPtr mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_tetmesh_vertex_count(TetmeshHandle mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_tetmesh_tet_count(TetmeshHandle mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_tetmesh_boundary_face_count(TetmeshHandle mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tetmesh_vertices(TetmeshHandle mesh, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tetmesh_tets(TetmeshHandle mesh, [Out] int[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tetmesh_boundary_faces(TetmeshHandle mesh, [Out] int[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern double mnk_tetmesh_volume(TetmeshHandle mesh);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_tetmesh_write(TetmeshHandle mesh, byte[] path);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_adjuster_options_init(ref mnk_adjuster_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_adjuster_new(out AdjusterHandle @out, TemplateHandle tmpl, TapeHandle tape, ref mnk_adjuster_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_adjuster_free(IntPtr adjuster);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_adjust_request_init(ref mnk_adjust_request req, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_adjust_mesh(out AdjustmentHandle @out, AdjusterHandle adjuster, MeshHandle body, ref mnk_adjust_request req);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_adjustment_free(IntPtr adjustment);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_adjustment_reached(AdjustmentHandle adjustment);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_adjustment_mesh(out MeshHandle @out, AdjustmentHandle adjustment);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_adjust_summary_init(ref mnk_adjust_summary summary, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_adjustment_summary(AdjustmentHandle adjustment, ref mnk_adjust_summary @out);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern IntPtr mnk_adjustment_problem(AdjustmentHandle adjustment, UIntPtr index);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_adjustment_item_count(AdjustmentHandle adjustment);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_adjust_item_report_init(ref mnk_adjust_item_report report, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_adjustment_item(AdjustmentHandle adjustment, UIntPtr index, ref mnk_adjust_item_report @out);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_scan_fitter_options_init(ref mnk_scan_fitter_options opts, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_scan_fitter_new(out ScanFitterHandle @out, byte[] shared_dir, ref mnk_scan_fitter_options opts);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_scan_fitter_free(IntPtr fitter);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_scan_landmarks_read(ScanFitterHandle fitter, byte[] path, [Out] mnk_scan_landmark[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_scan_fitter_fit(ScanFitterHandle fitter, MeshHandle scan, mnk_scan_landmark[] landmarks, UIntPtr n_landmarks, out ScanFitHandle @out);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_scan_fit_free(IntPtr fit);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_scan_fit_body(ScanFitHandle fit, int frame, out MeshHandle @out);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_scan_fit_summary_init(ref mnk_scan_fit_summary summary, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_scan_fit_get_summary(ScanFitHandle fit, ref mnk_scan_fit_summary summary);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_scan_fit_distances(ScanFitHandle fit, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_scan_fit_support(ScanFitHandle fit, [Out] byte[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_poser_new(out PoserHandle @out, byte[] shared_dir);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_poser_free(IntPtr poser);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_poser_posture_count(PoserHandle poser);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern IntPtr mnk_poser_posture_name(PoserHandle poser, UIntPtr index);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_poser_bone_count(PoserHandle poser);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern UIntPtr mnk_poser_joint_count(PoserHandle poser);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_poser_bone(PoserHandle poser, UIntPtr index, out mnk_bone_info @out);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern IntPtr mnk_poser_joint_name(PoserHandle poser, UIntPtr index);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_pose_options_init(ref mnk_pose_options opts  /* or [Out] mnk_pose_options[] for an array */, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_body_pose(out PosedBodyHandle @out, PoserHandle poser, MeshHandle body, ref mnk_pose_options opts  /* or [Out] mnk_pose_options[] for an array */);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern void mnk_posed_body_free(IntPtr posed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_posed_body_mesh(out MeshHandle @out, PosedBodyHandle posed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_posed_body_joints(PosedBodyHandle posed, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_posed_body_rest_joints(PosedBodyHandle posed, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_posed_body_vertex_transforms(PosedBodyHandle posed, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_posed_body_landmarks(PosedBodyHandle posed, TemplateHandle tmpl, [Out] double[] buffer, UIntPtr capacity, out UIntPtr needed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern double mnk_posed_body_seat_height(PosedBodyHandle posed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_model_size_gaussian(ModelHandle model, int gender, [Out] double[] mean, UIntPtr mean_capacity, [Out] double[] covariance, UIntPtr covariance_capacity, [Out] UIntPtr[] p);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_percentile_value(ModelHandle model, int gender, byte[] id, double percent, [Out] double[] value);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_boundary_options_init(ref mnk_boundary_options opts  /* or [Out] mnk_boundary_options[] for an array */, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_boundary_family(ModelHandle model, ref mnk_boundary_options opts  /* or [Out] mnk_boundary_options[] for an array */, [Out] double[] points, UIntPtr capacity, out UIntPtr needed, [Out] double[] radius);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_sample_options_init(ref mnk_sample_options opts  /* or [Out] mnk_sample_options[] for an array */, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_sample_sizes(ModelHandle model, ref mnk_sample_options opts  /* or [Out] mnk_sample_options[] for an array */, [Out] double[] sizes, UIntPtr capacity, out UIntPtr needed, [Out] UIntPtr[] rejected);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_seat_report_init(ref mnk_seat_report report  /* or [Out] mnk_seat_report[] for an array */, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_posed_body_seat_report(PosedBodyHandle posed, TemplateHandle tmpl, out mnk_seat_report @out);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_gltf_options_init(ref mnk_gltf_options opts  /* or [Out] mnk_gltf_options[] for an array */, uint version);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]
    internal static extern int mnk_gltf_write(MeshHandle mesh, byte[] path, ref mnk_gltf_options opts  /* or [Out] mnk_gltf_options[] for an array */);
  }

  [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
  internal delegate int mnk_progress_cb(IntPtr stage, ulong done, ulong total, IntPtr payload);

  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_error {
    public int code;
    public IntPtr message;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_read_options {
    public uint version;
    public int format;
    public IntPtr group;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_write_options {
    public uint version;
    public int format;
    public int encoding;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_mesh_report {
    public uint version;
    public ulong vertex_count;
    public ulong face_count;
    public ulong edge_count;
    public ulong boundary_edge_count;
    public ulong boundary_loop_count;
    public ulong nonmanifold_edge_count;
    public ulong nonmanifold_vertex_count;
    public ulong inconsistent_edge_count;
    public ulong degenerate_face_count;
    public ulong nonfinite_vertex_count;
    public ulong isolated_vertex_count;
    public ulong component_count;
    public long euler_characteristic;
    public long genus;
    public int is_manifold;
    public int is_oriented;
    public int is_watertight;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] bbox_min;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] bbox_max;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_landmark_info {
    public IntPtr id;
    public IntPtr rule;
    public int face;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] bary;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] position;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_tape_options {
    public uint version;
    public double density_kg_per_l;
    public uint table;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_item_info {
    public IntPtr id;
    public IntPtr name;
    public IntPtr unit;
    public IntPtr ansur_column;
    public IntPtr iso_class;
    public double iso_limit_mm;
    public IntPtr how;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_item_value {
    public double value;
    public int status;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 200)] public byte[] message;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_render_options {
    public uint version;
    public int view;
    public int height;
    public IntPtr points;
    public UIntPtr n_points;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_model_options {
    public uint version;
    public int verify;
    public int load;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_model_section_info {
    public uint version;
    public uint type;
    public uint rank;
    public uint flags;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 4)] public ulong[] dims;
    public ulong offset;
    public ulong size;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_model_item_info {
    public uint version;
    public IntPtr id;
    public IntPtr name;
    public IntPtr unit;
    public double iso_limit_mm;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_model_build_options {
    public uint version;
    public uint spectrum_k;
    public uint neighbors;
    public uint dimension;
    public uint max_samples_per_gender;
    public uint threads;
    public IntPtr progress;
    public IntPtr payload;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_manifold_options {
    public uint version;
    public int neighbors;
    public int dimension;
    public double explained_variance;
    public int centering;
    public int precompute;
    public int eigensolver;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_manifold_info {
    public uint version;
    public ulong sample_count;
    public ulong descriptor_dimension;
    public uint neighbors;
    public uint dimension;
    public uint estimated_dimension;
    public double explained_variance;
    public double explained_at_dimension;
    public double smallest_eigenvalue;
    public double largest_eigenvalue;
    public int eigensolver;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_reparam_options {
    public uint version;
    public int kernel;
    public double sigma;
    public double sigma_min;
    public double sigma_max;
    public int per_decade;
    public double condition_limit;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_reparam_report {
    public uint version;
    public int kernel;
    public double sigma;
    public double mean_loocv;
    public double max_condition;
    public double condition_limit;
    public ulong sweep_rows;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_reparam_sweep_row {
    public int kernel;
    public uint ill_conditioned;
    public uint spaces;
    public uint chosen;
    public double sigma;
    public double mean_loocv;
    public double median_loocv;
    public double median_condition;
    public double max_condition;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_iic_decode_options {
    public uint version;
    public int orthonormalization;
    public int frame_solver;
    public double cg_tolerance;
    public int cg_max_iterations;
    public int gauge_steps;
    public int direct_fallback;
    public int refine_max_iterations;
    public double refine_epsilon;
    public double refine_weight;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_iic_frame_handle {
    public int face;
    public int hard;
    public double weight;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 9)] public double[] frame;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_iic_position_handle {
    public int vertex;
    public int hard;
    public double weight;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] position;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_iic_handles {
    public uint version;
    public IntPtr frames;
    public UIntPtr n_frames;
    public IntPtr positions;
    public UIntPtr n_positions;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_iic_decode_report {
    public uint version;
    public int cg_iterations;
    public int gauge_steps;
    public double cg_relative_residual;
    public int used_direct;
    public int refine_iterations;
    public double length_error;
    public UIntPtr flat_triangles;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_population_options {
    public uint version;
    public int split;
    public uint limit;
    public uint threads;
    public int resume;
    public double density_kg_per_litre;
    public IntPtr progress;
    public IntPtr payload;
    public int adjust;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_population_summary {
    public ulong total;
    public ulong skipped;
    public ulong fitted;
    public double seconds;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_eval_options {
    public uint version;
    public IntPtr ansur_dir;
    public IntPtr shared_dir;
    public IntPtr population_path;
    public IntPtr out_dir;
    public uint subjects;
    public int genders;
    public ulong seed;
    public uint scenarios;
    public uint pca_rank;
    public uint pca_max_bodies;
    public IntPtr progress;
    public IntPtr payload;
    public IntPtr model_path;
    public int synth_ablations;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_eval_summary {
    public uint subjects;
    public uint methods;
    public ulong rows;
    public double seconds;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_spectrum_options {
    public uint version;
    public int kind;
    public uint k;
    public int raw;
    public uint slice_size;
    public double tol;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_synth_item {
    public IntPtr id;
    public double value;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_synth_request {
    public uint version;
    public int gender;
    public IntPtr items;
    public UIntPtr item_count;
    public int completion;
    public double extrapolation;
    public int refine_iterations;
    public double refine_tolerance;
    public int blend;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_body_item_info {
    public uint version;
    public IntPtr id;
    public IntPtr unit;
    public int requested;
    public double requested_value;
    public double target;
    public double achieved;
    public int status;
    public IntPtr message;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_body_landmark_info {
    public uint version;
    public IntPtr id;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] position;
  }

  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_item_protocol {
    public uint version;
    public IntPtr posture;
    public IntPtr instrument;
    public IntPtr aliases;
    public IntPtr grade;
    public double ansur_scale;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_tetra_options {
    public uint version;
    public double quality;
    public double max_volume;
    public int keep_surface;
    public double timeout_seconds;
    public IntPtr program;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_adjuster_options {
    public uint version;
    public int eigenfunctions;
    public int symmetric;
    public int energy_order;
    public double max_energy;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_adjust_item {
    public IntPtr id;
    public int mode;
    public double value;
    public double weight;
    public double tolerance;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_adjust_request {
    public uint version;
    public IntPtr items;
    public UIntPtr item_count;
    public int unnamed;
    public double tolerance_fraction;
    public int max_iterations;
    public int check_intersections;
    public int allow_partial;
    public double keep_tolerance_fraction;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_adjust_summary {
    public uint version;
    public int reached;
    public int iterations;
    public double energy;
    public int energy_bounded;
    public double max_displacement_mm;
    public double rms_displacement_mm;
    public int intersections_introduced;
    public UIntPtr problem_count;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_adjust_item_report {
    public uint version;
    public IntPtr id;
    public int mode;
    public double target;
    public double before;
    public double after;
    public double tolerance;
    public double weight;
    public int reached;
    public IntPtr note;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_scan_fitter_options {
    public uint version;
    public int units;
    public int shape_prior;
    public uint prior_components;
    public int rough_registration;
    public IntPtr tetgen_program;
    public double max_median_mm;
    public double max_unsupported;
    public uint threads;
    public IntPtr progress;
    public IntPtr payload;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_scan_landmark {
    public UIntPtr landmark;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] position;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_scan_fit_summary {
    public uint version;
    public int ok;
    public int units;
    public int units_detected;
    public double mean_distance_mm;
    public double median_distance_mm;
    public double p95_distance_mm;
    public double unsupported_share;
    public double alignment_distance_mm;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 16)] public double[] scan_to_body;
    public double seconds;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 240)] public byte[] failure;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_bone_info {
    public IntPtr name;
    public int parent;
    public int head;
    public int tail;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_joint_rotation {
    public IntPtr bone;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] degrees;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_pose_options {
    public uint version;
    public IntPtr posture;
    public IntPtr rotations;
    public UIntPtr n_rotations;
    public int skinning;
    public int keep_floor;
    public IntPtr seat;
    public IntPtr h_point;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_boundary_options {
    public uint version;
    public int gender;
    public IntPtr items;
    public UIntPtr item_count;
    public double accommodation;
    public int diagonals;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_marginal_target {
    public IntPtr id;
    public double mean;
    public double sd;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_sample_options {
    public uint version;
    public int gender;
    public UIntPtr count;
    public ulong seed;
    public IntPtr given;
    public UIntPtr given_count;
    public IntPtr targets;
    public UIntPtr target_count;
    public int within_range;
    public double extrapolation;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_seat_angles {
    public double thigh;
    public double knee;
    public double trunk;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_seat_report {
    public uint version;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] h_point;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] eye_point;
    public double seat_height;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 2)] public double[] thigh_angle;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 2)] public double[] knee_angle;
    public double trunk_angle;
  }
  [StructLayout(LayoutKind.Sequential)]
  internal struct mnk_gltf_options {
    public uint version;
    public IntPtr name;
    public IntPtr poser;
    public IntPtr posed;
    public IntPtr tmpl;
    public IntPtr body;
    public IntPtr extras_json;
  }
  internal sealed class BodyHandle : SafeHandle {
    internal BodyHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_body_free(handle); return true; }
  }
  internal sealed class IicCoordsHandle : SafeHandle {
    internal IicCoordsHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_iic_coords_free(handle); return true; }
  }
  internal sealed class IicDecoderHandle : SafeHandle {
    internal IicDecoderHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_iic_decoder_free(handle); return true; }
  }
  internal sealed class IicTopologyHandle : SafeHandle {
    internal IicTopologyHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_iic_topology_free(handle); return true; }
  }
  internal sealed class ManifoldHandle : SafeHandle {
    internal ManifoldHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_manifold_free(handle); return true; }
  }
  internal sealed class MeshHandle : SafeHandle {
    internal MeshHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_mesh_free(handle); return true; }
  }
  internal sealed class ModelHandle : SafeHandle {
    internal ModelHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_model_free(handle); return true; }
  }
  internal sealed class ReparamHandle : SafeHandle {
    internal ReparamHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_reparam_free(handle); return true; }
  }
  internal sealed class SynthHandle : SafeHandle {
    internal SynthHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_synth_free(handle); return true; }
  }
  internal sealed class TapeHandle : SafeHandle {
    internal TapeHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_tape_free(handle); return true; }
  }
  internal sealed class TemplateHandle : SafeHandle {
    internal TemplateHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_template_free(handle); return true; }
  }
  internal sealed class AdjusterHandle : SafeHandle {
    internal AdjusterHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_adjuster_free(handle); return true; }
  }
  internal sealed class AdjustmentHandle : SafeHandle {
    internal AdjustmentHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_adjustment_free(handle); return true; }
  }
  internal sealed class ScanFitHandle : SafeHandle {
    internal ScanFitHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_scan_fit_free(handle); return true; }
  }
  internal sealed class ScanFitterHandle : SafeHandle {
    internal ScanFitterHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_scan_fitter_free(handle); return true; }
  }
  internal sealed class TableHandle : SafeHandle {
    internal TableHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_table_free(handle); return true; }
  }
  internal sealed class TetmeshHandle : SafeHandle {
    internal TetmeshHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_tetmesh_free(handle); return true; }
  }
  internal sealed class PosedBodyHandle : SafeHandle {
    internal PosedBodyHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_posed_body_free(handle); return true; }
  }
  internal sealed class PoserHandle : SafeHandle {
    internal PoserHandle() : base(IntPtr.Zero, true) {}
    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }
    protected override bool ReleaseHandle() { Native.mnk_poser_free(handle); return true; }
  }
}
