// Isometry-invariant intrinsic coordinates (manikin/iic.h).
using System;
using Manikin.Interop;

namespace Manikin {
  public enum IicStorage { Float64 = 0, Float32 = 1 }

  /// <summary>The decoding precomputation of one connectivity. Immutable, shareable.</summary>
  public sealed class IicTopology : IDisposable {
    internal readonly IicTopologyHandle Handle;

    public IicTopology(Mesh mesh) {
      ManikinException.Check(Native.mnk_iic_topology_new(out Handle, mesh.Handle));
    }

    public void Dispose() { Handle.Dispose(); }

    public long VertexCount { get { return Buffers.Count(Native.mnk_iic_topology_vertex_count(Handle)); } }
    public long EdgeCount { get { return Buffers.Count(Native.mnk_iic_topology_edge_count(Handle)); } }

    /// <summary>Encodes positions (3 doubles per vertex).</summary>
    public IicCoords Encode(double[] vertices, IicStorage storage) {
      IicCoordsHandle coords;
      ManikinException.Check(Native.mnk_iic_encode(out coords, Handle, vertices, Buffers.Size(vertices.Length / 3),
                                                   (int)storage));
      return new IicCoords(coords);
    }
  }

  /// <summary>A coordinate set (l, theta, phi per edge). Immutable, shareable.</summary>
  public sealed class IicCoords : IDisposable {
    internal readonly IicCoordsHandle Handle;

    internal IicCoords(IicCoordsHandle handle) { Handle = handle; }

    public void Dispose() { Handle.Dispose(); }

    public double[] Values() {
      return Buffers.Fill((double[] b, UIntPtr c, out UIntPtr n) => Native.mnk_iic_coords_values(Handle, b, c, out n));
    }

    /// <summary>Blends sets of one topology with weights that sum to 1.</summary>
    public static IicCoords Blend(IicCoords[] sets, double[] weights, IicStorage storage) {
      if (sets.Length != weights.Length)
        throw new ManikinException(Status.InvalidArgument, sets.Length + " sets but " + weights.Length + " weights");
      var raw = new IntPtr[sets.Length];
      var added = new bool[sets.Length];
      try {
        for (int i = 0; i < sets.Length; ++i) {
          sets[i].Handle.DangerousAddRef(ref added[i]);  // no set may be freed during the call
          raw[i] = sets[i].Handle.DangerousGetHandle();
        }
        IicCoordsHandle blended;
        ManikinException.Check(Native.mnk_iic_blend(out blended, raw, weights, Buffers.Size(sets.Length), (int)storage));
        return new IicCoords(blended);
      } finally {
        for (int i = 0; i < sets.Length; ++i)
          if (added[i]) sets[i].Handle.DangerousRelease();
      }
    }
  }

  /// <summary>Decodes coordinate sets. Keeps scratch state: one thread at a time.</summary>
  public sealed class IicDecoder : IDisposable {
    private readonly IicDecoderHandle handle;
    private readonly long vertexCount;

    public IicDecoder(IicTopology topology) {
      ManikinException.Check(Native.mnk_iic_decoder_new(out handle, topology.Handle));
      vertexCount = topology.VertexCount;
    }

    public void Dispose() { handle.Dispose(); }

    /// <summary>Decodes with the default options and no handles: 3 doubles per vertex.</summary>
    public double[] Decode(IicCoords coords) {
      var opts = new mnk_iic_decode_options();
      ManikinException.Check(Native.mnk_iic_decode_options_init(ref opts, Native.MNK_IIC_DECODE_OPTIONS_VERSION));
      var handles = new mnk_iic_handles();
      ManikinException.Check(Native.mnk_iic_handles_init(ref handles, Native.MNK_IIC_HANDLES_VERSION));
      var report = new mnk_iic_decode_report();
      ManikinException.Check(Native.mnk_iic_decode_report_init(ref report, Native.MNK_IIC_DECODE_REPORT_VERSION));
      var vertices = new double[vertexCount * 3];
      UIntPtr needed;
      ManikinException.Check(Native.mnk_iic_decode(handle, coords.Handle, ref opts, ref handles, vertices,
                                                   Buffers.Size(vertices.Length), out needed, ref report));
      return vertices;
    }
  }
}
