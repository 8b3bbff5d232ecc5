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
    internal const uint MNK_POPULATION_OPTIONS_VERSION = 1;
    internal const uint MNK_READ_OPTIONS_VERSION = 1;
    internal const uint MNK_RENDER_OPTIONS_VERSION = 1;
    internal const uint MNK_REPARAM_OPTIONS_VERSION = 1;
    internal const uint MNK_REPARAM_REPORT_VERSION = 1;
    internal const uint MNK_SPECTRUM_OPTIONS_VERSION = 1;
    internal const int MNK_SPLIT_ALL = 0;
    internal const int MNK_SPLIT_TEST = 2;
    internal const int MNK_SPLIT_TRAIN = 1;
    internal const uint MNK_SYNTH_REQUEST_VERSION = 1;
    internal const uint MNK_TAPE_OPTIONS_VERSION = 1;
    internal const uint MNK_WRITE_OPTIONS_VERSION = 1;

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
}
