using System;
using System.IO;
using System.Linq;
using Manikin;

namespace Manikin.Tests {
  /// <summary>What CTest passes: MANIKIN_MODEL, MANIKIN_REFERENCE_BODY, MANIKIN_C_LAYOUT.</summary>
  internal static class TestEnv {
    internal static string Get(string name) {
      var value = Environment.GetEnvironmentVariable(name);
      if (string.IsNullOrEmpty(value)) throw new InvalidOperationException(name + " must be set (CTest sets it)");
      return value;
    }

    /// <summary>The reference request of bindings/drift/reference_body.c.</summary>
    internal static Request ReferenceRequest() {
      return new Request(Gender.Female).Set("age", 34).Set("stature", 1640).Set("hip_circumference", 1010);
    }

    /// <summary>What reference_body.c writes: vertices, then each item's target and achieved.</summary>
    internal static long[] BodyBits(Body body) {
      double[] vertices;
      using (var mesh = body.Mesh()) vertices = mesh.Vertices();
      var values = vertices.Concat(body.Items().SelectMany(i => new[] { i.Target, i.Achieved }));
      return values.Select(BitConverter.DoubleToInt64Bits).ToArray();
    }

    internal static long[] ReferenceBits() {
      var bytes = File.ReadAllBytes(Get("MANIKIN_REFERENCE_BODY"));
      var bits = new long[bytes.Length / 8];
      for (int i = 0; i < bits.Length; ++i) bits[i] = BitConverter.ToInt64(bytes, 8 * i);
      return bits;
    }
  }
}
