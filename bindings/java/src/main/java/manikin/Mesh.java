package manikin;

import com.sun.jna.Pointer;
import com.sun.jna.ptr.LongByReference;
import com.sun.jna.ptr.PointerByReference;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.DoubleBuffer;
import java.nio.IntBuffer;
import manikin.capi.Capi;

/**
 * An indexed triangle mesh. The C API has no call that changes a mesh, so one may be read from any
 * number of threads. Bulk data come back as direct buffers filled by one C call.
 */
public final class Mesh implements AutoCloseable {
  final Handle handle;

  Mesh(Pointer raw) {
    handle = new Handle(this, raw, Capi::mnk_mesh_free);
  }

  /** A mesh from row-major arrays: 3 doubles per vertex, 3 vertex indices per face. */
  public Mesh(double[] vertices, int[] faces) {
    if (vertices.length % 3 != 0 || faces.length % 3 != 0)
      throw new ManikinException(Capi.MNK_EINVAL, "mesh arrays must hold 3 values per vertex and face");
    // JNA passes a buffer's address at its position: rewind after filling.
    DoubleBuffer v = direct(vertices.length * 8L).asDoubleBuffer().put(vertices);
    IntBuffer f = direct(faces.length * 4L).asIntBuffer().put(faces);
    v.rewind();
    f.rewind();
    PointerByReference out = new PointerByReference();
    ManikinException.check(Capi.mnk_mesh_new(out, v, vertices.length / 3, f, faces.length / 3));
    handle = new Handle(this, out.getValue(), Capi::mnk_mesh_free);
  }

  /** Reads a mesh file (format from the extension). */
  public static Mesh read(String path) {
    PointerByReference out = new PointerByReference();
    ManikinException.check(Capi.mnk_mesh_read(out, path, null));
    return new Mesh(out.getValue());
  }

  /** Writes a mesh file (format from the extension: .stl .ply .obj .off). */
  public void write(String path) {
    ManikinException.check(Capi.mnk_mesh_write(handle.get(), path, null));
  }

  @Override
  public void close() {
    handle.close();
  }

  public long vertexCount() {
    return Capi.mnk_mesh_vertex_count(handle.get());
  }

  public long faceCount() {
    return Capi.mnk_mesh_face_count(handle.get());
  }

  private static ByteBuffer direct(long bytes) {
    return ByteBuffer.allocateDirect(Math.toIntExact(bytes)).order(ByteOrder.nativeOrder());
  }

  /** Vertex positions, 3 per vertex, in a direct buffer filled by one call. */
  public DoubleBuffer vertices() {
    DoubleBuffer buffer = direct(vertexCount() * 3 * 8).asDoubleBuffer();
    LongByReference needed = new LongByReference();
    ManikinException.check(Capi.mnk_mesh_vertices(handle.get(), buffer, buffer.capacity(), needed));
    return buffer;
  }

  /** Faces, 3 vertex indices per face, in a direct buffer filled by one call. */
  public IntBuffer faces() {
    IntBuffer buffer = direct(faceCount() * 3 * 4).asIntBuffer();
    LongByReference needed = new LongByReference();
    ManikinException.check(Capi.mnk_mesh_faces(handle.get(), buffer, buffer.capacity(), needed));
    return buffer;
  }

  /** True when the mesh is oriented, closed, without degenerate faces and finite. */
  public boolean isWatertight() {
    Capi.mnk_mesh_report report = new Capi.mnk_mesh_report();
    ManikinException.check(Capi.mnk_mesh_report_init(report, Capi.MNK_MESH_REPORT_VERSION));
    ManikinException.check(Capi.mnk_mesh_validate(handle.get(), report));
    return report.is_watertight != 0;
  }
}
