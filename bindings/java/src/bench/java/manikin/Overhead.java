package manikin;

import java.util.Arrays;
import java.util.Locale;

/**
 * The Java side of the binding overhead benchmark (bindings/bench/run-overhead.sh): the same two
 * measurements as bindings/bench/overhead_c.c, through the public Java API (Body.item, generate).
 */
public final class Overhead {
  public static void main(String[] args) {
    int sweeps = args.length > 1 ? Integer.parseInt(args[1]) : 10000;
    int generates = args.length > 2 ? Integer.parseInt(args[2]) : 5;
    Request request = new Request(Gender.FEMALE).set("age", 34).set("stature", 1640).set("hip_circumference", 1010);
    try (Model model = Model.open(args[0]); Synthesizer synth = new Synthesizer(model)) {
      double[] ms = new double[generates];
      double[] cpu = new double[generates];
      // CPU time of this thread: the generate runs on it alone (see overhead_c.c).
      java.lang.management.ThreadMXBean threads = java.lang.management.ManagementFactory.getThreadMXBean();
      Body body = synth.generate(request); // untimed warm-up
      for (int g = 0; g < generates; ++g) {
        body.close();
        long t0 = System.nanoTime();
        long c0 = threads.getCurrentThreadCpuTime();
        body = synth.generate(request);
        ms[g] = (System.nanoTime() - t0) / 1e6;
        cpu[g] = (threads.getCurrentThreadCpuTime() - c0) / 1e6;
      }
      int n = body.itemCount();
      double sink = 0;
      for (int s = 0; s < sweeps / 10; ++s)
        for (int k = 0; k < n; ++k) sink += body.item(k).target;
      long t0 = System.nanoTime();
      for (int s = 0; s < sweeps; ++s)
        for (int k = 0; k < n; ++k) sink += body.item(k).target;
      double us = (System.nanoTime() - t0) / 1e3 / sweeps;
      Arrays.sort(ms);
      Arrays.sort(cpu);
      System.out.println(String.format(Locale.ROOT,
          "java items_us_per_sweep=%.3f generate_ms_median=%.1f generate_ms_min=%.1f generate_cpu_ms_median=%.1f"
              + " (items=%d sink=%g)", us, ms[generates / 2], ms[0], cpu[generates / 2], n, sink));
      body.close();
    }
  }
}
