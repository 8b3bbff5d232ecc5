/*
 * manikin: triangle meshes, their validation and mesh files (OBJ, PLY, STL, OFF).
 *
 * Thread-safety: an mnk_mesh is not synchronized. Any number of threads may call the const
 * functions on one mesh at once; a call that changes a mesh needs exclusive use.
 */
#ifndef MANIKIN_MESH_H
#define MANIKIN_MESH_H

#include "manikin/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* An indexed triangle mesh: double positions, int32 corner indices, an optional label per face
 * (OBJ groups become labels). Polygons read from files are triangulated as fans from their
 * first corner. */
typedef struct mnk_mesh mnk_mesh;

typedef enum mnk_mesh_format {
  MNK_FORMAT_AUTO = 0, /* from the file name's extension (.obj .ply .stl .off, any case) */
  MNK_FORMAT_OBJ = 1,
  MNK_FORMAT_PLY = 2,
  MNK_FORMAT_STL = 3,
  MNK_FORMAT_OFF = 4
} mnk_mesh_format;

typedef enum mnk_encoding {
  MNK_ENCODING_DEFAULT = 0,       /* ASCII for OBJ and OFF, binary little endian for PLY and STL */
  MNK_ENCODING_ASCII = 1,
  MNK_ENCODING_BINARY_LE = 2,     /* PLY binary_little_endian, binary STL */
  MNK_ENCODING_BINARY_BE = 3      /* PLY binary_big_endian */
} mnk_encoding;
/* OBJ and OFF are text only and STL has no big-endian form: asking for those is MNK_EINVAL.
 * Binary STL stores float32 coordinates; every other format and encoding round-trips exactly. */

#define MNK_READ_OPTIONS_VERSION 1
typedef struct mnk_read_options {
  uint32_t version;     /* MNK_READ_OPTIONS_VERSION */
  int format;           /* mnk_mesh_format; default MNK_FORMAT_AUTO */
  const char *group;    /* OBJ only: keep only the faces of this group (and the vertices they
                           use, renumbered in order); NULL keeps everything */
} mnk_read_options;
#define MNK_READ_OPTIONS_INIT { MNK_READ_OPTIONS_VERSION, MNK_FORMAT_AUTO, NULL }
MNK_API int mnk_read_options_init(mnk_read_options *opts, uint32_t version);

#define MNK_WRITE_OPTIONS_VERSION 1
typedef struct mnk_write_options {
  uint32_t version;     /* MNK_WRITE_OPTIONS_VERSION */
  int format;           /* mnk_mesh_format; default MNK_FORMAT_AUTO */
  int encoding;         /* mnk_encoding; default MNK_ENCODING_DEFAULT */
} mnk_write_options;
#define MNK_WRITE_OPTIONS_INIT { MNK_WRITE_OPTIONS_VERSION, MNK_FORMAT_AUTO, MNK_ENCODING_DEFAULT }
MNK_API int mnk_write_options_init(mnk_write_options *opts, uint32_t version);

/* Create a mesh from arrays.
 * vertices   n_vertices by 3 doubles, row-major (x0 y0 z0 x1 ...)
 * faces      n_faces by 3 int32 vertex indices, row-major, each in [0, n_vertices)
 * Fails with MNK_EINVAL on NULL arrays, out-of-range indices or non-finite coordinates. */
MNK_API int mnk_mesh_new(mnk_mesh **out, const double *vertices, size_t n_vertices,
                         const int32_t *faces, size_t n_faces);

/* Read a mesh file (UTF-8 path). opts may be NULL. */
MNK_API int mnk_mesh_read(mnk_mesh **out, const char *path, const mnk_read_options *opts);

/* Write a mesh file (UTF-8 path). opts may be NULL. */
MNK_API int mnk_mesh_write(const mnk_mesh *mesh, const char *path, const mnk_write_options *opts);

/* A deep copy. */
MNK_API int mnk_mesh_copy(mnk_mesh **out, const mnk_mesh *mesh);

