// The C# side of the binding overhead benchmark (bindings/bench/run-overhead.sh): the same two
// measurements as bindings/bench/overhead_c.c, through the public C# API (Body.Item, Synthesizer.Generate).
//   mono Overhead.exe MODEL [SWEEPS] [GENERATES]
using System;
using System.Diagnostics;
using System.Globalization;
using System.Runtime.InteropServices;
using Manikin;

static class Overhead {
  [StructLayout(LayoutKind.Sequential)]
  struct Timespec { public long Seconds; public long Nanoseconds; }

  [DllImport("libc", EntryPoint = "clock_gettime")]
  static extern int ClockGettime(int clock, out Timespec t);

  /// <summary>CPU time of this thread (CLOCK_THREAD_CPUTIME_ID): the generate runs on it alone.</summary>
  static double ThreadCpuMs() {
    Timespec t;
    ClockGettime(3, out t);
    return t.Seconds * 1e3 + t.Nanoseconds * 1e-6;
  }

  static int Main(string[] args) {
    int sweeps = args.Length > 1 ? int.Parse(args[1]) : 10000, generates = args.Length > 2 ? int.Parse(args[2]) : 5;
    var request = new Request(Gender.Female).Set("age", 34).Set("stature", 1640).Set("hip_circumference", 1010);
    using (var model = Model.Open(args[0]))
    using (var synth = new Synthesizer(model)) {
      var ms = new double[generates];
      var cpu = new double[generates];
      Body body = synth.Generate(request);  // untimed warm-up
      for (int g = 0; g < generates; ++g) {
        body.Dispose();
        var watch = Stopwatch.StartNew();
        double c0 = ThreadCpuMs();
        body = synth.Generate(request);
        ms[g] = watch.Elapsed.TotalMilliseconds;
        cpu[g] = ThreadCpuMs() - c0;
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
      Array.Sort(cpu);
      Console.WriteLine(string.Format(CultureInfo.InvariantCulture,
          "csharp items_us_per_sweep={0:F3} generate_ms_median={1:F1} generate_ms_min={2:F1} generate_cpu_ms_median={3:F1}"
          + " (items={4} sink={5})", us, ms[generates / 2], ms[0], cpu[generates / 2], n, sink));
      body.Dispose();
    }
    return 0;
  }
}
