//! The safe API against the real library and the default model: bodies bit-identical to the
//! C API's, 8 threads sharing one model, and every failure as an Error with code and message.
//! CTest sets MANIKIN_MODEL (models/default.mnk) and MANIKIN_REFERENCE_BODY (reference_body's output).
use std::sync::Arc;

use manikin::{sys, Error, Gender, Model, Request, Synthesizer};

fn env(name: &str) -> String {
    std::env::var(name).unwrap_or_else(|_| panic!("{} must be set (CTest sets it)", name))
}

/// The reference request of bindings/drift/reference_body.c.
fn reference_request() -> Request {
    Request::new(Gender::Female).item("age", 34.0).item("stature", 1640.0).item("hip_circumference", 1010.0)
}

/// The doubles reference_body.c writes: vertices, then each item's target and achieved value.
fn body_doubles(body: &manikin::Body) -> Vec<u64> {
    let mut values = body.mesh().unwrap().vertices().unwrap();
    for item in body.items().unwrap() {
        values.push(item.target);
        values.push(item.achieved);
    }
    values.iter().map(|v| v.to_bits()).collect()
}

fn reference_doubles() -> Vec<u64> {
    let bytes = std::fs::read(env("MANIKIN_REFERENCE_BODY")).unwrap();
    bytes.chunks_exact(8).map(|c| u64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]])).collect()
}

#[test]
fn body_is_bit_identical_to_the_c_apis() {
    let model = Model::open(env("MANIKIN_MODEL")).unwrap();
    let body = Synthesizer::new(&model).unwrap().generate(&reference_request()).unwrap();
    let reference = reference_doubles();
    assert!(reference.len() > 13380 * 3);
    assert!(body_doubles(&body) == reference, "the body differs from the C API's");
    assert_eq!(body.gender(), Gender::Female);
    let stature = body.items().unwrap().into_iter().find(|i| i.id == "stature").unwrap();
    assert!(stature.requested && (stature.achieved - 1640.0).abs() < 10.0, "{:?}", stature);
}

#[test]
fn eight_threads_sharing_one_model_make_identical_bodies() {
    let model = Arc::new(Model::open(env("MANIKIN_MODEL")).unwrap());
    let threads: Vec<_> = (0..8)
        .map(|_| {
            let model = Arc::clone(&model);
            std::thread::spawn(move || {
                let mut synth = Synthesizer::new(&model).unwrap();
                body_doubles(&synth.generate(&reference_request()).unwrap())
            })
        })
        .collect();
    let reference = reference_doubles();
    for t in threads {
        assert!(t.join().unwrap() == reference, "a thread's body differs from the C API's");
    }
}

fn expect_error<T>(result: manikin::Result<T>, code: i32, words: &str) -> Error {
    let error = result.err().expect("the call should have failed");
    assert_eq!(error.code, code, "{}", error);
    assert!(error.message.contains(words), "message {:?} should name {:?}", error.message, words);
    error
}

#[test]
fn errors_carry_the_c_status_and_message() {
    let model = Model::open(env("MANIKIN_MODEL")).unwrap();
    let mut synth = Synthesizer::new(&model).unwrap();
    expect_error(synth.generate(&Request::new(Gender::Male).item("no_such_item", 1.0)), sys::MNK_ENOTFOUND, "no_such_item");
    let e = expect_error(synth.generate(&Request::new(Gender::Male).item("stature", 9000.0)), sys::MNK_ERANGE, "stature");
    assert!(e.to_string().contains(&e.code_name()));
    expect_error(Model::open("/nonexistent/model.mnk"), sys::MNK_EIO, "/nonexistent/model.mnk");

    // A model file cut short is corrupt.
    let bytes = std::fs::read(env("MANIKIN_MODEL")).unwrap();
    let path = std::env::temp_dir().join(format!("manikin-rust-corrupt-{}.mnk", std::process::id()));
    std::fs::write(&path, &bytes[..bytes.len() / 2]).unwrap();
    let result = Model::open(&path);
    std::fs::remove_file(&path).unwrap();
    expect_error(result, sys::MNK_ECORRUPT, "");
}
