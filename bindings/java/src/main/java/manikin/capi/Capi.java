package manikin.capi;

import com.sun.jna.Callback;
import com.sun.jna.Library;
import com.sun.jna.Native;
import com.sun.jna.NativeLibrary;
import com.sun.jna.Pointer;
import com.sun.jna.Structure;
import com.sun.jna.ptr.DoubleByReference;
import com.sun.jna.ptr.IntByReference;
import com.sun.jna.ptr.LongByReference;
import com.sun.jna.ptr.PointerByReference;
import java.nio.DoubleBuffer;
import java.nio.IntBuffer;
import java.util.Map;

/**
 * Raw declarations of manikin's C API: every function, struct and integer constant of
 * include/manikin/*.h with the C names and fields, bound by JNA direct mapping.
 *
 * <p>This file is the one place where the Java binding declares the C API. To add a C function,
 * add its {@code native} line below (structs beside the others, constants in the list); the drift
 * test (DriftTest) checks every declaration against the C compiler's layouts and libmanikin.so's
 * exports. See docs/bindings.md.
 *
 * <p>Conventions: size_t, uint64_t and int64_t are {@code long} (64-bit platforms), uint32_t is
 * {@code int}; handles are {@link Pointer}s; strings in are {@code String} (UTF-8), strings out
 * {@code String} or {@link Pointer}; bulk buffers are direct NIO buffers.
 */
public final class Capi {
  private Capi() {}

  static {
    // jna.library.path or the system's library path finds libmanikin.so.
    Native.register(Capi.class,
        NativeLibrary.getInstance("manikin", Map.of(Library.OPTION_STRING_ENCODING, "UTF-8")));
  }

  /** Progress callback: done of total units of stage; return non-zero to cancel. */
  public interface mnk_progress_cb extends Callback {
    int invoke(Pointer stage, long done, long total, Pointer payload);
  }

  /** Base of the C structs: exposes the layout JNA computed, for the drift test. */
  public abstract static class CStruct extends Structure {
    protected CStruct() {}

    public int offsetOf(String field) {
      return fieldOffset(field);
    }

    public java.util.List<String> fields() {
      return getFieldOrder();
    }
  }

  public static final int MNK_BODY_ITEM_INFO_VERSION = 1;
  public static final int MNK_BODY_LANDMARK_INFO_VERSION = 1;
  public static final int MNK_EBUFS = -4;
  public static final int MNK_ECANCELLED = -16;
  public static final int MNK_ECORRUPT = -14;
  public static final int MNK_EFORMAT = -7;
  public static final int MNK_EINTERNAL = -17;
  public static final int MNK_EINVAL = -2;
  public static final int MNK_EIO = -5;
  public static final int MNK_EMESH = -8;
  public static final int MNK_ENOCONV = -11;
  public static final int MNK_ENOMEM = -3;
  public static final int MNK_ENOTFOUND = -15;
  public static final int MNK_EPARSE = -6;
  public static final int MNK_ERANGE = -12;
  public static final int MNK_ERROR = -1;
  public static final int MNK_ESOLVER = -10;
  public static final int MNK_ETOPOLOGY = -9;
  public static final int MNK_EVAL_GENDERS_BOTH = 0;
  public static final int MNK_EVAL_GENDERS_FEMALE = 1;
  public static final int MNK_EVAL_GENDERS_MALE = 2;
  public static final int MNK_EVAL_OPTIONS_VERSION = 2;
  public static final int MNK_EVAL_SCENARIOS_ALL = 15;
  public static final int MNK_EVAL_SCENARIO_A = 1;
  public static final int MNK_EVAL_SCENARIO_B = 2;
  public static final int MNK_EVAL_SCENARIO_C = 4;
  public static final int MNK_EVAL_SCENARIO_D = 8;
  public static final int MNK_EVERSION = -13;
  public static final int MNK_IIC_DECODE_OPTIONS_VERSION = 1;
  public static final int MNK_IIC_DECODE_REPORT_VERSION = 1;
  public static final int MNK_IIC_HANDLES_VERSION = 1;
  public static final int MNK_ITEM_DEGENERATE_LANDMARK = 6;
  public static final int MNK_ITEM_EMPTY_REGION = 8;
  public static final int MNK_ITEM_INVALID_BODY = 9;
  public static final int MNK_ITEM_LOOP_OPEN = 5;
  public static final int MNK_ITEM_LOOP_OUTSIDE_REGION = 10;
  public static final int MNK_ITEM_POSE_FAILED = 11;
  public static final int MNK_ITEM_NOT_MEASURED = 1;
  public static final int MNK_ITEM_OK = 0;
  public static final int MNK_ITEM_OPEN_MESH = 2;
  public static final int MNK_ITEM_PATH_NOT_FOUND = 7;
  public static final int MNK_ITEM_PLANE_MISSES = 3;
  public static final int MNK_ITEM_SEVERAL_LOOPS = 4;
  public static final int MNK_MANIFOLD_INFO_VERSION = 1;
  public static final int MNK_MANIFOLD_OPTIONS_VERSION = 1;
  public static final int MNK_MESH_REPORT_VERSION = 1;
  public static final int MNK_MODEL_BUILD_OPTIONS_VERSION = 1;
  public static final int MNK_MODEL_ITEM_INFO_VERSION = 1;
  public static final int MNK_MODEL_OPTIONS_VERSION = 1;
  public static final int MNK_MODEL_SECTION_INFO_VERSION = 1;
  public static final int MNK_OK = 0;
  public static final int MNK_POPULATION_OPTIONS_VERSION = 2;
  public static final int MNK_READ_OPTIONS_VERSION = 1;
  public static final int MNK_RENDER_OPTIONS_VERSION = 1;
  public static final int MNK_REPARAM_OPTIONS_VERSION = 1;
  public static final int MNK_REPARAM_REPORT_VERSION = 1;
  public static final int MNK_SPECTRUM_OPTIONS_VERSION = 1;
  public static final int MNK_SPLIT_ALL = 0;
  public static final int MNK_SPLIT_TEST = 2;
  public static final int MNK_SPLIT_TRAIN = 1;
  public static final int MNK_SYNTH_REQUEST_VERSION = 1;
  public static final int MNK_TAPE_OPTIONS_VERSION = 2;
  public static final int MNK_WRITE_OPTIONS_VERSION = 1;
  public static final int MNK_ADJUSTER_OPTIONS_VERSION = 1;
  public static final int MNK_ADJUST_REQUEST_VERSION = 1;
  public static final int MNK_ADJUST_SUMMARY_VERSION = 1;
  public static final int MNK_ADJUST_ITEM_REPORT_VERSION = 1;
  public static final int MNK_TAPE_TABLE_THESIS = 0;
  public static final int MNK_TAPE_TABLE_PROTOCOL = 1;
  public static final int MNK_ITEM_PROTOCOL_VERSION = 1;
  public static final int MNK_SCAN_UNITS_AUTO = 0;
  public static final int MNK_SCAN_UNITS_MM = 1;
  public static final int MNK_SCAN_UNITS_M = 2;
  public static final int MNK_SCAN_FITTER_OPTIONS_VERSION = 1;
  public static final int MNK_SCAN_FRAME_BODY = 0;
  public static final int MNK_SCAN_FRAME_SCAN = 1;
  public static final int MNK_SCAN_FIT_SUMMARY_VERSION = 1;
  public static final int MNK_TETRA_MIN_QUALITY = 1;
  public static final int MNK_TETRA_DEFAULT_QUALITY = 2;
  public static final int MNK_TETRA_OPTIONS_VERSION = 1;
  public static final int MNK_BOUNDARY_OPTIONS_VERSION = 1;
  public static final int MNK_SAMPLE_OPTIONS_VERSION = 1;
  public static final int MNK_POSE_OPTIONS_VERSION = 2;
  public static final int MNK_GLTF_OPTIONS_VERSION = 1;
  public static final int MNK_SEAT_REPORT_VERSION = 1;

