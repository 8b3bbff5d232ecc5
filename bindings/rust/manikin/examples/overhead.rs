//! The Rust side of the binding overhead benchmark (bindings/bench/run-overhead.sh): the same two
//! measurements as bindings/bench/overhead_c.c, through the safe API (Body::item, generate).
//!   overhead MODEL [SWEEPS] [GENERATES]   (build with --release)
use std::time::Instant;

use manikin::{Gender, Model, Request, Synthesizer};

#[repr(C)]
struct Timespec {
    seconds: i64,
    nanoseconds: i64,
}

extern "C" {
    fn clock_gettime(clock: i32, t: *mut Timespec) -> i32;
}

/// CPU time of this thread (CLOCK_THREAD_CPUTIME_ID = 3 on Linux): the generate runs on it alone.
fn thread_cpu_ms() -> f64 {
    let mut t = Timespec { seconds: 0, nanoseconds: 0 };
    unsafe { clock_gettime(3, &mut t) };
    t.seconds as f64 * 1e3 + t.nanoseconds as f64 * 1e-6
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let sweeps: usize = args.get(1).map_or(10000, |s| s.parse().unwrap());
    let generates: usize = args.get(2).map_or(5, |s| s.parse().unwrap());
    let request =
        Request::new(Gender::Female).item("age", 34.0).item("stature", 1640.0).item("hip_circumference", 1010.0);
    let model = Model::open(&args[0]).unwrap();
    let mut synth = Synthesizer::new(&model).unwrap();
    let mut body = synth.generate(&request).unwrap(); // untimed warm-up
    let mut ms = Vec::new();
    let mut cpu = Vec::new();
    for _ in 0..generates {
        drop(body);
        let t0 = Instant::now();
        let c0 = thread_cpu_ms();
        body = synth.generate(&request).unwrap();
        ms.push(t0.elapsed().as_secs_f64() * 1e3);
        cpu.push(thread_cpu_ms() - c0);
    }
    let n = body.item_count();
    let mut sink = 0.0;
    for _ in 0..sweeps / 10 {
        for k in 0..n {
            sink += body.item(k).unwrap().target;
        }
    }
    let t0 = Instant::now();
    for _ in 0..sweeps {
        for k in 0..n {
            sink += body.item(k).unwrap().target;
        }
    }
    let us = t0.elapsed().as_secs_f64() * 1e6 / sweeps as f64;
    ms.sort_by(|a, b| a.partial_cmp(b).unwrap());
    cpu.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!(
        "rust items_us_per_sweep={:.3} generate_ms_median={:.1} generate_ms_min={:.1} generate_cpu_ms_median={:.1} \
         (items={} sink={})",
        us, ms[generates / 2], ms[0], cpu[generates / 2], n, sink
    );
}
