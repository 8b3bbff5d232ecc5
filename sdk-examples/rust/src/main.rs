//! manikin SDK example: a body from a few measurements (the same program as sdk-examples/c/make_body.c).
//!   make-body models/default.mnk female body.stl age=34 stature=1640 hip_circumference=1010
use manikin::{Gender, Model, Request, Synthesizer};

fn run(args: &[String]) -> manikin::Result<()> {
    let gender = if args[1] == "male" { Gender::Male } else { Gender::Female };
    let mut request = Request::new(gender);
    for arg in &args[3..] {
        let (id, value) = arg.split_once('=').unwrap_or_else(|| usage(&format!("not ITEM=VALUE: {}", arg)));
        let value: f64 = value.parse().unwrap_or_else(|_| usage(&format!("not a number: {}", arg)));
        request = request.item(id, value);
    }
    let model = Model::open(&args[0])?;
    let body = Synthesizer::new(&model)?.generate(&request)?;
    println!("{:<28} {:>10} {:>10} {:>10}  {}", "item", "requested", "target", "achieved", "unit");
    for item in body.items()? {
        if item.target.is_nan() {
            continue; // gender
        }
        let requested = if item.requested { format!("{:.1}", item.requested_value) } else { "-".to_string() };
        println!("{:<28} {:>10} {:>10.1} {:>10.1}  {}", item.id, requested, item.target, item.achieved, item.unit);
    }
    let mesh = body.mesh()?;
    mesh.write(&args[2])?;
    println!("wrote {}: {} vertices, {} triangles", args[2], mesh.vertex_count(), mesh.face_count());
    Ok(())
}

fn usage(problem: &str) -> ! {
    eprintln!("{}\nusage: make-body MODEL female|male OUT.stl [ITEM=VALUE ...]", problem);
    std::process::exit(2)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 3 || (args[1] != "female" && args[1] != "male") {
        usage("missing arguments");
    }
    if let Err(e) = run(&args) {
        eprintln!("manikin: {}", e);
        std::process::exit(1);
    }
}