  @Structure.FieldOrder({"code", "message"})
  public static class mnk_error extends CStruct {
    public int code;
    public Pointer message;
  }
  @Structure.FieldOrder({"version", "format", "group"})
  public static class mnk_read_options extends CStruct {
    public int version;
    public int format;
    public Pointer group;
  }
  @Structure.FieldOrder({"version", "format", "encoding"})
  public static class mnk_write_options extends CStruct {
    public int version;
    public int format;
    public int encoding;
  }
  @Structure.FieldOrder({"version", "vertex_count", "face_count", "edge_count", "boundary_edge_count", "boundary_loop_count", "nonmanifold_edge_count", "nonmanifold_vertex_count", "inconsistent_edge_count", "degenerate_face_count", "nonfinite_vertex_count", "isolated_vertex_count", "component_count", "euler_characteristic", "genus", "is_manifold", "is_oriented", "is_watertight", "bbox_min", "bbox_max"})
  public static class mnk_mesh_report extends CStruct {
    public int version;
    public long vertex_count;
    public long face_count;
    public long edge_count;
    public long boundary_edge_count;
    public long boundary_loop_count;
    public long nonmanifold_edge_count;
    public long nonmanifold_vertex_count;
    public long inconsistent_edge_count;
    public long degenerate_face_count;
    public long nonfinite_vertex_count;
    public long isolated_vertex_count;
    public long component_count;
    public long euler_characteristic;
    public long genus;
    public int is_manifold;
    public int is_oriented;
    public int is_watertight;
    public double[] bbox_min = new double[3];
    public double[] bbox_max = new double[3];
  }
  @Structure.FieldOrder({"id", "rule", "face", "bary", "position"})
  public static class mnk_landmark_info extends CStruct {
    public Pointer id;
    public Pointer rule;
    public int face;
    public double[] bary = new double[3];
    public double[] position = new double[3];
  }
  @Structure.FieldOrder({"version", "density_kg_per_l", "table"})
  public static class mnk_tape_options extends CStruct {
    public int version;
    public double density_kg_per_l;
    public int table;
  }
  @Structure.FieldOrder({"id", "name", "unit", "ansur_column", "iso_class", "iso_limit_mm", "how"})
  public static class mnk_item_info extends CStruct {
    public Pointer id;
    public Pointer name;
    public Pointer unit;
    public Pointer ansur_column;
    public Pointer iso_class;
    public double iso_limit_mm;
    public Pointer how;
  }
  @Structure.FieldOrder({"value", "status", "message"})
  public static class mnk_item_value extends CStruct {
    public double value;
    public int status;
    public byte[] message = new byte[200];
  }
  @Structure.FieldOrder({"version", "view", "height", "points", "n_points"})
  public static class mnk_render_options extends CStruct {
    public int version;
    public int view;
    public int height;
    public Pointer points;
    public long n_points;
  }
  @Structure.FieldOrder({"version", "verify", "load"})
  public static class mnk_model_options extends CStruct {
    public int version;
    public int verify;
    public int load;
  }
  @Structure.FieldOrder({"version", "type", "rank", "flags", "dims", "offset", "size"})
  public static class mnk_model_section_info extends CStruct {
    public int version;
    public int type;
    public int rank;
    public int flags;
    public long[] dims = new long[4];
    public long offset;
    public long size;
  }
  @Structure.FieldOrder({"version", "id", "name", "unit", "iso_limit_mm"})
  public static class mnk_model_item_info extends CStruct {
    public int version;
    public Pointer id;
    public Pointer name;
    public Pointer unit;
    public double iso_limit_mm;
  }
  @Structure.FieldOrder({"version", "spectrum_k", "neighbors", "dimension", "max_samples_per_gender", "threads", "progress", "payload"})
  public static class mnk_model_build_options extends CStruct {
    public int version;
    public int spectrum_k;
    public int neighbors;
    public int dimension;
    public int max_samples_per_gender;
    public int threads;
    public mnk_progress_cb progress;
    public Pointer payload;
  }
  @Structure.FieldOrder({"version", "neighbors", "dimension", "explained_variance", "centering", "precompute", "eigensolver"})
  public static class mnk_manifold_options extends CStruct {
    public int version;
    public int neighbors;
    public int dimension;
    public double explained_variance;
    public int centering;
    public int precompute;
    public int eigensolver;
  }
  @Structure.FieldOrder({"version", "sample_count", "descriptor_dimension", "neighbors", "dimension", "estimated_dimension", "explained_variance", "explained_at_dimension", "smallest_eigenvalue", "largest_eigenvalue", "eigensolver"})
  public static class mnk_manifold_info extends CStruct {
    public int version;
    public long sample_count;
    public long descriptor_dimension;
    public int neighbors;
    public int dimension;
    public int estimated_dimension;
    public double explained_variance;
    public double explained_at_dimension;
    public double smallest_eigenvalue;
    public double largest_eigenvalue;
    public int eigensolver;
  }
  @Structure.FieldOrder({"version", "kernel", "sigma", "sigma_min", "sigma_max", "per_decade", "condition_limit"})
  public static class mnk_reparam_options extends CStruct {
    public int version;
    public int kernel;
    public double sigma;
    public double sigma_min;
    public double sigma_max;
    public int per_decade;
    public double condition_limit;
  }
  @Structure.FieldOrder({"version", "kernel", "sigma", "mean_loocv", "max_condition", "condition_limit", "sweep_rows"})
  public static class mnk_reparam_report extends CStruct {
    public int version;
    public int kernel;
    public double sigma;
    public double mean_loocv;
    public double max_condition;
    public double condition_limit;
    public long sweep_rows;
  }
  @Structure.FieldOrder({"kernel", "ill_conditioned", "spaces", "chosen", "sigma", "mean_loocv", "median_loocv", "median_condition", "max_condition"})
  public static class mnk_reparam_sweep_row extends CStruct {
    public int kernel;
    public int ill_conditioned;
    public int spaces;
    public int chosen;
    public double sigma;
    public double mean_loocv;
    public double median_loocv;
    public double median_condition;
    public double max_condition;
  }
  @Structure.FieldOrder({"version", "orthonormalization", "frame_solver", "cg_tolerance", "cg_max_iterations", "gauge_steps", "direct_fallback", "refine_max_iterations", "refine_epsilon", "refine_weight"})
  public static class mnk_iic_decode_options extends CStruct {
    public int version;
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
  @Structure.FieldOrder({"face", "hard", "weight", "frame"})
  public static class mnk_iic_frame_handle extends CStruct {
    public int face;
    public int hard;
    public double weight;
    public double[] frame = new double[9];
  }
  @Structure.FieldOrder({"vertex", "hard", "weight", "position"})
  public static class mnk_iic_position_handle extends CStruct {
    public int vertex;
    public int hard;
    public double weight;
    public double[] position = new double[3];
  }
  @Structure.FieldOrder({"version", "frames", "n_frames", "positions", "n_positions"})
  public static class mnk_iic_handles extends CStruct {
    public int version;
    public Pointer frames;
    public long n_frames;
    public Pointer positions;
    public long n_positions;
  }
  @Structure.FieldOrder({"version", "cg_iterations", "gauge_steps", "cg_relative_residual", "used_direct", "refine_iterations", "length_error", "flat_triangles"})
  public static class mnk_iic_decode_report extends CStruct {
    public int version;
    public int cg_iterations;
    public int gauge_steps;
    public double cg_relative_residual;
    public int used_direct;
    public int refine_iterations;
    public double length_error;
    public long flat_triangles;
  }
  @Structure.FieldOrder({"version", "split", "limit", "threads", "resume", "density_kg_per_litre", "progress", "payload", "adjust"})
  public static class mnk_population_options extends CStruct {
    public int version;
    public int split;
    public int limit;
    public int threads;
    public int resume;
    public double density_kg_per_litre;
    public mnk_progress_cb progress;
    public Pointer payload;
    public int adjust;
  }
  @Structure.FieldOrder({"total", "skipped", "fitted", "seconds"})
  public static class mnk_population_summary extends CStruct {
    public long total;
    public long skipped;
    public long fitted;
    public double seconds;
  }
  @Structure.FieldOrder({"version", "ansur_dir", "shared_dir", "population_path", "out_dir", "subjects", "genders", "seed", "scenarios", "pca_rank", "pca_max_bodies", "progress", "payload", "model_path", "synth_ablations"})
  public static class mnk_eval_options extends CStruct {
    public int version;
    public Pointer ansur_dir;
    public Pointer shared_dir;
    public Pointer population_path;
    public Pointer out_dir;
    public int subjects;
    public int genders;
    public long seed;
    public int scenarios;
    public int pca_rank;
    public int pca_max_bodies;
    public mnk_progress_cb progress;
    public Pointer payload;
    public Pointer model_path;
    public int synth_ablations;
  }
  @Structure.FieldOrder({"subjects", "methods", "rows", "seconds"})
  public static class mnk_eval_summary extends CStruct {
    public int subjects;
    public int methods;
    public long rows;
    public double seconds;
  }
  @Structure.FieldOrder({"version", "kind", "k", "raw", "slice_size", "tol"})
  public static class mnk_spectrum_options extends CStruct {
    public int version;
    public int kind;
    public int k;
    public int raw;
    public int slice_size;
    public double tol;
  }
  @Structure.FieldOrder({"id", "value"})
  public static class mnk_synth_item extends CStruct {
    public Pointer id;
    public double value;
  }
  @Structure.FieldOrder({"version", "gender", "items", "item_count", "completion", "extrapolation", "refine_iterations", "refine_tolerance", "blend"})
  public static class mnk_synth_request extends CStruct {
    public int version;
    public int gender;
    public Pointer items;
    public long item_count;
    public int completion;
    public double extrapolation;
    public int refine_iterations;
    public double refine_tolerance;
    public int blend;
  }
  @Structure.FieldOrder({"version", "id", "unit", "requested", "requested_value", "target", "achieved", "status", "message"})
  public static class mnk_body_item_info extends CStruct {
    public int version;
    public Pointer id;
    public Pointer unit;
    public int requested;
    public double requested_value;
    public double target;
    public double achieved;
    public int status;
    public Pointer message;
  }
  @Structure.FieldOrder({"version", "id", "position"})
  public static class mnk_body_landmark_info extends CStruct {
    public int version;
    public Pointer id;
    public double[] position = new double[3];
  }
  @Structure.FieldOrder({"version", "posture", "instrument", "aliases", "grade", "ansur_scale"})
  public static class mnk_item_protocol extends CStruct {
    public int version;
    public Pointer posture;
    public Pointer instrument;
    public Pointer aliases;
    public Pointer grade;
    public double ansur_scale;
  }
  @Structure.FieldOrder({"version", "quality", "max_volume", "keep_surface", "timeout_seconds", "program"})
  public static class mnk_tetra_options extends CStruct {
    public int version;
    public double quality;
    public double max_volume;
    public int keep_surface;
    public double timeout_seconds;
    public Pointer program;
  }
  @Structure.FieldOrder({"version", "eigenfunctions", "symmetric", "energy_order", "max_energy"})
  public static class mnk_adjuster_options extends CStruct {
    public int version;
    public int eigenfunctions;
    public int symmetric;
    public int energy_order;
    public double max_energy;
  }
  @Structure.FieldOrder({"id", "mode", "value", "weight", "tolerance"})
  public static class mnk_adjust_item extends CStruct {
    public Pointer id;
    public int mode;
    public double value;
    public double weight;
    public double tolerance;
  }
  @Structure.FieldOrder({"version", "items", "item_count", "unnamed", "tolerance_fraction", "max_iterations", "check_intersections", "allow_partial", "keep_tolerance_fraction"})
  public static class mnk_adjust_request extends CStruct {
    public int version;
    public Pointer items;
    public long item_count;
    public int unnamed;
    public double tolerance_fraction;
    public int max_iterations;
    public int check_intersections;
    public int allow_partial;
    public double keep_tolerance_fraction;
  }
  @Structure.FieldOrder({"version", "reached", "iterations", "energy", "energy_bounded", "max_displacement_mm", "rms_displacement_mm", "intersections_introduced", "problem_count"})
  public static class mnk_adjust_summary extends CStruct {
    public int version;
    public int reached;
    public int iterations;
    public double energy;
    public int energy_bounded;
    public double max_displacement_mm;
    public double rms_displacement_mm;
    public int intersections_introduced;
    public long problem_count;
  }
  @Structure.FieldOrder({"version", "id", "mode", "target", "before", "after", "tolerance", "weight", "reached", "note"})
  public static class mnk_adjust_item_report extends CStruct {
    public int version;
    public Pointer id;
    public int mode;
    public double target;
    public double before;
    public double after;
    public double tolerance;
    public double weight;
    public int reached;
    public Pointer note;
  }
  @Structure.FieldOrder({"version", "units", "shape_prior", "prior_components", "rough_registration", "tetgen_program", "max_median_mm", "max_unsupported", "threads", "progress", "payload"})
  public static class mnk_scan_fitter_options extends CStruct {
    public int version;
    public int units;
    public int shape_prior;
    public int prior_components;
    public int rough_registration;
    public Pointer tetgen_program;
    public double max_median_mm;
    public double max_unsupported;
    public int threads;
    public mnk_progress_cb progress;
    public Pointer payload;
  }
  @Structure.FieldOrder({"landmark", "position"})
  public static class mnk_scan_landmark extends CStruct {
    public long landmark;
    public double[] position = new double[3];
  }
  @Structure.FieldOrder({"version", "ok", "units", "units_detected", "mean_distance_mm", "median_distance_mm", "p95_distance_mm", "unsupported_share", "alignment_distance_mm", "scan_to_body", "seconds", "failure"})
  public static class mnk_scan_fit_summary extends CStruct {
    public int version;
    public int ok;
    public int units;
    public int units_detected;
    public double mean_distance_mm;
    public double median_distance_mm;
    public double p95_distance_mm;
    public double unsupported_share;
    public double alignment_distance_mm;
    public double[] scan_to_body = new double[16];
    public double seconds;
    public byte[] failure = new byte[240];
  }
  @Structure.FieldOrder({"name", "parent", "head", "tail"})
  public static class mnk_bone_info extends CStruct {
    public Pointer name;
    public int parent;
    public int head;
    public int tail;
  }
  @Structure.FieldOrder({"bone", "degrees"})
  public static class mnk_joint_rotation extends CStruct {
    public Pointer bone;
    public double[] degrees = new double[3];
  }
  @Structure.FieldOrder({"version", "posture", "rotations", "n_rotations", "skinning", "keep_floor", "seat", "h_point"})
  public static class mnk_pose_options extends CStruct {
    public int version;
    public Pointer posture;
    public Pointer rotations;
    public long n_rotations;
    public int skinning;
    public int keep_floor;
    public Pointer seat;
    public Pointer h_point;
  }
  @Structure.FieldOrder({"version", "gender", "items", "item_count", "accommodation", "diagonals"})
  public static class mnk_boundary_options extends CStruct {
    public int version;
    public int gender;
    public Pointer items;
    public long item_count;
    public double accommodation;
    public int diagonals;
  }
  @Structure.FieldOrder({"id", "mean", "sd"})
  public static class mnk_marginal_target extends CStruct {
    public Pointer id;
    public double mean;
    public double sd;
  }
  @Structure.FieldOrder({"version", "gender", "count", "seed", "given", "given_count", "targets", "target_count", "within_range", "extrapolation"})
  public static class mnk_sample_options extends CStruct {
    public int version;
    public int gender;
    public long count;
    public long seed;
    public Pointer given;
    public long given_count;
    public Pointer targets;
    public long target_count;
    public int within_range;
    public double extrapolation;
  }
  @Structure.FieldOrder({"thigh", "knee", "trunk"})
  public static class mnk_seat_angles extends CStruct {
    public double thigh;
    public double knee;
    public double trunk;
  }
  @Structure.FieldOrder({"version", "h_point", "eye_point", "seat_height", "thigh_angle", "knee_angle", "trunk_angle"})
  public static class mnk_seat_report extends CStruct {
    public int version;
    public double[] h_point = new double[3];
    public double[] eye_point = new double[3];
    public double seat_height;
    public double[] thigh_angle = new double[2];
    public double[] knee_angle = new double[2];
    public double trunk_angle;
  }
  @Structure.FieldOrder({"version", "name", "poser", "posed", "tmpl", "body", "extras_json"})
  public static class mnk_gltf_options extends CStruct {
    public int version;
    public Pointer name;
    public Pointer poser;
    public Pointer posed;
    public Pointer tmpl;
    public Pointer body;
    public Pointer extras_json;
  }

