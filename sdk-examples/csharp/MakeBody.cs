// manikin SDK example: a body from a few measurements (the same program as sdk-examples/c/make_body.c).
//   mono MakeBody.exe models/default.mnk female body.stl age=34 stature=1640 hip_circumference=1010
using System;
using System.Globalization;
using Manikin;

static class MakeBody {
  static int Main(string[] args) {
    if (args.Length < 3 || (args[1] != "female" && args[1] != "male")) {
      Console.Error.WriteLine("usage: MakeBody.exe MODEL female|male OUT.stl [ITEM=VALUE ...]");
      return 2;
    }
    var request = new Request(args[1] == "male" ? Gender.Male : Gender.Female);
    for (int i = 3; i < args.Length; ++i) {
      var parts = args[i].Split('=');
      if (parts.Length != 2) {
        Console.Error.WriteLine("not ITEM=VALUE: " + args[i]);
        return 2;
      }
      request.Set(parts[0], double.Parse(parts[1], CultureInfo.InvariantCulture));
    }
    try {
      using (var model = Model.Open(args[0]))
      using (var synth = new Synthesizer(model))
      using (var body = synth.Generate(request)) {
        Console.WriteLine(string.Format(CultureInfo.InvariantCulture, "{0,-28} {1,10} {2,10} {3,10}  {4}",
                                        "item", "requested", "target", "achieved", "unit"));
        foreach (var item in body.Items()) {
          if (double.IsNaN(item.Target)) continue;  // gender
          var requested = item.Requested ? item.RequestedValue.ToString("F1", CultureInfo.InvariantCulture) : "-";
          Console.WriteLine(string.Format(CultureInfo.InvariantCulture, "{0,-28} {1,10} {2,10:F1} {3,10:F1}  {4}",
                                          item.Id, requested, item.Target, item.Achieved, item.Unit));
        }
        using (var mesh = body.Mesh()) {
          mesh.Write(args[2]);
          Console.WriteLine("wrote {0}: {1} vertices, {2} triangles", args[2], mesh.VertexCount, mesh.FaceCount);
        }
      }
      return 0;
    } catch (ManikinException e) {
      Console.Error.WriteLine("manikin: " + e.Message);
      return 1;
    }
  }
}
