// Triangle meshes and mesh files (manikin/mesh.h).
using System;
using Manikin.Interop;

namespace Manikin {
  /// <summary>What Mesh.Validate found.</summary>
  public sealed class MeshReport {
    public long VertexCount, FaceCount, EdgeCount, BoundaryEdgeCount, ComponentCount, Genus;
    public bool IsManifold, IsOriented, IsWatertight;
    public double[] BboxMin, BboxMax;
  }

  /// <summary>An indexed triangle mesh (double positions, int corner indices). The C API has no
  /// call that changes a mesh, so one may be read from any number of threads.</summary>
  public sealed class Mesh : IDisposable {
    internal readonly MeshHandle Handle;

    internal Mesh(MeshHandle handle) { Handle = handle; }

    /// <summary>A mesh from row-major arrays: 3 doubles per vertex, 3 indices per face.</summary>
    public Mesh(double[] vertices, int[] faces) {
      if (vertices.Length % 3 != 0 || faces.Length % 3 != 0)
        throw new ManikinException(Status.InvalidArgument, "mesh arrays must hold 3 values per vertex and face");
      ManikinException.Check(Native.mnk_mesh_new(out Handle, vertices, Buffers.Size(vertices.Length / 3), faces,
                                                 Buffers.Size(faces.Length / 3)));
    }

    /// <summary>Reads a mesh file (format from the extension).</summary>
    public static Mesh Read(string path) {
      var opts = new mnk_read_options();
      ManikinException.Check(Native.mnk_read_options_init(ref opts, Native.MNK_READ_OPTIONS_VERSION));
      MeshHandle handle;
      ManikinException.Check(Native.mnk_mesh_read(out handle, Utf8.Z(path), ref opts));
      return new Mesh(handle);
    }

    /// <summary>Writes a mesh file (format from the extension: .stl .ply .obj .off).</summary>
    public void Write(string path) {
      var opts = new mnk_write_options();
      ManikinException.Check(Native.mnk_write_options_init(ref opts, Native.MNK_WRITE_OPTIONS_VERSION));
      ManikinException.Check(Native.mnk_mesh_write(Handle, Utf8.Z(path), ref opts));
    }

    public void Dispose() { Handle.Dispose(); }

    public long VertexCount { get { return Buffers.Count(Native.mnk_mesh_vertex_count(Handle)); } }
    public long FaceCount { get { return Buffers.Count(Native.mnk_mesh_face_count(Handle)); } }

    /// <summary>Vertex positions, 3 per vertex, copied in one call.</summary>
    public double[] Vertices() {
      return Buffers.Fill((double[] b, UIntPtr c, out UIntPtr n) => Native.mnk_mesh_vertices(Handle, b, c, out n));
    }

    /// <summary>Faces, 3 vertex indices per face.</summary>
    public int[] Faces() {
      return Buffers.Fill((int[] b, UIntPtr c, out UIntPtr n) => Native.mnk_mesh_faces(Handle, b, c, out n));
    }

    public Mesh Copy() {
      MeshHandle copy;
      ManikinException.Check(Native.mnk_mesh_copy(out copy, Handle));
      return new Mesh(copy);
    }

    public MeshReport Validate() {
      var r = new mnk_mesh_report();
      ManikinException.Check(Native.mnk_mesh_report_init(ref r, Native.MNK_MESH_REPORT_VERSION));
      ManikinException.Check(Native.mnk_mesh_validate(Handle, ref r));
      return new MeshReport {
        VertexCount = (long)r.vertex_count, FaceCount = (long)r.face_count, EdgeCount = (long)r.edge_count,
        BoundaryEdgeCount = (long)r.boundary_edge_count, ComponentCount = (long)r.component_count, Genus = r.genus,
        IsManifold = r.is_manifold != 0, IsOriented = r.is_oriented != 0, IsWatertight = r.is_watertight != 0,
        BboxMin = r.bbox_min, BboxMax = r.bbox_max
      };
    }
  }
}
