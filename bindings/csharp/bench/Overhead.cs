// The C# side of the binding overhead benchmark (bindings/bench/run-overhead.sh): the same two
// measurements as bindings/bench/overhead_c.c, through the public C# API (Body.Item, Synthesizer.Generate).
//   mono Overhead.exe MODEL [SWEEPS] [GENERATES]
using System;
using System.Diagnostics;
using System.Globalization;
using Manikin;

static class Overhead {
  static int Main(string[] args) {
    int sweeps = args.Length > 1 ? int.Parse(args[1]) : 10000, generates = args.Length > 2 ? int.Parse(args[2]) : 5;
    var request = new Request(Gender.Female).Set("age", 34).Set("stature", 1640).Set("hip_circumference", 1010);
    using (var model = Model.Open(args[0]))
    using (var synth = new Synthesizer(model)) {
      var ms = new double[generates];
      Body body = synth.Generate(request);  // untimed warm-up
      for (int g = 0; g < generates; ++g) {
        body.Dispose();
        var watch = Stopwatch.StartNew();
        body = synth.Generate(request);
        ms[g] = watch.Elapsed.TotalMilliseconds;
      }
      int n = body.ItemCount;
      double sink = 0;
      for (int s = 0; s < sweeps / 10; ++s)
        for (int k = 0; k < n; ++k) sink += body.Item(k).Target;
      var items = Stopwatch.StartNew();
      for (int s = 0; s < sweeps; ++s)
        for (int k = 0; k < n; ++k) sink += body.Item(k).Target;
      double us = items.Elapsed.TotalMilliseconds * 1e3 / sweeps;
      Array.Sort(ms);
      Console.WriteLine(string.Format(CultureInfo.InvariantCulture,
          "csharp items_us_per_sweep={0:F3} generate_ms_median={1:F1} generate_ms_min={2:F1} (items={3} sink={4})",
          us, ms[generates / 2], ms[0], n, sink));
      body.Dispose();
    }
    return 0;
  }
}