MNK_API void mnk_mesh_free(mnk_mesh *mesh);

/* Counts; 0 for a NULL mesh. */
MNK_API size_t mnk_mesh_vertex_count(const mnk_mesh *mesh);
MNK_API size_t mnk_mesh_face_count(const mnk_mesh *mesh);

/* Copy out vertex positions (3 doubles per vertex), faces (3 int32 per face) or face labels
 * (one int32 per face, an index into the label names, -1 for none). capacity and *needed count
 * elements (doubles or int32), not bytes. */
MNK_API int mnk_mesh_vertices(const mnk_mesh *mesh, double *buffer, size_t capacity, size_t *needed);
MNK_API int mnk_mesh_faces(const mnk_mesh *mesh, int32_t *buffer, size_t capacity, size_t *needed);
MNK_API int mnk_mesh_face_labels(const mnk_mesh *mesh, int32_t *buffer, size_t capacity, size_t *needed);

/* Number of distinct face labels, and label `index` as a NUL-terminated UTF-8 string;
 * capacity and *needed count bytes including the terminating NUL. */
MNK_API size_t mnk_mesh_label_count(const mnk_mesh *mesh);
MNK_API int mnk_mesh_label_name(const mnk_mesh *mesh, size_t index, char *buffer, size_t capacity,
                                size_t *needed);

/* What mnk_mesh_read accepted but a user should know ("path:LINE: what"; e.g. an ASCII STL
 * that ends after a complete facet without 'endsolid'): the number of warnings, and warning
 * `index` as a NUL-terminated UTF-8 string (capacity and *needed in bytes, NUL included).
 * A clean file has none, and so has a mesh made by mnk_mesh_new (a copy keeps its source's). */
MNK_API size_t mnk_mesh_warning_count(const mnk_mesh *mesh);
MNK_API int mnk_mesh_warning(const mnk_mesh *mesh, size_t index, char *buffer, size_t capacity, size_t *needed);

/* What mnk_mesh_validate found. An output struct: set `version` (MNK_MESH_REPORT_INIT or
 * mnk_mesh_report_init) before the call; the library fills the fields that version has. */
#define MNK_MESH_REPORT_VERSION 1
typedef struct mnk_mesh_report {
  uint32_t version;
  uint64_t vertex_count;
  uint64_t face_count;
  uint64_t edge_count;
  uint64_t boundary_edge_count;      /* edges with one face */
  uint64_t boundary_loop_count;
  uint64_t nonmanifold_edge_count;   /* edges with more than two faces */
  uint64_t nonmanifold_vertex_count; /* vertices whose faces do not form one fan */
  uint64_t inconsistent_edge_count;  /* interior edges whose two faces disagree on orientation */
  uint64_t degenerate_face_count;    /* zero area or repeated corners */
  uint64_t nonfinite_vertex_count;   /* NaN or infinite coordinates */
  uint64_t isolated_vertex_count;    /* vertices in no face */
  uint64_t component_count;          /* connected components (by faces) */
  int64_t euler_characteristic;      /* V - E + F, counting only vertices used by faces */
  int64_t genus;                     /* of a closed orientable manifold, else -1 */
  int is_manifold;                   /* no non-manifold edge or vertex */
  int is_oriented;                   /* manifold and consistently oriented */
  int is_watertight;                 /* oriented, no boundary, no degenerate face, all finite */
  double bbox_min[3];
  double bbox_max[3];
} mnk_mesh_report;
#define MNK_MESH_REPORT_INIT { MNK_MESH_REPORT_VERSION, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, \
                               0, 0, 0, { 0, 0, 0 }, { 0, 0, 0 } }
MNK_API int mnk_mesh_report_init(mnk_mesh_report *report, uint32_t version);

/* Check a mesh (see the report's fields). Always succeeds on a valid handle: problems are
 * reported in the struct, not as a status. */
MNK_API int mnk_mesh_validate(const mnk_mesh *mesh, mnk_mesh_report *report);

#ifdef __cplusplus
}
#endif

#endif