  public static native Pointer mnk_error_last();
  public static native void mnk_error_clear();
  public static native String mnk_strerror(int code);
  public static native int mnk_read_options_init(mnk_read_options opts, int version);
  public static native int mnk_write_options_init(mnk_write_options opts, int version);
  public static native int mnk_mesh_new(PointerByReference out, DoubleBuffer vertices, long n_vertices, IntBuffer faces, long n_faces);
  public static native int mnk_mesh_read(PointerByReference out, String path, mnk_read_options opts);
  public static native int mnk_mesh_write(Pointer mesh, String path, mnk_write_options opts);
  public static native int mnk_mesh_copy(PointerByReference out, Pointer mesh);
  public static native void mnk_mesh_free(Pointer mesh);
  public static native long mnk_mesh_vertex_count(Pointer mesh);
  public static native long mnk_mesh_face_count(Pointer mesh);
  public static native int mnk_mesh_vertices(Pointer mesh, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_mesh_faces(Pointer mesh, IntBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_mesh_face_labels(Pointer mesh, IntBuffer buffer, long capacity, LongByReference needed);
  public static native long mnk_mesh_label_count(Pointer mesh);
  public static native int mnk_mesh_label_name(Pointer mesh, long index, byte[] buffer, long capacity, LongByReference needed);
  public static native int mnk_mesh_report_init(mnk_mesh_report report, int version);
  public static native int mnk_mesh_validate(Pointer mesh, mnk_mesh_report report);
  public static native int mnk_template_load(PointerByReference out, String shared_dir);
  public static native void mnk_template_free(Pointer tmpl);
  public static native int mnk_template_mesh(PointerByReference out, Pointer tmpl, int up_axis);
  public static native long mnk_template_landmark_count(Pointer tmpl);
  public static native int mnk_template_landmark(Pointer tmpl, long index, mnk_landmark_info out);
  public static native int mnk_tape_options_init(mnk_tape_options opts, int version);
  public static native int mnk_tape_new(PointerByReference out, Pointer tmpl, mnk_tape_options opts);
  public static native void mnk_tape_free(Pointer tape);
  public static native long mnk_tape_item_count(Pointer tape);
  public static native int mnk_tape_item_info(Pointer tape, long index, mnk_item_info out);
  public static native int mnk_tape_find_item(Pointer tape, String id, LongByReference out_index);
  public static native String mnk_item_status_string(int status);
  public static native int mnk_tape_measure(Pointer tape, Pointer body, long[] items, long n_items, Pointer out);
  public static native int mnk_tape_landmark_positions(Pointer tape, Pointer body, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_render_options_init(mnk_render_options opts, int version);
  public static native int mnk_render_png(Pointer mesh, String path, mnk_render_options opts);
  public static native int mnk_model_options_init(mnk_model_options opts, int version);
  public static native int mnk_model_open(PointerByReference out, String path, mnk_model_options opts);
  public static native void mnk_model_free(Pointer model);
  public static native int mnk_model_format_version(Pointer model, IntByReference major, IntByReference minor);
  public static native void mnk_model_format_supported(IntByReference major, IntByReference minor);
  public static native int mnk_model_verify(Pointer model);
  public static native long mnk_model_section_count(Pointer model);
  public static native int mnk_model_section_name(Pointer model, long index, byte[] buffer, long capacity, LongByReference needed);
  public static native int mnk_model_section_info_init(mnk_model_section_info info, int version);
  public static native String mnk_model_type_name(int type);
  public static native int mnk_model_section_describe(Pointer model, long index, mnk_model_section_info info);
  public static native long mnk_model_provenance_count(Pointer model);
  public static native int mnk_model_provenance_key(Pointer model, long index, byte[] buffer, long capacity, LongByReference needed);
  public static native int mnk_model_provenance_value(Pointer model, String key, byte[] buffer, long capacity, LongByReference needed);
  public static native int mnk_model_has_shape(Pointer model);
  public static native long mnk_model_item_count(Pointer model);
  public static native int mnk_model_item_id(Pointer model, long index, byte[] buffer, long capacity, LongByReference needed);
  public static native int mnk_model_item_info_init(mnk_model_item_info info, int version);
  public static native int mnk_model_item_describe(Pointer model, long index, mnk_model_item_info info);
  public static native int mnk_model_item_range(Pointer model, int gender, String id, DoubleByReference min, DoubleByReference max);
  public static native int mnk_model_sample_count(Pointer model, int gender, LongByReference out);
  public static native int mnk_model_build_options_init(mnk_model_build_options opts, int version);
  public static native int mnk_model_build(String population_path, String shared_dir, String output_path, mnk_model_build_options opts);
  public static native int mnk_manifold_options_init(mnk_manifold_options opts, int version);
  public static native int mnk_manifold_learn(PointerByReference out, DoubleBuffer samples, long n_samples, long dimension, mnk_manifold_options opts);
  public static native void mnk_manifold_free(Pointer manifold);
  public static native int mnk_manifold_info_init(mnk_manifold_info info, int version);
  public static native int mnk_manifold_get_info(Pointer manifold, mnk_manifold_info info);
  public static native int mnk_manifold_explained_variance(Pointer manifold, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_manifold_parameters(Pointer manifold, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_manifold_neighbors(Pointer manifold, IntBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_manifold_reconstruct(Pointer manifold, DoubleBuffer parameter, long m, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_manifold_weights(Pointer manifold, DoubleBuffer parameter, long m, IntBuffer indices, DoubleBuffer weights, long capacity, LongByReference needed, IntByReference local_space);
  public static native int mnk_manifold_project(Pointer manifold, DoubleBuffer descriptor, long n, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_reparam_options_init(mnk_reparam_options opts, int version);
  public static native int mnk_reparam_fit(PointerByReference out, Pointer manifold, DoubleBuffer body_sizes, long n_samples, long n_items, mnk_reparam_options opts);
  public static native int mnk_reparam_fit_local(PointerByReference out, DoubleBuffer body_sizes, long n_samples, long n_items, DoubleBuffer parameters, long m, IntBuffer local_spaces, long k, mnk_reparam_options opts);
  public static native void mnk_reparam_free(Pointer reparam);
  public static native int mnk_reparam_evaluate(Pointer reparam, DoubleBuffer body_sizes, long n_items, DoubleBuffer buffer, long capacity, LongByReference needed, IntByReference local_space);
  public static native int mnk_reparam_report_init(mnk_reparam_report report, int version);
  public static native int mnk_reparam_get_report(Pointer reparam, mnk_reparam_report report);
  public static native int mnk_reparam_sweep(Pointer reparam, Pointer buffer, long capacity, LongByReference needed);
  public static native int mnk_reparam_write_sweep_csv(Pointer reparam, String path);
  public static native int mnk_iic_topology_new(PointerByReference out, Pointer mesh);
  public static native void mnk_iic_topology_free(Pointer topology);
  public static native long mnk_iic_topology_vertex_count(Pointer topology);
  public static native long mnk_iic_topology_face_count(Pointer topology);
  public static native long mnk_iic_topology_edge_count(Pointer topology);
  public static native int mnk_iic_topology_edges(Pointer topology, IntBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_iic_topology_edge_faces(Pointer topology, IntBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_iic_face_frame(double[] out, Pointer topology, DoubleBuffer vertices, long n_vertices, int face);
  public static native int mnk_iic_encode(PointerByReference out, Pointer topology, DoubleBuffer vertices, long n_vertices, int storage);
  public static native int mnk_iic_coords_new(PointerByReference out, Pointer topology, DoubleBuffer values, long n_edges, int storage);
  public static native void mnk_iic_coords_free(Pointer coords);
  public static native long mnk_iic_coords_edge_count(Pointer coords);
  public static native int mnk_iic_coords_storage(Pointer coords);
  public static native int mnk_iic_coords_values(Pointer coords, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_iic_blend(PointerByReference out, Pointer sets, DoubleBuffer weights, long n, int storage);
  public static native int mnk_iic_decode_options_init(mnk_iic_decode_options opts, int version);
  public static native int mnk_iic_handles_init(mnk_iic_handles handles, int version);
  public static native int mnk_iic_decode_report_init(mnk_iic_decode_report report, int version);
  public static native int mnk_iic_decoder_new(PointerByReference out, Pointer topology);
  public static native void mnk_iic_decoder_free(Pointer decoder);
  public static native int mnk_iic_decode(Pointer decoder, Pointer coords, mnk_iic_decode_options opts, mnk_iic_handles handles, DoubleBuffer vertices, long capacity, LongByReference needed, mnk_iic_decode_report report);
  public static native int mnk_population_options_init(mnk_population_options opts, int version);
  public static native double mnk_population_default_density(int male);
  public static native int mnk_population_build(mnk_population_summary out, String shared_dir, String output_path, mnk_population_options options);
  public static native int mnk_population_report(String population_path, String csv_path, String markdown_path);
  public static native int mnk_eval_options_init(mnk_eval_options opts, int version);
  public static native int mnk_eval_run(mnk_eval_summary out, mnk_eval_options options);
  public static native int mnk_spectrum_options_init(mnk_spectrum_options opts, int version);
  public static native int mnk_mesh_spectrum(Pointer mesh, mnk_spectrum_options opts, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_synth_new(PointerByReference out, Pointer model);
  public static native void mnk_synth_free(Pointer synth);
  public static native int mnk_synth_request_init(mnk_synth_request req, int version);
  public static native int mnk_synth_generate(PointerByReference out, Pointer synth, mnk_synth_request req);
  public static native void mnk_body_free(Pointer body);
  public static native int mnk_body_gender(Pointer body);
  public static native int mnk_body_mesh(PointerByReference out, Pointer body);
  public static native long mnk_body_item_count(Pointer body);
  public static native int mnk_body_item_info_init(mnk_body_item_info info, int version);
  // A Pointer to an mnk_body_item_info rather than the Structure: Body.item, the hot accessor,
  // reuses one buffer per thread and reads the fields at the offsets of mnk_body_item_info.
  public static native int mnk_body_item(Pointer body, long index, Pointer info);
  public static native long mnk_body_landmark_count(Pointer body);
  public static native int mnk_body_landmark_info_init(mnk_body_landmark_info info, int version);
  public static native int mnk_body_landmark(Pointer body, long index, mnk_body_landmark_info info);
  public static native String mnk_version();
  public static native int mnk_version_number();
  public static native String mnk_build_info();
  public static native long mnk_mesh_warning_count(Pointer mesh);
  public static native int mnk_mesh_warning(Pointer mesh, long index, byte[] buffer, long capacity, LongByReference needed);
  public static native int mnk_tape_item_protocol(Pointer tape, long index, mnk_item_protocol out);
  public static native int mnk_population_from_scans(mnk_population_summary out, String shared_dir, String scans_dir, String people_csv, String output_path, mnk_population_options options /* or Pointer for an array */);
  public static native int mnk_table_read(PointerByReference out, String path);
  public static native int mnk_table_parse(PointerByReference out, String bytes, long size, String name);
  public static native void mnk_table_free(Pointer table);
  public static native long mnk_table_record_count(Pointer table);
  public static native long mnk_table_field_count(Pointer table, long record);
  public static native String mnk_table_field(Pointer table, long record, long field);
  public static native long mnk_table_line(Pointer table, long record);
  public static native long mnk_table_column(Pointer table, long record, long field);
  public static native int mnk_tetra_options_init(mnk_tetra_options opts, int version);
  public static native int mnk_tetrahedralize(PointerByReference out, Pointer surface, mnk_tetra_options opts);
  public static native void mnk_tetmesh_free(Pointer mesh);
  public static native long mnk_tetmesh_vertex_count(Pointer mesh);
  public static native long mnk_tetmesh_tet_count(Pointer mesh);
  public static native long mnk_tetmesh_boundary_face_count(Pointer mesh);
  public static native int mnk_tetmesh_vertices(Pointer mesh, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_tetmesh_tets(Pointer mesh, IntBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_tetmesh_boundary_faces(Pointer mesh, IntBuffer buffer, long capacity, LongByReference needed);
  public static native double mnk_tetmesh_volume(Pointer mesh);
  public static native int mnk_tetmesh_write(Pointer mesh, String path);
  public static native int mnk_adjuster_options_init(mnk_adjuster_options opts, int version);
  public static native int mnk_adjuster_new(PointerByReference out, Pointer tmpl, Pointer tape, mnk_adjuster_options opts);
  public static native void mnk_adjuster_free(Pointer adjuster);
  public static native int mnk_adjust_request_init(mnk_adjust_request req, int version);
  public static native int mnk_adjust_mesh(PointerByReference out, Pointer adjuster, Pointer body, mnk_adjust_request req);
  public static native void mnk_adjustment_free(Pointer adjustment);
  public static native int mnk_adjustment_reached(Pointer adjustment);
  public static native int mnk_adjustment_mesh(PointerByReference out, Pointer adjustment);
  public static native int mnk_adjust_summary_init(mnk_adjust_summary summary, int version);
  public static native int mnk_adjustment_summary(Pointer adjustment, mnk_adjust_summary out);
  public static native String mnk_adjustment_problem(Pointer adjustment, long index);
  public static native long mnk_adjustment_item_count(Pointer adjustment);
  public static native int mnk_adjust_item_report_init(mnk_adjust_item_report report, int version);
  public static native int mnk_adjustment_item(Pointer adjustment, long index, mnk_adjust_item_report out);
  public static native int mnk_scan_fitter_options_init(mnk_scan_fitter_options opts, int version);
  public static native int mnk_scan_fitter_new(PointerByReference out, String shared_dir, mnk_scan_fitter_options opts);
  public static native void mnk_scan_fitter_free(Pointer fitter);
  public static native int mnk_scan_landmarks_read(Pointer fitter, String path, Pointer buffer, long capacity, LongByReference needed);
  public static native int mnk_scan_fitter_fit(Pointer fitter, Pointer scan, Pointer landmarks, long n_landmarks, PointerByReference out);
  public static native void mnk_scan_fit_free(Pointer fit);
  public static native int mnk_scan_fit_body(Pointer fit, int frame, PointerByReference out);
  public static native int mnk_scan_fit_summary_init(mnk_scan_fit_summary summary, int version);
  public static native int mnk_scan_fit_get_summary(Pointer fit, mnk_scan_fit_summary summary);
  public static native int mnk_scan_fit_distances(Pointer fit, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_scan_fit_support(Pointer fit, IntBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_poser_new(PointerByReference out, String shared_dir);
  public static native void mnk_poser_free(Pointer poser);
  public static native long mnk_poser_posture_count(Pointer poser);
  public static native String mnk_poser_posture_name(Pointer poser, long index);
  public static native long mnk_poser_bone_count(Pointer poser);
  public static native long mnk_poser_joint_count(Pointer poser);
  public static native int mnk_poser_bone(Pointer poser, long index, mnk_bone_info out /* or Pointer for an array */);
  public static native String mnk_poser_joint_name(Pointer poser, long index);
  public static native int mnk_pose_options_init(mnk_pose_options opts /* or Pointer for an array */, int version);
  public static native int mnk_body_pose(PointerByReference out, Pointer poser, Pointer body, mnk_pose_options opts /* or Pointer for an array */);
  public static native void mnk_posed_body_free(Pointer posed);
  public static native int mnk_posed_body_mesh(PointerByReference out, Pointer posed);
  public static native int mnk_posed_body_joints(Pointer posed, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_posed_body_rest_joints(Pointer posed, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_posed_body_vertex_transforms(Pointer posed, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native int mnk_posed_body_landmarks(Pointer posed, Pointer tmpl, DoubleBuffer buffer, long capacity, LongByReference needed);
  public static native double mnk_posed_body_seat_height(Pointer posed);
  public static native int mnk_model_size_gaussian(Pointer model, int gender, DoubleBuffer mean, long mean_capacity, DoubleBuffer covariance, long covariance_capacity, long[] p);
  public static native int mnk_percentile_value(Pointer model, int gender, String id, double percent, DoubleBuffer value);
  public static native int mnk_boundary_options_init(mnk_boundary_options opts /* or Pointer for an array */, int version);
  public static native int mnk_boundary_family(Pointer model, mnk_boundary_options opts /* or Pointer for an array */, DoubleBuffer points, long capacity, LongByReference needed, DoubleBuffer radius);
  public static native int mnk_sample_options_init(mnk_sample_options opts /* or Pointer for an array */, int version);
  public static native int mnk_sample_sizes(Pointer model, mnk_sample_options opts /* or Pointer for an array */, DoubleBuffer sizes, long capacity, LongByReference needed, long[] rejected);
  public static native int mnk_seat_report_init(mnk_seat_report report /* or Pointer for an array */, int version);
  public static native int mnk_posed_body_seat_report(Pointer posed, Pointer tmpl, mnk_seat_report out /* or Pointer for an array */);
  public static native int mnk_gltf_options_init(mnk_gltf_options opts /* or Pointer for an array */, int version);
  public static native int mnk_gltf_write(Pointer mesh, String path, mnk_gltf_options opts /* or Pointer for an array */);
}
